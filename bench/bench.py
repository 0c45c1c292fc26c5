"""paradyn's Python benchmarks, and the same forces through Pinocchio.

Run by bench/run, which first runs the C++ benchmark (bench_core) and passes
its JSON here. Prints a table, then one JSON object as the last line.

What is timed (see docs/performance.md):

* ``py_batch_ns_<N>``: ``paradyn.Robot().evaluate(q, qd, qdd,
  outputs=ACTUATOR_OUTPUTS)`` (strokes, rates, accelerations, forces, powers:
  what a design study reads, and the forces the Pinocchio path computes) on N
  random samples inside the workspace, all cores; median over repeats / N;
* ``py_batch_all_ns_<N>``: the same with every output (the default, ~45
  arrays and 2.1 kB per sample);
* ``py_single_us``: ``Robot.evaluate_one(q, qd, qdd)`` on float64 arrays of
  shape (3,), median of many calls.
* ``pinocchio_ns``: per sample, the inverse dynamics of the same mechanism
  through Pinocchio's Python API (tests/pinocchio_reference.py's tree with the
  ball joints cut): ``rnea``, ``computeJointJacobians`` and the six frame
  Jacobians of the point constraints, and the 12 x 12 solve (LAPACK's dgesv)
  for the actuator and ball-joint forces. The tree's coordinates, rates and accelerations are
  paradyn's own inverse kinematics, untimed: only Pinocchio's dynamics is.
* ``py_batch_stewart_ns_1e5``: the same batch of actuator outputs for the
  Gough–Stewart preset (examples/gough_stewart.toml), N = 1e5, all cores;
* ``pinocchio_stewart_ns``: the preset's actuator forces through Pinocchio's
  Python API in batches, all cores: ``rneaInParallel`` on each batch, per
  sample ``computeJointJacobians`` and the frame Jacobians of the cut ball
  joints, then one batched solve of the ``4n x 4n`` systems; the batches
  are shared by a worker process per core (Pinocchio's Python calls hold the
  GIL). The tree is tests/pinocchio_family.py's and its state paradyn's
  inverse kinematics, untimed. ``pinocchio_stewart_one_core_ns``: the same
  in this process on one core.
* ``cpp_rus_stewart_ns``, ``cpp_delta_ns`` (and the same keys of the other
  builds): bench_core's pipeline per sample for examples/rus_stewart.toml
  and examples/delta.toml (RUS legs), each checked to be its preset.
* ``cpp_batch_ns``, ``cpp_stewart_batch_ns`` (and the same keys of the
  other builds): bench_core's ``run_batch`` of the actuator outputs on one
  thread per sample, paper and Gough–Stewart, which takes the samples in
  packs of one vector register's width (src/pack.hpp).
* ``cpp_forward_dynamics_ns``, ``cpp_stewart_forward_dynamics_ns``,
  ``rk4_step_ns``, ``stewart_rk4_step_ns``: bench_core's forward dynamics
  and RK4 step of 1 ms (-march=native build), paper and Gough–Stewart.
* ``mujoco_step_ns``, ``mujoco_stewart_step_ns``: one ``mujoco.mj_step``
  (RK4 at the file's 0.1 ms) on paradyn's MJCF export of the paper's robot
  and of the preset, from home under held forces, after a check that
  MuJoCo goes where ``Robot.simulate`` goes; ``mujoco_nv``,
  ``mujoco_stewart_nv``: MuJoCo's degrees of freedom.
* ``cpp_instructions``: with ``--callgrind``, instructions per sample of
  ``evaluate`` and of each stage in it, paper and Gough–Stewart, counted by
  callgrind in the default-flags build (bench/run): a measure that the
  machine's load does not move.
* ``batch_1e6_peak_mb``, ``batch_1e6_all_peak_mb``: peak resident memory of
  a fresh process during one batch of 1e6 samples, less its resident memory
  just before the call, for the actuator outputs and for every output.
* ``threads_speedup_2``: batch time at N = 1e6 with threads=1 over threads=2,
  actuator outputs.
* ``workspace_stewart_1e6_s``: ``paradyn.workspace_map`` of the Gough–Stewart
  preset's constant-orientation workspace at its home orientation, 100^3 =
  1e6 positions (x, y in [-0.5, 0.5] m, z in [0.5, 1.5] m), with the statics
  (its default), all cores, best of 3 (seconds for the whole map);
  ``workspace_stewart_1e6_no_statics_s``: the same without them.
* ``core_build``: the build of the core that ran (``paradyn._core.build``).
"""

import argparse
import json
import multiprocessing
import os
import pathlib
import platform
import re
import statistics
import subprocess
import sys
import time
import tomllib

import numpy as np

import paradyn

ROOT = pathlib.Path(__file__).resolve().parents[1]
STEWART = ROOT / "examples" / "gough_stewart.toml"
# bench_core's members other than the paper's, by their key prefix, and the preset each must be.
CPP_MEMBERS = {"stewart": STEWART, "rus_stewart": ROOT / "examples" / "rus_stewart.toml",
               "delta": ROOT / "examples" / "delta.toml"}
