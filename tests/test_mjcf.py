"""The MuJoCo model of ``paradyn export-mjcf``, checked in MuJoCo itself.

Each preset of examples/ and the paper's robot (its example, and random
parameters: a piston's com off its middle, axial inertias) is exported and
loaded by MuJoCo (the ``mujoco`` package), which must find:

* every loop closed at home, and at poses of the presets' motions, with the
  tree's joints set from paradyn's kinematics (``qpos = q - home`` for the
  chain, the Hooke angles and strokes for the legs), and its platform where
  paradyn puts it;
* the mass matrix and the gravity terms of paradyn's model: MuJoCo's tree
  ``M`` and ``qfrc_bias`` projected on the motions that keep the loops
  closed, ``G^T M G`` and ``G^T qfrc_bias`` with ``G`` the nullspace basis of
  the loop closures' Jacobian whose chain rows are the identity, equal
  paradyn's ``Robot.mass_matrix`` and ``Robot.bias_force`` (themselves
  checked against Pinocchio in test_dynamics.py) and satisfy paradyn's
  inverse dynamics ``J^T f = M qdd + g``;
* the paper's motion (eq. 5) followed open loop, within 2 mm and 0.2 deg,
  under paradyn's feed-forward forces (RK4, 0.1 ms);
* paradyn's own simulator, under the same controls, where MuJoCo goes.

The motion open loop is unstable: with the actuator forces prescribed, a
deviation from eq. (5) grows about e^(12 t) (the linearised dynamics along
the motion have an eigenvalue of 11 to 12.7 /s; the largest singular value
of their state-transition matrix over 3 s is 1.4e16). Any simulator, paradyn's
own dynamics in q integrated by RK4 included, leaves eq. (5) before 3 s
(under the same controls, held over each step as MuJoCo holds them, MuJoCo
and paradyn's dynamics both leave 2 mm / 0.2 deg at 1.53 s). The test therefore
drives the 3 s in three windows of 1 s, the first from rest at home, each
started on eq. (5) from paradyn's kinematics: a 0.1 % error of the
platform's mass already takes MuJoCo 30 mm off in them.
"""

import math
import tomllib
from pathlib import Path

import mujoco
import numpy as np
import pytest
from family_members import random_paper_parameters
from scipy.interpolate import CubicSpline

from presets import WITH_PAPER
import paradyn
from paradyn.cli import main
from paradyn.export import mjcf as export
from paradyn.io.config import config_from_document

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
PRESETS = WITH_PAPER
HOME_CLOSURE = 1e-9  # m
DYNAMICS_RELATIVE = 1e-9  # of the largest entry of M, of g
TRACKING = (2e-3, math.radians(0.2))  # m, rad
WINDOW = 1.0  # s
GAP = 1e-8  # m: the loops while MuJoCo follows the motion


