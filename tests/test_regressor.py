"""The dynamics regressor and the actuators' friction, through the Python API.

``force = Y @ pi`` on every preset and on random members of every kind, with
friction; each column of ``Y`` against a finite difference of the forces of
the robot rebuilt with that one parameter changed (through the config's
terms, :func:`paradyn.inertial.mechanism_with`, and the model's own inverse
dynamics, not the regressor); friction in ``force``, ``results.csv`` and the
power balance.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from family_members import MEMBER_KINDS, random_member, random_motion

from presets import WITH_PAPER
import paradyn
from paradyn.cli import main as cli_main
from paradyn.io.config import config_from_document
from paradyn.mechanism import Friction

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
PRESETS = [f"{name}.toml" for name in WITH_PAPER]


def with_friction(robot, rng):
    """`robot` with a random viscous and Coulomb friction on every actuator."""
    names, values = robot.inertial_parameters
    values = values.copy()
    for i, name in enumerate(names):
        if name.endswith(".friction.viscous"):
            values[i] = rng.uniform(10.0, 300.0)
        elif name.endswith(".friction.coulomb"):
            values[i] = rng.uniform(5.0, 50.0)
    return robot.with_inertial_parameters(values)


def motion_near_home(robot, rng, n=6):
    k = len(robot.coordinates)
    scale = np.where(np.array(robot.joint_types) == "revolute", 0.1, 0.02)
    q = robot.home + scale * rng.uniform(-1, 1, (n, k))
    return q, 3 * scale * rng.uniform(-1, 1, (n, k)), 10 * scale * rng.uniform(-1, 1, (n, k))


def robots():
    rng = np.random.default_rng(3)
    for name in PRESETS:
        robot = paradyn.Robot.from_config(EXAMPLES / name)
        yield name, robot, motion_near_home(robot, rng)
    for kind in MEMBER_KINDS:
        document = random_member(rng, kind)
        robot = paradyn.Robot.from_config(config_from_document(document))
        yield kind, robot, random_motion(rng, document, 6)


CASES = [name for name, _, _ in robots()]


def case(name):
    """The robot and motion of a case, drawn in the order of CASES. By name, each
    made in its test: a robot held by pytest's parameters lives until the interpreter's end."""
    return next((robot, motion) for found, robot, motion in robots() if found == name)


def force_scale(y, pi, force):
    """The largest term of Y @ pi, or force."""
    return max(float(np.abs(y * pi).max()), float(np.abs(force).max()))


@pytest.mark.parametrize("name", CASES)
def test_regressor_times_the_parameters_is_the_force(name):
    robot, motion = case(name)
    robot = with_friction(robot, np.random.default_rng(4))
    y = robot.regressor(*motion)
    names, pi = robot.inertial_parameters
    assert y.shape == (len(motion[0]), len(robot.legs), len(names))
    force = robot.evaluate(*motion, outputs=("force",)).force
    assert np.abs(y @ pi - force).max() <= 1e-12 * force_scale(y, pi, force)


def thickened(names, pi):
    """pi with every body given more mass, isotropic inertia and friction:
    a point inside the physical set, so that small changes of any one
    parameter stay a body the model builds."""
    pi = pi.copy()
    for i, name in enumerate(names):
        last = name.rpartition(".")[2]
        pi[i] += {"m": 1.0, "Ixx": 0.1, "Iyy": 0.1, "Izz": 0.1, "I_transverse": 0.1, "I_axial": 0.05,
                  "viscous": 20.0, "coulomb": 10.0}.get(last, 0.0)
    return pi


@pytest.mark.parametrize("name", CASES)
def test_each_column_is_the_forces_derivative_in_its_parameter(name):
    robot, motion = case(name)
    names, pi = robot.inertial_parameters
    base = robot.with_inertial_parameters(thickened(names, pi))
    pi0 = base.inertial_parameters.values
    y = base.regressor(*motion)
    force0 = base.evaluate(*motion, outputs=("force",)).force
    for p in range(len(names)):
        step = 1e-3 * max(abs(pi0[p]), 0.1)
        changed = pi0.copy()
        changed[p] += step
        force = base.with_inertial_parameters(changed).evaluate(*motion, outputs=("force",)).force
        column = y[:, :, p]
        # Linear: the difference quotient is the column but for round-off.
        tolerance = 1e-7 * (np.abs(column).max() + np.abs(force0).max() * 1e-3 / step)
        assert np.abs((force - force0) / step - column).max() <= tolerance, names[p]


def test_parameters_are_in_the_configs_terms():
    robot = paradyn.Robot()  # the paper's example, docs/mechanism.md
    values = dict(zip(*robot.inertial_parameters))
    assert values["platform.m"] == 5.0
    assert values["chain.z.m"] == 1.0  # link 1; the massless Hooke cross and platform link hold none
    assert not any(name.startswith(("chain.alpha1", "chain.alpha2")) for name in values)
    assert values["leg.A.cylinder.m"] == 2.5
    assert values["leg.A.cylinder.mc"] == pytest.approx(2.5 * 1.2 / 2)
    # The family's piston com is from the ball joint: l3 - c3 = 1.25 / 2.
    assert values["leg.B.piston.mc"] == pytest.approx(1.5 * 1.25 / 2)
    assert values["leg.B.piston.I_transverse"] == pytest.approx(1.5 * 1.25**2 / 12 + 1.5 * (1.25 / 2) ** 2)
    assert values["platform.Izz"] == pytest.approx(5.0 * 0.75**2 / 12)
    assert values["leg.C.friction.viscous"] == 0.0


def test_the_same_parameters_give_the_same_robot():
    robot = paradyn.Robot.from_config(EXAMPLES / "gough_stewart.toml")
    motion = motion_near_home(robot, np.random.default_rng(5))
    again = robot.with_inertial_parameters(robot.inertial_parameters.values)
    a, b = robot.evaluate(*motion).force, again.evaluate(*motion).force
    assert np.abs(a - b).max() <= 1e-12 * np.abs(a).max()


def test_bad_parameters_are_named():
    robot = paradyn.Robot()
    names, values = robot.inertial_parameters
    with pytest.raises(paradyn.ConfigError, match=r"expected shape \(%d,\)" % len(names)):
        robot.with_inertial_parameters(values[:-1])
    bad = values.copy()
    bad[names.index("platform.m")] = 0.0
    with pytest.raises(paradyn.ConfigError, match="platform: a first moment"):
        robot.with_inertial_parameters(np.where(np.array(names) == "platform.mx", 1.0, bad))
    bad = values.copy()
    bad[names.index("leg.A.friction.coulomb")] = -1.0
    with pytest.raises(paradyn.ConfigError, match="leg.A.friction.coulomb must not be negative"):
        robot.with_inertial_parameters(bad)


def family_with_friction(tmp_path, viscous=120.0, coulomb=40.0):
    text = (EXAMPLES / "gough_stewart.toml").read_text()
    text = text.replace("[[leg]]\n", f"[[leg]]\nfriction = {{ viscous = {viscous}, coulomb = {coulomb} }}\n")
    path = tmp_path / "friction.toml"
    path.write_text(text)
    return path


def test_friction_adds_to_force_and_has_its_own_column(tmp_path):
    path = family_with_friction(tmp_path)
    robot, rigid = paradyn.Robot.from_config(path), paradyn.Robot.from_config(EXAMPLES / "gough_stewart.toml")
    assert robot.has_friction and not rigid.has_friction
    q, qd, qdd = motion_near_home(robot, np.random.default_rng(6))
    res, without = robot.evaluate(q, qd, qdd), rigid.evaluate(q, qd, qdd)
    rate = res.stroke_rate
    expected = 120.0 * rate + 40.0 * np.sign(rate)
    assert np.allclose(res.friction, expected, rtol=1e-14, atol=0)
    assert np.allclose(res.force - without.force, expected, rtol=1e-9, atol=1e-9)
    assert "friction" not in without
    # The bodies' energy changes by the actuators' power less the friction's.
    bodies = (res.power - res.friction * rate).sum(axis=1)
    assert np.allclose(res.mechanical_power, bodies, rtol=1e-10, atol=1e-9)


def test_run_writes_friction_columns_only_with_friction(tmp_path):
    out = tmp_path / "out"
    cli_main(["run", str(family_with_friction(tmp_path)), "--out", str(out), "--quiet"])
    header = (out / "results.csv").read_text().splitlines()[0].split(",")
    assert header[header.index("force_A") + 1] == "friction_A"
    table = np.genfromtxt(out / "results.csv", delimiter=",", names=True)
    assert np.allclose(table["friction_B"], 120.0 * table["stroke_rate_B"] + 40.0 * np.sign(table["stroke_rate_B"]))
    plain = tmp_path / "plain"
    cli_main(["run", str(EXAMPLES / "gough_stewart.toml"), "--out", str(plain), "--quiet"])
    assert not any(c.startswith("friction") for c in (plain / "results.csv").read_text().splitlines()[0].split(","))


def test_paper_friction_table_and_family_errors(tmp_path):
    paper = tmp_path / "paper.toml"
    paper.write_text("[friction]\nviscous = 50.0\ncoulomb = 8.0\n")
    robot = paradyn.Robot.from_config(paper)
    values = dict(zip(*robot.inertial_parameters))
    assert [values[f"leg.{leg}.friction.coulomb"] for leg in "ABC"] == [8.0, 8.0, 8.0]
    paper.write_text("[friction]\ncoulomb = -8.0\n")
    with pytest.raises(paradyn.ConfigError, match="friction.coulomb must not be negative"):
        paradyn.Robot.from_config(paper)
    family = tmp_path / "family.toml"
    family.write_text((EXAMPLES / "tricept.toml").read_text() + "\n[friction]\nviscous = 1.0\n")
    with pytest.raises(paradyn.ConfigError, match="friction: a table of the paper's robot"):
        paradyn.Robot.from_config(family)
    family.write_text((EXAMPLES / "tricept.toml").read_text().replace(
        "[[leg]]\n", "[[leg]]\nfriction = { viscous = 1.0, stiction = 2.0 }\n", 1))
    with pytest.raises(paradyn.ConfigError, match="stiction"):
        paradyn.Robot.from_config(family)


def test_friction_dataclass_default_is_none():
    assert Friction() == Friction(0.0, 0.0, 1e-3)
    config = paradyn.load_config(EXAMPLES / "hexaglide.toml")
    assert all(leg.friction == Friction() for leg in config.mechanism.legs)
    assert dataclasses.replace(config.mechanism.legs[0], friction=Friction(1.0)).friction.viscous == 1.0


def test_zero_friction_leaves_the_papers_results_byte_for_byte(tmp_path):
    """friction = 0 set explicitly is no friction at all: results.csv is the
    paper's example's, byte for byte (no column, no term added)."""
    paper = tmp_path / "paper.toml"
    paper.write_text("[friction]\nviscous = 0.0\ncoulomb = 0.0\n")
    cli_main(["run", str(paper), "--out", str(tmp_path / "zero"), "--quiet"])
    cli_main(["run", "--out", str(tmp_path / "none"), "--quiet"])
    assert (tmp_path / "zero" / "results.csv").read_bytes() == (tmp_path / "none" / "results.csv").read_bytes()