# bench_core's members must give their preset's forces to this (relative to
# the largest): they are the same robots, up to round-off.
SAME_ROBOT_RELATIVE = 1e-12


def random_motion(robot, n, seed=20261212):
    """tests/conftest.py's random_motion: n samples inside the workspace."""
    rng = np.random.default_rng(seed)
    q = np.column_stack([robot.home_height + rng.uniform(-0.1, 0.2, n), rng.uniform(-0.3, 0.3, (n, 2))])
    qd = rng.uniform(-1.0, 1.0, (n, 3)) * [0.5, 1.0, 1.0]
    qdd = rng.uniform(-2.0, 2.0, (n, 3))
    return q, qd, qdd


def member_motion(robot, n, seed=20261212, reach=0.1):
    """bench_core's samples of a member other than the paper's: each coordinate
    within ``reach`` (m, rad) of home, rates in [-1, 1], accelerations in [-2, 2]."""
    rng = np.random.default_rng(seed)
    k = len(robot.home)
    return robot.home + rng.uniform(-reach, reach, (n, k)), rng.uniform(-1.0, 1.0, (n, k)), rng.uniform(-2.0, 2.0, (n, k))


# What a design study or a sizing run reads: the actuators' strokes, rates,
# accelerations, forces and powers.
ACTUATOR_OUTPUTS = ("stroke", "stroke_rate", "stroke_accel", "force", "power")


def batch_ns(robot, n, repeats, threads=None, outputs=None, motion=random_motion):
    """Median ns per sample of Robot.evaluate on n samples of `motion`, after one warm-up call."""
    q, qd, qdd = motion(robot, n)
    robot.evaluate(q, qd, qdd, threads=threads, outputs=outputs)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        results = robot.evaluate(q, qd, qdd, threads=threads, outputs=outputs)
        times.append(time.perf_counter() - start)
        del results  # as a caller that keeps one result at a time
    return 1e9 * statistics.median(times) / n


def workspace_map_s(robot, points, statics, repeat=3):
    """Best of `repeat` wall-clock seconds of the Gough-Stewart preset's
    constant-orientation map of points^3 positions at its home orientation."""
    lateral, height = np.linspace(-0.5, 0.5, points), np.linspace(0.5, 1.5, points)
    orientation = robot.home[3:]
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        paradyn.workspace_map(robot, lateral, lateral, height, *orientation, statics=statics)
        times.append(time.perf_counter() - start)
    return min(times)