class Member:
    """A robot and its exported model loaded in MuJoCo.

    Parameters
    ----------
    robot : paradyn.Robot
    trajectory : paradyn.io.config.Trajectory
        Its motion of eq. (5).
    """

    def __init__(self, robot, trajectory):
        self.robot, self.trajectory = robot, trajectory
        self.model = mujoco.MjModel.from_xml_string(export.mjcf(robot))
        self.data = mujoco.MjData(self.model)
        model = self.model
        self.chain_qpos = [model.joint(name).qposadr[0] for name in robot.coordinates]
        self.chain_dofs = [model.joint(name).dofadr[0] for name in robot.coordinates]
        k = len(robot.coordinates)
        home_strokes = robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k))["stroke"]
        # Each leg joint: (leg, MuJoCo's joint, paradyn's output of its value, its value at home).
        self.leg_joints = []
        for i, leg in enumerate(robot.legs):
            layout = robot.model.leg(i)  # which of the leg's bodies each Hooke angle and the stroke move
            parts = [layout.bodies[m][0] for m in (layout.cross, layout.cross + 1, layout.actuated)]
            for part, output, home in zip(parts, ("phi10", "phi21", "stroke"), (0.0, 0.0, home_strokes[i])):
                self.leg_joints.append((i, model.joint(f"{leg}_{part}"), output, home))

    def motion(self, t):
        """The config's trajectory (eq. 5) at times `t`."""
        trajectory, robot = self.trajectory, self.robot
        amplitudes = {f"{name}_amplitude": trajectory.amplitudes.get(name, 0.0) for name in robot.coordinates}
        return paradyn.cosine_motion(np.atleast_1d(t), home=robot.home, names=robot.coordinates,
                                     period=trajectory.period, **amplitudes)

    def set_state(self, q, qd):
        """MuJoCo's tree at the pose `q` and rates `qd` of paradyn's coordinates,
        from paradyn's kinematics; forward dynamics done."""
        result = self.robot.evaluate_one(q, qd, np.zeros_like(q))
        data = self.data
        data.qpos[self.chain_qpos] = q - self.robot.home
        data.qvel[self.chain_dofs] = qd
        for leg, joint, output, home in self.leg_joints:
            data.qpos[joint.qposadr[0]] = result[output][leg] - home
            data.qvel[joint.dofadr[0]] = result[output + "_rate"][leg]
        mujoco.mj_forward(self.model, data)
        return result

    def closure_jacobian(self):
        """d(tip - ball)/d(qvel) of every leg's connect, (3n, nv), at the current state."""
        model, data = self.model, self.data
        rows = []
        for leg in self.robot.legs:
            tip, ball = np.zeros((3, model.nv)), np.zeros((3, model.nv))
            mujoco.mj_jacSite(model, data, tip, None, model.site(f"{leg}_tip").id)
            mujoco.mj_jacSite(model, data, ball, None, model.site(f"{leg}_ball").id)
            rows.append(tip - ball)
        return np.vstack(rows)

    def projected_dynamics(self, q):
        """MuJoCo's mass matrix and gravity terms in paradyn's coordinates at rest at `q`."""
        self.set_state(q, np.zeros_like(q))
        model, data = self.model, self.data
        closure = self.closure_jacobian()
        chain = self.chain_dofs
        others = [dof for dof in range(model.nv) if dof not in chain]
        basis = np.zeros((model.nv, len(chain)))
        basis[chain] = np.eye(len(chain))
        basis[others] = -np.linalg.solve(closure[:, others], closure[:, chain])
        mass = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, mass)
        return basis.T @ mass @ basis, basis.T @ data.qfrc_bias


def paradyn_mass_matrix(member, q):
    return member.robot.mass_matrix(q[np.newaxis])[0]


def paradyn_gravity(member, q):
    return member.robot.bias_force(q[np.newaxis], np.zeros((1, len(q))))[0]


def preset(name):
    """The preset examples/NAME.toml, or the paper's robot of examples/paper.toml."""
    path = EXAMPLES / f"{name}.toml"
    config = paradyn.load_config(path)
    return Member(paradyn.Robot.from_config(config), config.trajectory)


def random_paper():
    """The paper's robot with random parameters, every one set."""
    parameters = random_paper_parameters(np.random.default_rng(14))
    return Member(paradyn.Robot(**parameters), paradyn.load_config().trajectory)


@pytest.fixture(scope="module", params=(*PRESETS, "paper-random"))
def member(request):
    return random_paper() if request.param == "paper-random" else preset(request.param)


@pytest.fixture(scope="module")
def paper():
    return preset("paper")


def poses(member, n=7):
    """Samples of the member's motion of eq. (5), home first."""
    return member.motion(np.linspace(0.0, member.trajectory.duration, n))


def relative(value, expected):
    """Largest difference, relative to the largest entry of `expected`."""
    return np.abs(np.asarray(value) - expected).max() / np.abs(expected).max()


def test_the_model_is_the_tree_of_the_conventions(member):
    robot, model = member.robot, member.model
    k = len(robot.coordinates)
    hinge, slide = mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE
    assert model.nq == model.nv == 4 * k  # the chain's k, three per leg
    assert np.all(model.qpos0 == 0.0)  # every joint's zero at home
    for name, kind in zip(robot.coordinates, robot.joint_types):
        assert model.joint(name).type == (hinge if kind == "revolute" else slide)
    for i, (leg, kind) in enumerate(zip(robot.legs, robot.leg_kinds)):
        types, actuated = {  # each kind's MuJoCo joints, and the one its motor drives
            "UPS": ({"cross": hinge, "cylinder": hinge, "piston": slide}, "piston"),
            "PUS": ({"slider": slide, "cross": hinge, "rod": hinge}, "slider"),
            "RUS": ({"crank": hinge, "cross": hinge, "rod": hinge}, "crank"),
        }[kind]
        for part, joint_type in types.items():
            assert model.joint(f"{leg}_{part}").type == joint_type
        actuator = model.actuator(leg)
        assert actuator.trntype == mujoco.mjtTrn.mjTRN_JOINT
        assert actuator.trnid[0] == model.joint(f"{leg}_{actuated}").id
        assert actuator.gear[0] == 1.0 and np.all(actuator.gear[1:] == 0.0)
        assert actuator.ctrllimited == 0 and actuator.forcelimited == 0
        assert model.eq_type[i] == mujoco.mjtEq.mjEQ_CONNECT and model.eq_objtype[i] == mujoco.mjtObj.mjOBJ_SITE
    assert model.nu == model.neq == k
    assert model.body("platform").parentid[0] == model.body(robot.coordinates[-1]).id
    assert model.body("platform").jntnum[0] == 0
    np.testing.assert_array_equal(model.opt.gravity, [0.0, 0.0, -robot.model.gravity])
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4 and model.opt.timestep == export.TIMESTEP


def test_the_loops_close_at_home(member):
    model, data = member.model, member.data
    mujoco.mj_resetData(model, data)
    mujoco.mj_forward(model, data)
    assert data.nefc == 3 * model.neq
    assert np.abs(data.efc_pos).max() < HOME_CLOSURE
    gaps = [data.site(f"{leg}_tip").xpos - data.site(f"{leg}_ball").xpos for leg in member.robot.legs]
    assert np.abs(gaps).max() < HOME_CLOSURE


@pytest.mark.parametrize("name", ["hexaglide", "delta"])
def test_a_rod_of_its_own_length_closes_its_loop_at_home_too(name):
    # A calibrated rod_length moves the slider or turns the crank at home:
    # MuJoCo's tree is built at that home pose.
    document = tomllib.loads((EXAMPLES / f"{name}.toml").read_text(encoding="utf-8"))
    leg = document["leg"][0]
    centre = np.asarray(leg.get("crank_tip", leg["base"]), dtype=float)
    leg["rod_length"] = float(np.linalg.norm(np.add(document["platform"]["origin"], leg["platform"]) - centre)) + 5e-3
    robot = paradyn.Robot.from_config(config_from_document(document, label=name))
    model = mujoco.MjModel.from_xml_string(export.mjcf(robot))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert np.abs(data.efc_pos).max() < HOME_CLOSURE


def test_the_tree_takes_paradyns_poses(member):
    """At poses and rates of the motion set from paradyn's kinematics, the
    loops are closed, their closures' rates zero and the platform where
    paradyn puts it: MuJoCo's joints are paradyn's coordinates and leg joints."""
    motion = poses(member)
    length = member.robot.model.characteristic_length
    for q, qd in zip(motion.q, motion.qd):
        result = member.set_state(q, qd)
        data = member.data
        assert np.abs(data.efc_pos).max() < HOME_CLOSURE
        assert np.abs(member.closure_jacobian() @ data.qvel).max() < 1e-12 * length * (1.0 + np.abs(qd).max())
        platform = data.body("platform")
        np.testing.assert_allclose(platform.xpos, result["platform_position"], rtol=0, atol=1e-12 * length)
        np.testing.assert_allclose(platform.xmat.reshape(3, 3), result["platform_rotation"], rtol=0, atol=1e-12)