def single_us(robot, calls, motion=random_motion):
    """Median µs of one Robot.evaluate_one call."""
    q, qd, qdd = motion(robot, calls)
    times = []
    for i in range(calls):
        start = time.perf_counter()
        robot.evaluate_one(q[i], qd[i], qdd[i])
        times.append(time.perf_counter() - start)
    return 1e6 * statistics.median(times[calls // 10:])  # the first tenth warms up


def pinocchio_ns(robot, n):
    """Median ns per sample of the Pinocchio path; checks its forces against paradyn's."""
    import pinocchio as pin
    from scipy.linalg.lapack import dgesv  # LAPACK's solve, without np.linalg.solve's 4 µs of checks

    sys.path.insert(0, str(ROOT / "tests"))
    from pinocchio_reference import build_tree_model, resolved_parameters

    model, layout = build_tree_model(resolved_parameters())
    data = model.createData()
    q, qd, qdd = random_motion(robot, n)
    ours = robot.evaluate(q, qd, qdd)

    # The tree's state from paradyn's inverse kinematics: leg D's joints
    # (lambda_D, alpha1, alpha2), then each leg's (phi10, phi21, stroke).
    def tree(passive, per_leg):
        state = np.empty((n, model.nv))
        state[:, [model.joints[j].idx_v for j in layout["passive_joints"]]] = passive
        for leg, joints in enumerate(layout["leg_joints"]):
            state[:, [model.joints[j].idx_v for j in joints]] = np.column_stack([a[:, leg] for a in per_leg])
        return state

    config = tree(np.column_stack([ours.lambda_D, q[:, 1:]]), (ours.phi10, ours.phi21, ours.stroke))
    velocity = tree(qd, (ours.phi10_rate, ours.phi21_rate, ours.stroke_rate))
    acceleration = tree(qdd, (ours.phi10_accel, ours.phi21_accel, ours.stroke_accel))

    legs = list(zip(layout["tip_frames"], layout["ball_frames"]))
    selection = np.zeros((model.nv, 3))
    selection[[model.joints[j[2]].idx_v for j in layout["leg_joints"]], [0, 1, 2]] = 1.0
    system = np.empty((model.nv, model.nv))
    system[:, :3] = selection
    world = pin.LOCAL_WORLD_ALIGNED

    def forces(s):
        tau = pin.rnea(model, data, config[s], velocity[s], acceleration[s])
        pin.computeJointJacobians(model, data, config[s])
        for leg, (tip, ball) in enumerate(legs):
            jacobian = pin.getFrameJacobian(model, data, ball, world) - pin.getFrameJacobian(model, data, tip, world)
            system[:, 3 + 3 * leg:6 + 3 * leg] = jacobian[:3].T
        return dgesv(system, tau)[2][:3]

    times = np.empty(n)
    for s in range(n):
        start = time.perf_counter()
        force = forces(s)
        times[s] = time.perf_counter() - start
        scale = max(1.0, np.abs(force).max())
        if not np.allclose(force, ours.force[s], rtol=0, atol=1e-9 * scale):
            raise SystemExit(f"bench: Pinocchio's forces disagree with paradyn's at sample {s}")
    return 1e9 * float(np.median(times[n // 10:]))


def check_same_member(cpp, prefix, label):
    """Exit unless bench_core's member `prefix` is its preset (CPP_MEMBERS): its
    forces at its check sample must be paradyn's for the preset."""
    path = CPP_MEMBERS[prefix]
    robot = paradyn.Robot.from_config(path)
    check = cpp.get(f"{prefix}_check")
    if check is None:
        raise SystemExit(f"bench: {label} has no {prefix}_check: rebuild bench_core")
    q, qd, qdd = (np.array([check[key]], dtype=float) for key in ("q", "qd", "qdd"))
    theirs = np.array(check["force"], dtype=float)
    ours = robot.evaluate(q, qd, qdd, outputs=("force",)).force[0]
    error = np.abs(theirs - ours).max() / np.abs(ours).max() if theirs.shape == ours.shape else np.inf
    if not error <= SAME_ROBOT_RELATIVE:
        raise SystemExit(f"bench: the {prefix} member of bench_core ({label}) is not {path.name}: "
                         f"its forces at q = {check['q']} differ from paradyn's for the preset by {error:.2e} "
                         f"of the largest, more than {SAME_ROBOT_RELATIVE:g}")


class PinocchioForces:
    """A member's actuator forces through Pinocchio's Python API, batch by batch.

    The tree is tests/pinocchio_family.py's (the chain's joints, then each
    leg's three; the ball joints cut). For a batch of tree states: ``tau =
    rneaInParallel(...)``; per sample ``computeJointJacobians`` and, per leg,
    the constraint's Jacobian ``J_c = J_ball - J_tip`` from the two frames'
    Jacobians; then the systems ``tau = S f + J_c^T mu`` (``S`` selects the
    actuated joints) in one batched solve for the forces ``f`` and the ball
    forces ``mu``. (Pinocchio's constraint models give the same ``J_c`` in one
    call, but need a ``calc`` per constraint first: slower from Python.)
    """

    def __init__(self, document, threads=1):
        import pinocchio as pin
        sys.path.insert(0, str(ROOT / "tests"))
        from pinocchio_family import FamilyReference

        self.pin = pin
        self.reference = reference = FamilyReference(document)
        self.model = model = reference.model
        self.data = model.createData()
        self.threads = threads
        self.pool = pin.ModelPool(model, threads)
        self.frames = [(model.getFrameId(f"{name}_ball"), model.getFrameId(f"{name}_tip"))
                       for name in reference.leg_names]
        # The tree's velocity index of each leg's stroke and Hooke angles (in
        # leg-chain order: UPS cross, cylinder, piston; PUS slider, cross, rod).
        slots = {"UPS": ("phi10", "phi21", "stroke"), "PUS": ("stroke", "phi10", "phi21")}
        self.leg_index = {name: [] for name in ("stroke", "phi10", "phi21")}
        for kind, joints in zip(reference.leg_kinds, reference.leg_joints):
            for slot, joint in zip(slots[kind], joints):
                self.leg_index[slot].append(model.joints[joint].idx_v)
        self.chain_index = [model.joints[joint].idx_v for joint in reference.chain_joints]
        self.legs = len(reference.leg_names)

    def tree_state(self, q, qd, qdd, ours):
        """The tree's coordinates, rates and accelerations (N, nv) from paradyn's
        inverse kinematics `ours` (Results with the Hooke angles and strokes)."""
        def tree(chain, suffix):
            state = np.empty((len(chain), self.model.nv))
            state[:, self.chain_index] = chain
            for name, index in self.leg_index.items():
                state[:, index] = ours[name + suffix]
            return state

        return tree(q - self.reference.home, ""), tree(qd, "_rate"), tree(qdd, "_accel")

    def forces(self, config, velocity, acceleration, parts=None):
        """Actuator forces (N, n) of a batch of tree states; with `parts`, adds
        the seconds of rnea, of the Jacobians and of the solve to it."""
        pin, model, data = self.pin, self.model, self.data
        n, nv, legs = len(config), model.nv, self.legs
        world = pin.LOCAL_WORLD_ALIGNED
        start = time.perf_counter()
        tau = np.empty((nv, n), order="F")
        pin.rneaInParallel(self.threads, self.pool, config.T, velocity.T, acceleration.T, tau)
        rnea = time.perf_counter()
        constraint = np.empty((n, 3 * legs, nv))
        for s in range(n):
            pin.computeJointJacobians(model, data, config[s])
            rows = constraint[s]
            for leg, (ball, tip) in enumerate(self.frames):
                rows[3 * leg:3 * leg + 3] = (pin.getFrameJacobian(model, data, ball, world)
                                             - pin.getFrameJacobian(model, data, tip, world))[:3]
        jacobians = time.perf_counter()
        systems = np.zeros((n, nv, nv))
        systems[:, self.leg_index["stroke"], np.arange(legs)] = 1.0
        systems[:, :, legs:] = constraint.transpose(0, 2, 1)
        force = np.linalg.solve(systems, tau.T[:, :, None])[:, :legs, 0]
        if parts is not None:
            parts["rnea"] += rnea - start
            parts["jacobians"] += jacobians - rnea
            parts["solve"] += time.perf_counter() - jacobians
        return force


_worker = {}


def _worker_start(document, state, ready):
    _worker["path"] = PinocchioForces(document)
    _worker["state"] = state
    ready.wait()  # no batch is taken before every worker can take one


def _worker_forces(batch):
    lo, hi = batch
    return _worker["path"].forces(*(a[lo:hi] for a in _worker["state"]))


def pinocchio_stewart(robot, document, n, batch, repeats):
    """(ns per sample on all cores, on one core, the one core's parts) of the
    Pinocchio path for the member; its forces are checked against paradyn's on
    every sample."""
    q, qd, qdd = member_motion(robot, n)
    ours = robot.evaluate(q, qd, qdd, outputs=("force", "stroke", "stroke_rate", "stroke_accel", "phi10", "phi21",
                                               "phi10_rate", "phi21_rate", "phi10_accel", "phi21_accel"))
    path = PinocchioForces(document)
    state = path.tree_state(q, qd, qdd, ours)
    batches = [(lo, min(n, lo + batch)) for lo in range(0, n, batch)]

    def check(force, how):
        scale = np.maximum(1.0, np.abs(force).max(axis=1))
        wrong = np.flatnonzero(~(np.abs(force - ours.force).max(axis=1) <= 1e-9 * scale))
        if wrong.size:
            raise SystemExit(f"bench: Pinocchio's Gough-Stewart forces ({how}) disagree with paradyn's at sample "
                             f"{wrong[0]}")

    one_core, parts = [], dict.fromkeys(("rnea", "jacobians", "solve"), 0.0)
    for repeat in range(repeats + 1):  # the first warms up
        start = time.perf_counter()
        force = np.vstack([path.forces(*(a[lo:hi] for a in state), parts if repeat else None) for lo, hi in batches])
        if repeat:
            one_core.append(time.perf_counter() - start)
    check(force, "one core")

    workers = os.cpu_count()
    context = multiprocessing.get_context("spawn")
    all_cores = []
    with context.Pool(workers, _worker_start, (document, state, context.Barrier(workers))) as pool:
        for repeat in range(repeats + 1):
            start = time.perf_counter()
            force = np.vstack(pool.map(_worker_forces, batches, chunksize=1))
            if repeat:
                all_cores.append(time.perf_counter() - start)
    check(force, "all cores")
    per_sample = {key: 1e9 * value / (repeats * n) for key, value in parts.items()}
    return 1e9 * statistics.median(all_cores) / n, 1e9 * statistics.median(one_core) / n, per_sample


# MuJoCo's soft loops against paradyn's exact ones: how far the two may part
# after the check's steps from home (of L_c for the prismatic coordinates,
# in radians for the revolute ones).
MUJOCO_APART = 1e-8


def mujoco_step_ns(robot, title, steps, passes):
    """(ns per ``mujoco.mj_step``, MuJoCo's nv) on paradyn's MJCF export of `robot`.

    Each pass starts at home at rest (where the exported loops close) under
    the actuator forces of paradyn's inverse dynamics for an acceleration of
    [-1, 1] per coordinate, held, and takes `steps` steps of the file's time
    step (RK4, 0.1 ms); median over the passes. Checked once first: MuJoCo's
    coordinates after those steps are paradyn's ``Robot.simulate`` under the
    same forces to MUJOCO_APART."""
    import mujoco
    from paradyn.export.mjcf import mjcf

    model = mujoco.MjModel.from_xml_string(mjcf(robot, title=title))
    data = mujoco.MjData(model)
    chain = [model.joint(name).qposadr[0] for name in robot.coordinates]
    k = len(robot.coordinates)
    qdd = np.random.default_rng(20261212).uniform(-1.0, 1.0, k)
    force = robot.evaluate_one(robot.home, np.zeros(k), qdd).force
    times = model.opt.timestep * np.arange(steps + 1)

    def run():
        mujoco.mj_resetData(model, data)
        data.ctrl[:] = force
        start = time.perf_counter()
        for _ in range(steps):
            mujoco.mj_step(model, data)
        return time.perf_counter() - start

    run()
    ours = robot.simulate(times, np.tile(force, (len(times), 1))).q[-1]
    apart = np.abs(data.qpos[chain] + robot.home - ours)
    apart[np.array(robot.joint_types) == "prismatic"] /= robot.model.characteristic_length
    if not apart.max() <= MUJOCO_APART:
        raise SystemExit(f"bench: MuJoCo's {title} is {apart.max():.2e} from paradyn's simulation after {steps} steps, "
                         f"more than {MUJOCO_APART:g}")
    return 1e9 * statistics.median([run() for _ in range(passes)]) / steps, model.nv


STAGES = ("evaluate", "positions", "velocities", "accelerations", "inverse_dynamics")


def instructions(folder, member, samples):
    """Instructions per sample of evaluate and of each stage in it, from
    callgrind's outputs callgrind.MEMBER.STAGE.out in `folder` of ``bench_core
    --count MEMBER --samples samples`` collecting inside that function only."""
    counts = {}
    for stage in STAGES:
        text = (folder / f"callgrind.{member}.{stage}.out").read_text()
        counts[stage] = int(re.search(r"^totals: (\d+)", text, re.MULTILINE).group(1)) / samples
    return counts


def peak_memory(n, outputs):
    """(peak MB above the resident memory before the call, MB of the results) of
    one batch of n samples into `outputs` (None: all) in a fresh process.

    The peak is the kernel's high-water mark of resident memory (VmHWM), reset
    just before the call: ru_maxrss would include the parent's memory at the
    spawn."""
    code = f"""
import json, sys
sys.path.insert(0, {str(ROOT / 'bench')!r})
import numpy as np, paradyn
from bench import random_motion

def status_mb(key):
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith(key + ":")) / 1024

robot = paradyn.Robot()
q, qd, qdd = random_motion(robot, {n})
robot.evaluate(q[:1000], qd[:1000], qdd[:1000], outputs={outputs!r})
with open("/proc/self/clear_refs", "w") as f:
    f.write("5")  # resets VmHWM to the current resident memory
before = status_mb("VmRSS")
results = robot.evaluate(q, qd, qdd, outputs={outputs!r})
peak = status_mb("VmHWM")
arrays = sum(a.nbytes for k, a in results.items() if k not in ("q", "qd", "qdd"))
print(json.dumps([peak - before, arrays / 2**20]))
"""
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True).stdout
    return json.loads(out.splitlines()[-1])


def identification_s(robot, seconds=20.0, rate=1000.0, seed=20261224):
    """(base QR, filtering and identification, regressor per sample) times in s, s, ns (docstring)."""
    import scipy.signal  # noqa: F401  (imported by filtered on its first call: not timed)

    from paradyn.identify import base_parameters, filtered, identify
    from paradyn.identify.excitation_design import series

    rng = np.random.default_rng(seed)
    names, values = robot.inertial_parameters
    values = values.copy()
    for i, name in enumerate(names):
        if name.endswith(".friction.viscous") or name.endswith(".friction.coulomb"):
            values[i] = 50.0
    real = robot.with_inertial_parameters(values)
    k = len(robot.coordinates)
    span = np.where(np.array(robot.joint_types) == "revolute", 0.02, 0.005 * robot.model.characteristic_length)
    t = np.arange(0.0, seconds, 1.0 / rate)
    sine, cosine = (rng.uniform(-1.0, 1.0, (k, 5)) * span[:, None] for _ in range(2))
    q, qd, qdd = series(t, sine, cosine, 2.0, robot.home)
    force = real.evaluate(q, qd, qdd, outputs=("force",)).force + rng.normal(0.0, 1.0, (len(t), k))
    start = time.perf_counter()
    base = base_parameters(robot)
    middle = time.perf_counter()
    identify(robot, filtered(t, q, force), base)
    end = time.perf_counter()
    repeats = []
    for _ in range(3):
        begin = time.perf_counter()
        robot.regressor(q, qd, qdd)
        repeats.append(time.perf_counter() - begin)
    return middle - start, end - middle, 1e9 * min(repeats) / len(t)


def start_up_s(argv, runs=5):
    """The median wall time (s) of `runs` fresh processes of `argv`, run in
    an empty folder (what a user waits for before any output)."""
    import shutil
    import tempfile

    command = shutil.which(argv[0]) if argv[0] == "paradyn" else None
    argv = [command, *argv[1:]] if command else [sys.executable, *(["-m"] if argv[0] == "paradyn" else []), *argv]
    times = []
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(runs):
            start = time.perf_counter()
            subprocess.run(argv, cwd=folder, check=True, stdout=subprocess.DEVNULL, env={**os.environ,
                                                                                       "MPLBACKEND": "Agg"})
            times.append(time.perf_counter() - start)
    return statistics.median(times)


def cpu_model():
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small N, for a smoke test")
    parser.add_argument("--cpp", type=pathlib.Path, help="bench_core's JSON (-march=native build)")
    parser.add_argument("--cpp-portable", type=pathlib.Path, help="bench_core's JSON (default flags)")
    parser.add_argument("--cpp-x86-64-v3", type=pathlib.Path, help="bench_core's JSON (x86-64-v3 build)")
    parser.add_argument("--cpp-x86-64-v4", type=pathlib.Path, help="bench_core's JSON (x86-64-v4 build)")
    parser.add_argument("--callgrind", type=pathlib.Path,
                        help="the build folder of bench/run's callgrind outputs of bench_core --count")
    parser.add_argument("--callgrind-samples", type=int, help="the --samples of those runs")
    parser.add_argument("--study", type=pathlib.Path, help="bench/study.py's JSON (design studies)")
    args = parser.parse_args()

    quick = args.quick
    # The JSON keys keep their names; with --quick they hold the smaller N's figures.
    sizes = {"1e3": 1_000, "1e5": 10_000 if quick else 100_000, "1e6": 20_000 if quick else 1_000_000}
    repeats = {"1e3": 50 if quick else 500, "1e5": 5 if quick else 21, "1e6": 3 if quick else 5}
    robot = paradyn.Robot()
    stewart_document = tomllib.loads(STEWART.read_text())
    stewart = paradyn.Robot.from_config(STEWART)
    result = {"quick": quick, "sizes": sizes, "nproc": os.cpu_count(), "cpu": cpu_model()}

    cpp_builds = (("cpp", args.cpp), ("cpp_portable", args.cpp_portable), ("cpp_x86_64_v3", args.cpp_x86_64_v3),
                  ("cpp_x86_64_v4", args.cpp_x86_64_v4))
    for name, path in cpp_builds:
        if path:
            cpp = json.loads(path.read_text())
            for prefix in CPP_MEMBERS:
                check_same_member(cpp, prefix, path.parent.name)
            stages = {k[:-3]: v for k, v in cpp.items() if k.endswith("_ns")}
            result[f"{name}_pipeline_ns"] = cpp["pipeline_ns"]
            result[f"{name}_stages_ns"] = {k: v for k, v in stages.items() if not k.startswith("stewart_")}
            result[f"{name}_stewart_ns"] = cpp["stewart_pipeline_ns"]
            result[f"{name}_stewart_stages_ns"] = {k[8:]: v for k, v in stages.items() if k.startswith("stewart_")}
            result[f"{name}_rus_stewart_ns"] = cpp["rus_stewart_pipeline_ns"]
            result[f"{name}_delta_ns"] = cpp["delta_pipeline_ns"]
            result[f"{name}_batch_ns"] = cpp["batch_ns"]
            result[f"{name}_stewart_batch_ns"] = cpp["stewart_batch_ns"]
    if args.cpp:  # the equations of motion in the -march=native build
        result.update(cpp_forward_dynamics_ns=result["cpp_stages_ns"]["forward_dynamics"],
                      cpp_stewart_forward_dynamics_ns=result["cpp_stewart_stages_ns"]["forward_dynamics"],
                      rk4_step_ns=result["cpp_stages_ns"]["rk4_step"],
                      stewart_rk4_step_ns=result["cpp_stewart_stages_ns"]["rk4_step"])
    if args.callgrind:
        result["cpp_instructions"] = {member: instructions(args.callgrind, member, args.callgrind_samples)
                                      for member in ("paper", "stewart")}
    if args.study:
        result.update({k: v for k, v in json.loads(args.study.read_text()).items() if k.startswith("study_")})
    result["core_build"] = paradyn._core.build
    for key, n in sizes.items():
        result[f"py_batch_ns_{key}"] = batch_ns(robot, n, repeats[key], outputs=ACTUATOR_OUTPUTS)
        result[f"py_batch_all_ns_{key}"] = batch_ns(robot, n, repeats[key])
    result["py_batch_stewart_ns_1e5"] = batch_ns(stewart, sizes["1e5"], repeats["1e5"], outputs=ACTUATOR_OUTPUTS,
                                                 motion=member_motion)
    result["py_batch_stewart_ns_1e5_threads_1"] = batch_ns(stewart, sizes["1e5"], repeats["1e5"], threads=1,
                                                           outputs=ACTUATOR_OUTPUTS, motion=member_motion)
    result["py_single_us"] = single_us(robot, 300 if quick else 5000)
    result["py_single_stewart_us"] = single_us(stewart, 300 if quick else 5000, motion=member_motion)
    result["py_batch_one_us"] = 1e-3 * batch_ns(robot, 1, 300 if quick else 5000, outputs=ACTUATOR_OUTPUTS)
    result["pinocchio_ns"] = pinocchio_ns(robot, 200 if quick else 2000)
    result["ratio_vs_pinocchio"] = result["pinocchio_ns"] / result["py_batch_ns_1e5"]
    result["ratio_vs_pinocchio_all"] = result["pinocchio_ns"] / result["py_batch_all_ns_1e5"]
    if "cpp_pipeline_ns" in result:
        result["ratio_vs_pinocchio_cpp"] = result["pinocchio_ns"] / result["cpp_pipeline_ns"]
    all_cores, one_core, parts = pinocchio_stewart(stewart, stewart_document, 1_000 if quick else 20_000,
                                                   250 if quick else 1_000, 2 if quick else 5)
    result.update(pinocchio_stewart_ns=all_cores, pinocchio_stewart_one_core_ns=one_core,
                  pinocchio_stewart_parts_ns=parts,
                  ratio_vs_pinocchio_stewart=all_cores / result["py_batch_stewart_ns_1e5"])
    if "cpp_stewart_ns" in result:
        result["ratio_vs_pinocchio_stewart_cpp"] = one_core / result["cpp_stewart_ns"]
    steps, passes = (200, 3) if quick else (1000, 15)
    result["mujoco_step_ns"], result["mujoco_nv"] = mujoco_step_ns(robot, "paper", steps, passes)
    result["mujoco_stewart_step_ns"], result["mujoco_stewart_nv"] = mujoco_step_ns(stewart, "gough_stewart", steps,
                                                                                   passes)
    peak, arrays = peak_memory(sizes["1e6"], ACTUATOR_OUTPUTS)
    result.update(batch_1e6_peak_mb=peak, batch_1e6_results_mb=arrays, batch_1e6_overhead_mb=peak - arrays)
    peak_all, arrays_all = peak_memory(sizes["1e6"], None)
    result.update(batch_1e6_all_peak_mb=peak_all, batch_1e6_all_results_mb=arrays_all,
                  batch_1e6_all_overhead_mb=peak_all - arrays_all)
    one = batch_ns(robot, sizes["1e6"], repeats["1e6"], threads=1, outputs=ACTUATOR_OUTPUTS)
    two = batch_ns(robot, sizes["1e6"], repeats["1e6"], threads=2, outputs=ACTUATOR_OUTPUTS)
    result.update(py_batch_ns_1e6_threads_1=one, py_batch_ns_1e6_threads_2=two, threads_speedup_2=one / two)

    points = 30 if quick else 100
    result.update(workspace_stewart_1e6_s=workspace_map_s(stewart, points, True),
                  workspace_stewart_1e6_no_statics_s=workspace_map_s(stewart, points, False))

    result.update(import_s=start_up_s(["-c", "import paradyn"]), cli_help_s=start_up_s(["paradyn", "--help"]),
                  run_example_s=start_up_s(["paradyn", "run", "--quiet"]))

    for label, member in (("paper", robot), ("stewart", stewart)):
        qr, estimation, regressor = identification_s(member, 2.0 if quick else 20.0)
        result[f"base_parameters_{label}_s"], result[f"identification_{label}_s"] = qr, estimation
        result["py_regressor_ns" if label == "paper" else "py_regressor_stewart_ns"] = regressor

    rows = [
        ("C++ pipeline (evaluate), -march=native", result.get("cpp_pipeline_ns"), "ns/sample", "<= 500"),
        ("C++ pipeline, default flags", result.get("cpp_portable_pipeline_ns"), "ns/sample", ""),
        ("C++ pipeline, x86-64-v3 build", result.get("cpp_x86_64_v3_pipeline_ns"), "ns/sample", ""),
        ("C++ pipeline, x86-64-v4 build", result.get("cpp_x86_64_v4_pipeline_ns"), "ns/sample", ""),
        ("C++ batch, actuator outputs, one thread, -march=native", result.get("cpp_batch_ns"), "ns/sample", "<= 120"),
        ("C++ batch, x86-64-v3 build", result.get("cpp_x86_64_v3_batch_ns"), "ns/sample", ""),
        ("C++ Gough-Stewart batch, one thread, -march=native", result.get("cpp_stewart_batch_ns"), "ns/sample",
         "<= 300"),
        ("C++ Gough-Stewart batch, x86-64-v3 build", result.get("cpp_x86_64_v3_stewart_batch_ns"), "ns/sample", ""),
    ]
    for member, stages in (("", "cpp_stages_ns"), ("Gough-Stewart ", "cpp_stewart_stages_ns")):
        if member:
            rows += [
                ("C++ Gough-Stewart pipeline, -march=native", result.get("cpp_stewart_ns"), "ns/sample", "<= 1200"),
                ("C++ Gough-Stewart pipeline, default flags", result.get("cpp_portable_stewart_ns"), "ns/sample", ""),
                ("C++ Gough-Stewart pipeline, x86-64-v3", result.get("cpp_x86_64_v3_stewart_ns"), "ns/sample", ""),
                ("C++ Gough-Stewart pipeline, x86-64-v4", result.get("cpp_x86_64_v4_stewart_ns"), "ns/sample", ""),
                ("C++ 6-RUS pipeline, -march=native", result.get("cpp_rus_stewart_ns"), "ns/sample", "<= 1200"),
                ("C++ 6-RUS pipeline, x86-64-v4", result.get("cpp_x86_64_v4_rus_stewart_ns"), "ns/sample", ""),
                ("C++ Delta pipeline, -march=native", result.get("cpp_delta_ns"), "ns/sample", "<= 600"),
                ("C++ Delta pipeline, x86-64-v4", result.get("cpp_x86_64_v4_delta_ns"), "ns/sample", ""),
            ]
        for stage, ns in result.get(stages, {}).items():
            if stage not in ("pipeline", "pipeline_p99"):
                rows.append((f"  C++ {member}{stage} alone", ns, "ns/sample", ""))
        rows.append((f"  C++ {member}pipeline, 99th percentile of one call",
                     result.get(stages, {}).get("pipeline_p99"), "ns", ""))
    for member, counts in result.get("cpp_instructions", {}).items():
        for stage, count in counts.items():
            rows.append((f"C++ {member} {stage}, instructions (default flags)", count, "/sample", ""))
    for key, n in sizes.items():
        rows.append((f"Python batch, N = {n:,}, actuator outputs", result[f"py_batch_ns_{key}"], "ns/sample",
                     "<= 300" if key == "1e5" else ""))
    for key, n in sizes.items():
        rows.append((f"Python batch, N = {n:,}, every output", result[f"py_batch_all_ns_{key}"], "ns/sample", ""))
    rows += [
        ("Python evaluate_one", result["py_single_us"], "µs", "<= 2"),
        ("  Gough-Stewart", result["py_single_stewart_us"], "µs", ""),
        ("Python batch of one sample, actuator outputs", result["py_batch_one_us"], "µs", "<= 10"),
        ("Pinocchio (rnea + constraint Jacobians + solve)", result["pinocchio_ns"], "ns/sample", ""),
        (f"  Pinocchio / Python batch at N = {sizes['1e5']:,}", result["ratio_vs_pinocchio"], "x", ">= 30"),
        ("  Pinocchio / Python batch, every output", result["ratio_vs_pinocchio_all"], "x", ""),
        ("  Pinocchio / C++ pipeline", result.get("ratio_vs_pinocchio_cpp"), "x", ""),
        (f"Gough-Stewart Python batch, N = {sizes['1e5']:,}, actuator outputs", result["py_batch_stewart_ns_1e5"],
         "ns/sample", "<= 700"),
        ("  the same, one thread", result["py_batch_stewart_ns_1e5_threads_1"], "ns/sample", ""),
        ("Gough-Stewart Pinocchio, batches, all cores", result["pinocchio_stewart_ns"], "ns/sample", ""),
        ("  the same, one core", result["pinocchio_stewart_one_core_ns"], "ns/sample", ""),
    ]
    rows += [(f"    one core: {part}", ns, "ns/sample", "") for part, ns in result["pinocchio_stewart_parts_ns"].items()]
    rows += [
        ("  Pinocchio / Python batch, Gough-Stewart", result["ratio_vs_pinocchio_stewart"], "x", ">= 30"),
        ("  Pinocchio one core / C++ pipeline, Gough-Stewart", result.get("ratio_vs_pinocchio_stewart_cpp"), "x", ""),
    ]
    rows += [
        (f"MuJoCo mj_step (RK4, 0.1 ms), paper, nv = {result['mujoco_nv']}", result["mujoco_step_ns"], "ns", ""),
        (f"  Gough-Stewart, nv = {result['mujoco_stewart_nv']}", result["mujoco_stewart_step_ns"], "ns", ""),
    ]
    for label, (p, a) in (("actuator outputs", (peak, arrays)), ("every output", (peak_all, arrays_all))):
        rows += [
            (f"Batch of {sizes['1e6']:,}, {label}: peak memory", p, "MB", ""),
            ("  its results", a, "MB", ""),
            ("  peak less results", p - a, "MB", "small"),
        ]
    rows.append((f"Threads 1 / 2 at N = {sizes['1e6']:,}", result["threads_speedup_2"], "x", ""))
    run_length = "2 s" if quick else "20 s"
    rows += [
        ("Python Robot.regressor, paper", result["py_regressor_ns"], "ns/sample", ""),
        ("  Gough-Stewart", result["py_regressor_stewart_ns"], "ns/sample", ""),
        ("Base parameters (QR of 300 states), paper", result["base_parameters_paper_s"], "s", ""),
        ("  Gough-Stewart", result["base_parameters_stewart_s"], "s", ""),
        (f"Identification of {run_length} at 1 kHz, paper", result["identification_paper_s"], "s", ""),
        ("  Gough-Stewart", result["identification_stewart_s"], "s", ""),
        (f"Gough-Stewart workspace map, {points**3:,} poses, statics", result["workspace_stewart_1e6_s"], "s",
         "<= 1"),
        ("  the same without statics", result["workspace_stewart_1e6_no_statics_s"], "s", ""),
        ("import paradyn, a fresh process (median of 5)", result["import_s"], "s", "<= 0.25"),
        ("paradyn --help", result["cli_help_s"], "s", "<= 0.4"),
        ("paradyn run, the paper's example", result["run_example_s"], "s", "<= 1.2"),
    ]
    print(f"paradyn benchmarks on {result['cpu']}, {result['nproc']} cores, core build {result['core_build']}"
          + (" (--quick)" if quick else ""))
    print(f"{'':50s} {'value':>12s}  {'unit':10s} target")
    for label, value, unit, target in rows:
        if value is not None:
            print(f"{label:50s} {value:12.1f}  {unit:10s} {target}")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