def test_mass_matrix_and_gravity_are_paradyns(member):
    """MuJoCo's M and g projected on q equal paradyn's and satisfy
    paradyn's inverse dynamics J^T f = M qdd + g at rest."""
    rng = np.random.default_rng(4)
    for q in poses(member).q:
        mass, gravity = member.projected_dynamics(q)
        assert relative(mass, paradyn_mass_matrix(member, q)) < DYNAMICS_RELATIVE
        assert relative(gravity, paradyn_gravity(member, q)) < DYNAMICS_RELATIVE
        qdd = rng.uniform(-1.0, 1.0, (3, len(q)))
        result = member.robot.evaluate(np.tile(q, (3, 1)), np.zeros_like(qdd), qdd)
        generalized = np.einsum("nik,ni->nk", result.jacobian, result.force)
        assert relative(qdd @ mass.T + gravity, generalized) < DYNAMICS_RELATIVE


def test_mujoco_needs_the_negligible_masses(monkeypatch, paper):
    """Without them MuJoCo refuses the model: link 1 of the paper's passive
    leg only translates and has no inertia, the Hooke crosses have no mass."""
    monkeypatch.setattr(export, "NEGLIGIBLE", 0.0)
    monkeypatch.setattr(export, "MUJOCO_SMALLEST", 0.0)
    with pytest.raises(ValueError, match="inertia must have positive eigenvalues|mass and inertia of moving bodies"):
        mujoco.MjModel.from_xml_string(export.mjcf(paper.robot))


def test_the_negligible_masses_do_not_matter(monkeypatch, member):
    """Their effect on M and g, measured by exporting ten times as much, is
    below a tenth of the tolerances (about a hundredth)."""
    monkeypatch.setattr(export, "NEGLIGIBLE", 10 * export.NEGLIGIBLE)
    monkeypatch.setattr(export, "MUJOCO_SMALLEST", 10 * export.MUJOCO_SMALLEST)
    heavier = Member(member.robot, member.trajectory)
    for q in poses(member, 3).q:
        (mass, gravity), (mass10, gravity10) = member.projected_dynamics(q), heavier.projected_dynamics(q)
        assert relative(mass10, mass) / 9 < DYNAMICS_RELATIVE / 10
        assert relative(gravity10, gravity) / 9 < DYNAMICS_RELATIVE / 10


@pytest.mark.parametrize("name", ["paper", "rus_stewart", "delta"])
def test_mujoco_follows_the_motion_open_loop(name):
    """Eq. (5) within 2 mm and 0.2 deg under paradyn's feed-forward forces
    (the preset's samples, a cubic spline in time, each step's control at
    its middle), RK4 at 0.1 ms, in windows of 1 s (see the module's
    description); the loops stay closed to 1e-8 m. The paper's hydraulic
    legs, and the RUS presets' motors, whose torques (N m) drive MuJoCo's
    crank hinges."""
    paper = preset(name)
    robot, model, data = paper.robot, paper.model, paper.data
    trajectory = paper.trajectory
    samples = paper.motion(np.linspace(0.0, trajectory.duration, trajectory.samples))
    force = CubicSpline(samples.t, robot.run(samples).force)
    step = model.opt.timestep
    per_window = round(min(WINDOW, trajectory.duration) / step)
    prismatic = np.array(robot.joint_types) == "prismatic"
    worst = np.zeros(2)
    for start in np.arange(0.0, trajectory.duration - step, WINDOW):
        begin = paper.motion(start)
        paper.set_state(begin.q[0], begin.qd[0])
        times = start + step * np.arange(1, per_window + 1)
        controls = force(times - step / 2)
        q, gap = np.empty((per_window, len(robot.coordinates))), 0.0
        for n in range(per_window):
            data.ctrl[:] = controls[n]
            mujoco.mj_step(model, data)
            q[n] = data.qpos[paper.chain_qpos]
            gap = max(gap, np.abs(data.efc_pos).max())
        error = np.abs(q + robot.home - paper.motion(times).q)
        worst = np.maximum(worst, [error[:, kind].max(initial=0.0) for kind in (prismatic, ~prismatic)])
        assert gap < GAP
    assert worst[0] < TRACKING[0] and worst[1] < TRACKING[1], f"{worst[0] * 1e3:.3g} mm, {np.degrees(worst[1]):.3g} deg"


def test_paradyns_simulator_goes_where_mujoco_goes(paper):
    """Under the same controls (the feed-forward's spline at each step's
    middle, held over the step as MuJoCo holds ``ctrl``), from the same state
    on eq. (5), paradyn's RK4 in q and MuJoCo's RK4 on its tree with soft
    loops stay together over a window where both leave eq. (5) (docs/control.md)."""
    robot, model, data = paper.robot, paper.model, paper.data
    trajectory = paper.trajectory
    samples = paper.motion(np.linspace(0.0, trajectory.duration, trajectory.samples))
    force = CubicSpline(samples.t, robot.run(samples).force)
    step = model.opt.timestep
    start, steps = 1.0, round(WINDOW / model.opt.timestep)
    times = start + step * np.arange(steps + 1)
    begin = paper.motion(start)
    paper.set_state(begin.q[0], begin.qd[0])
    mujoco_q = np.empty((steps, len(robot.coordinates)))
    for n in range(steps):
        data.ctrl[:] = force(times[n] + step / 2)
        mujoco.mj_step(model, data)
        mujoco_q[n] = data.qpos[paper.chain_qpos] + robot.home
    ours = robot.simulate(times, lambda t, q, qd: force(t + step / 2), q0=begin.q[0], qd0=begin.qd[0])
    prismatic = np.array(robot.joint_types) == "prismatic"
    apart = np.abs(ours.q[1:] - mujoco_q)
    off = np.abs(ours.q - paper.motion(times).q)
    assert apart[:, prismatic].max() < 1e-6 and apart[:, ~prismatic].max() < math.radians(1e-3)
    # Meanwhile both left eq. (5) far more than they differ.
    assert off[:, ~prismatic].max() > 30 * apart[:, ~prismatic].max()


def test_export_mjcf_writes_the_configs_model(tmp_path, capsys):
    out = tmp_path / "models" / "tricept.xml"
    assert main(["export-mjcf", str(EXAMPLES / "tricept.toml"), "--out", str(out)]) == 0
    assert capsys.readouterr().out == f"wrote {out}\n"
    model = mujoco.MjModel.from_xml_path(str(out))
    assert [model.actuator(i).name for i in range(model.nu)] == ["A", "B", "C"]
    assert [model.joint(i).name for i in range(3)] == ["rx", "ry", "tube"]


def test_export_mjcf_without_config_is_the_papers_robot(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["export-mjcf"]) == 0
    assert (tmp_path / "robot.xml").read_text() == export.mjcf(paradyn.Robot(), title="paradyn: "
                                                                "the paper's example (section 4)")


@pytest.mark.parametrize("problem", ["name", "suffix"])
def test_export_mjcf_refuses_bad_input_and_writes_nothing(tmp_path, capsys, problem):
    """A coordinate named like a MuJoCo body of the model, a file that is not XML."""
    config = tmp_path / "robot.toml"
    config.write_text((EXAMPLES / "tricept.toml").read_text().replace('"tube"', '"platform"')
                      .replace("tube_amplitude", "platform_amplitude"))
    out = tmp_path / ("robot.xml" if problem == "name" else "robot.mjcf")
    assert main(["export-mjcf", str(config), "--out", str(out)]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and error.startswith("paradyn: error: ")
    assert ("chain.platform" if problem == "name" else "expected an .xml file") in error
    assert list(tmp_path.iterdir()) == [config]
