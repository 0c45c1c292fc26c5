"""Identification (docs/identification.md), checked on synthetic experiments
whose measurements come from MuJoCo.

A "real" robot is a preset with a payload off the platform's centre, heavier
moving leg bodies and actuator friction; MuJoCo simulates its exported model
(``paradyn export-mjcf``: friction as joint damping and MuJoCo's dry
friction) following an excitation of ``paradyn excite`` under a stroke PD
controller with the config's feed-forward
(:func:`paradyn.identify.measured_run`); strokes and forces are recorded at
1 kHz with noise. ``paradyn identify`` must then find the real robot's
base parameters within 3 standard deviations, and on another motion (the
paper's eq. 5) predict the real robot's forces within 2 % RMS, where the
config is off by far more.

The base parameters themselves are checked against facts of mechanics that
the code does not state: a body that only turns about a fixed point shows
no mass alone, one that only translates no first moment or inertia, and
``Y_b pi_b = Y pi`` at states the QR never saw.
"""

import csv
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from family_members import MEMBER_KINDS, random_member
from scipy.interpolate import CubicSpline

from presets import WITH_PAPER
import paradyn
from paradyn.cli import main
from paradyn.identify import base_parameters, measured_run, state_samples, write_measurements
from paradyn.io.config import config_from_document, load_config
from paradyn.io.config_writer import mechanism_document
from paradyn.io.motion_csv import read_motion_csv

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
RATE = 1000.0  # Hz, the measurements
STROKE_NOISE = 1e-6  # m, an encoder's
FORCE_NOISE = 5.0  # N, a load cell's or pressure sensors'


def real_parameters(robot, motion):
    """The config's parameters as built: a payload of 30 % of the
    platform's mass at (5, -3, 2) % of the robot's size from G, the moving
    leg bodies 20 % heavier (mass, first moment, transverse inertia), and
    friction on every actuator (viscous 5 % and Coulomb 2 % of the peak force
    at the motion's peak stroke rate)."""
    names, values = robot.inertial_parameters
    pi = np.array(values)
    at = {name: i for i, name in enumerate(names)}
    payload = 0.3 * pi[at["platform.m"]]
    offset = np.array([0.05, -0.03, 0.02]) * robot.model.characteristic_length
    pi[at["platform.m"]] += payload
    for axis, c in zip("xyz", offset):
        pi[at[f"platform.m{axis}"]] += payload * c
    inertia = payload * (offset @ offset * np.eye(3) - np.outer(offset, offset))
    for key, (a, b) in {"Ixx": (0, 0), "Ixy": (0, 1), "Ixz": (0, 2), "Iyy": (1, 1), "Iyz": (1, 2),
                        "Izz": (2, 2)}.items():
        pi[at[f"platform.{key}"]] += inertia[a, b]
    run = robot.run(motion)
    force, rate = np.abs(run.force).max(), np.abs(run.stroke_rate).max()
    for leg in robot.legs:
        for name in names:
            if name.startswith(f"leg.{leg}.") and name.rpartition(".")[2] in ("m", "mc", "I_transverse"):
                if "cylinder" not in name:  # the cylinder only turns: its mass alone is not seen
                    pi[at[name]] *= 1.2
        pi[at[f"leg.{leg}.friction.viscous"]] = 0.05 * force / rate
        pi[at[f"leg.{leg}.friction.coulomb"]] = 0.02 * force
    return pi


def read_parameters(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def eq5(robot, config_path):
    trajectory = load_config(config_path).trajectory
    amplitudes = {f"{name}_amplitude": trajectory.amplitudes.get(name, 0.0) for name in robot.coordinates}
    return paradyn.cosine_motion(np.linspace(0.0, trajectory.duration, 601), home=robot.home,
                                 names=robot.coordinates, period=trajectory.period, **amplitudes)


def rms(values):
    return float(np.sqrt(np.mean(np.square(values))))


@pytest.fixture(scope="module", params=("paper", "pus3_paper_leg"))
def experiment(request, tmp_path_factory):
    """A config, its excitation by ``paradyn excite``, the real robot's run in
    MuJoCo, and ``paradyn identify``'s output folder."""
    folder = tmp_path_factory.mktemp(request.param)
    config_path = EXAMPLES / f"{request.param}.toml"
    robot = paradyn.Robot.from_config(load_config(config_path))
    excite = folder / "excite.csv"
    assert main(["excite", str(config_path), "--duration", "10", "--out", str(excite)]) == 0
    motion = read_motion_csv(excite, robot.coordinates)
    real = robot.with_inertial_parameters(real_parameters(robot, motion))
    t, strokes, forces = measured_run(real, motion, controller=robot, rate=RATE, stroke_noise=STROKE_NOISE,
                                      force_noise=FORCE_NOISE, seed=7)
    write_measurements(folder / "data.csv", robot.legs, t, strokes, forces)
    out = folder / "identified"
    assert main(["identify", str(config_path), str(folder / "data.csv"), "--out", str(out)]) == 0
    return config_path, robot, real, out


def test_identify_finds_the_real_base_parameters_within_three_sigma(experiment):
    config_path, robot, real, out = experiment
    base = base_parameters(robot)
    truth = base.combination @ real.inertial_parameters.values
    rows = [row for row in read_parameters(out / "parameters.csv") if row["kind"] == "base"]
    assert [row["parameter"] for row in rows] == list(base.descriptions)
    found = np.array([float(row["identified"]) for row in rows])
    sigma = np.array([float(row["sigma"]) for row in rows])
    deviation = np.abs(found - truth) / sigma
    worst = int(np.argmax(deviation))
    assert deviation.max() < 3.0, f"{rows[worst]['parameter']}: {deviation[worst]:.2f} sigma"


def test_the_identified_config_predicts_the_real_forces_on_another_motion(experiment):
    config_path, robot, real, out = experiment
    identified = paradyn.Robot.from_config(load_config(out / "identified.toml"))
    motion = eq5(robot, config_path)
    real_force = real.run(motion).force
    off = rms(identified.run(motion).force - real_force) / rms(real_force)
    config_off = rms(robot.run(motion).force - real_force) / rms(real_force)
    assert off < 0.02 and config_off > 5 * off, (off, config_off)


def test_the_identified_bodies_are_physical(experiment):
    """Each body's pseudo-inertia (Wensing et al. 2017), rebuilt here from
    parameters.csv, is positive semi-definite; friction is not negative."""
    config_path, robot, real, out = experiment
    standard = {row["parameter"]: float(row["identified"]) for row in read_parameters(out / "parameters.csv")
                if row["kind"] == "standard"}
    for group, kind, first, count in robot.model.inertial_groups:
        value = lambda name: standard[f"{group}.{name}"]  # noqa: E731
        if kind == "rigid":
            inertia = np.array([[value("Ixx"), value("Ixy"), value("Ixz")], [value("Ixy"), value("Iyy"), value("Iyz")],
                                [value("Ixz"), value("Iyz"), value("Izz")]])
            h = np.array([value("mx"), value("my"), value("mz")])
            pseudo = np.block([[0.5 * np.trace(inertia) * np.eye(3) - inertia, h[:, None]], [h[None, :], value("m")]])
        elif kind == "axial":
            pseudo = np.array([[value("I_transverse") - value("I_axial") / 2, value("mc")], [value("mc"), value("m")]])
            assert value("I_axial") >= 0.0
        elif kind == "point_mass":
            pseudo = np.array([[value("m")]])
        else:
            assert value("viscous") >= 0.0 and value("coulomb") >= 0.0
            continue
        assert np.linalg.eigvalsh(pseudo)[0] >= -1e-9 * max(np.abs(pseudo).max(), 1e-12), group


def test_identify_prints_both_residuals(experiment, capsys):
    config_path, robot, real, out = experiment
    data = out.parent / "data.csv"
    assert main(["identify", str(config_path), str(data), "--out", str(out.parent / "again")]) == 0
    printed = capsys.readouterr().out
    line = next(line for line in printed.splitlines() if line.startswith("RMS force residual"))
    config_rms, identified_rms = (float(part.split()[-2]) for part in line.split(":")[1].split(","))
    assert identified_rms < 2 * FORCE_NOISE < config_rms


# The base parameters.

PRESETS = WITH_PAPER


MEMBERS = (*PRESETS, *(f"random-{kind}" for kind in MEMBER_KINDS))


def member(name):
    """A preset, or a random member of a kind (drawn after those of the kinds before it)."""
    if not name.startswith("random-"):
        return paradyn.Robot.from_config(load_config(EXAMPLES / f"{name}.toml"))
    rng = np.random.default_rng(5)
    for kind in MEMBER_KINDS:
        document = random_member(rng, kind)
        if name == f"random-{kind}":
            return paradyn.Robot.from_config(config_from_document(document))
    raise KeyError(name)


# By name, each robot made in its test: a robot held by the parameters lives until the interpreter's end.
@pytest.mark.parametrize("name", MEMBERS)
def test_base_parameters_give_the_forces_at_unseen_states(name):
    robot = member(name)
    base = base_parameters(robot)
    states = state_samples(robot, count=40, seed=99)
    y = robot.regressor(*states)
    pi = robot.inertial_parameters.values
    force = y @ pi
    assert np.abs(base.regressor(y) @ (base.combination @ pi) - force).max() < 1e-9 * np.abs(force).max()
    # ... for any parameters, not only the config's.
    other = np.random.default_rng(1).uniform(0.5, 2.0, len(pi))
    expected = y @ other
    assert np.abs(base.regressor(y) @ (base.combination @ other) - expected).max() < 1e-9 * np.abs(expected).max()
    # The base columns stay independent there: full column rank.
    yb = base.regressor(y).reshape(-1, base.count)
    singular = np.linalg.svd(yb / np.linalg.norm(yb, axis=0), compute_uv=False)
    assert singular[-1] > 1e-7 * singular[0]
    for unidentified in base.unidentifiable:  # no effect, to round-off (a crank's axis along no base axis)
        assert np.abs(y[..., base.names.index(unidentified)]).max() <= 1e-14 * np.abs(y).max()


def test_what_no_motion_identifies_is_mechanics():
    """The paper's robot: its passive slider only translates (no first
    moment or inertia seen), each cylinder only turns about its base (its
    mass alone not seen); and with a payload the platform's mass is still
    only seen with the slider's."""
    robot = paradyn.Robot.from_config(load_config(EXAMPLES / "paper.toml"))
    base = base_parameters(robot)
    expected = {f"chain.z.{name}" for name in ("mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz")}
    expected |= {f"leg.{leg}.cylinder.m" for leg in robot.legs}
    assert set(base.unidentifiable) == expected
    lumped = next(d for d in base.descriptions if "chain.z.m" in d)
    assert "platform.m" in lumped


def test_the_written_config_is_the_same_robot():
    """mechanism_document read back: the same forces, paper's form or family's."""
    for name in PRESETS:
        robot = paradyn.Robot.from_config(load_config(EXAMPLES / f"{name}.toml"))
        again = paradyn.Robot.from_config(config_from_document(mechanism_document(robot.model.mechanism)))
        q, qd, qdd = state_samples(robot, count=20, seed=4)
        assert again.coordinates == robot.coordinates and again.legs == robot.legs
        assert np.allclose(again.evaluate(q, qd, qdd).force, robot.evaluate(q, qd, qdd).force, rtol=1e-12,
                           atol=1e-12 * np.abs(robot.evaluate(q, qd, qdd).force).max()), name


# Bad input: one line, exit 2, nothing written.

def _good_data():
    robot = paradyn.Robot.from_config(load_config(EXAMPLES / "paper.toml"))
    t = np.arange(0.0, 4.0, 1e-3)
    q = robot.home + 0.05 * np.column_stack([np.sin(2 * math.pi * t), np.sin(3 * math.pi * t),
                                             np.sin(5 * math.pi * t)])
    results = robot.evaluate(*_derivatives(t, q), outputs=("stroke", "force"))
    return robot, t, results.stroke, results.force


def _derivatives(t, q):
    spline = CubicSpline(t, q)
    return spline(t), spline(t, 1), spline(t, 2)


BAD = {
    "too few samples": lambda t, s, f: (t[:30], s[:30], f[:30]),
    "NaN t": lambda t, s, f: (np.where(np.arange(len(t)) == 100, np.nan, t), s, f),
    "t not increasing": lambda t, s, f: (np.where(np.arange(len(t)) == 100, t[98], t), s, f),
    "strokes out of reach": lambda t, s, f: (t, np.where(np.arange(len(t))[:, None] == 500, s - 10.0, s), f),
    "a motion that moves z only": lambda t, s, f: (t, np.repeat(s[:, :1], 3, axis=1), f),
}


@pytest.mark.parametrize("problem", list(BAD) + ["missing force column"])
def test_identify_refuses_bad_data_and_writes_nothing(tmp_path, capsys, problem):
    robot, t, strokes, forces = _good_data()
    data = tmp_path / "data.csv"
    if problem == "missing force column":
        write_measurements(data, robot.legs, t, strokes, forces)
        rows = data.read_text().splitlines()
        data.write_text("\n".join(",".join(row.split(",")[:-1]) for row in rows) + "\n")
    else:
        write_measurements(data, robot.legs, *BAD[problem](t, strokes, forces))
    out = tmp_path / "out"
    assert main(["identify", str(EXAMPLES / "paper.toml"), str(data), "--out", str(out)]) == 2
    error = capsys.readouterr().err.strip()
    assert error.startswith("paradyn: error: ") and "\n" not in error and "Traceback" not in error
    assert str(data) in error
    assert not out.exists()
    if problem == "a motion that moves z only":
        assert "unidentifiable" in error and "platform" in error


def test_excite_refuses_bad_options_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "excite.csv"
    for options in (["--duration", "1", "--period", "2"], ["--duration", "2", "--harmonics", "1"],
                    ["--duration", "0"], ["--duration", "2", "--out", str(tmp_path / "excite.txt")]):
        arguments = ["excite", "--out", str(out), *options]
        assert main(arguments) == 2, options
        error = capsys.readouterr().err.strip()
        assert error.startswith("paradyn: error: ") and "\n" not in error
        assert not out.exists() and not out.with_suffix(".png").exists()


def test_identify_without_cvxpy_says_how_to_install_it(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "cvxpy", None)  # an import of it fails
    out = tmp_path / "out"
    assert main(["identify", str(EXAMPLES / "paper.toml"), str(tmp_path / "data.csv"), "--out", str(out)]) == 2
    expected = 'paradyn: error: identification needs cvxpy: pip install "paradyn[identify]"'
    assert capsys.readouterr().err.strip() == expected
    assert not out.exists()


def test_the_consistent_fit_of_what_no_body_has_is_a_real_robot_closer_than_the_config():
    """Base parameters that no physical robot has (a platform with a negative
    moment of inertia, a piston whose first moment its mass cannot carry):
    the fit is a robot whose every pseudo-inertia is positive semi-definite
    and whose misfit is well below the config's, itself a real robot: 0.31
    of it, where fitting without the matrix inequalities and making each
    body consistent afterwards leaves 0.79."""
    from paradyn.identify.estimate import consistent_parameters

    robot = paradyn.Robot.from_config(load_config(EXAMPLES / "paper.toml"))
    base = base_parameters(robot)
    names, config = robot.inertial_parameters
    impossible = np.array(config)
    impossible[names.index("platform.Izz")] = -1.0
    impossible[names.index("leg.A.piston.mc")] = 5.0
    target, information = base.combination @ impossible, np.eye(base.count) / 1e-3
    found = consistent_parameters(robot, base, target, information, np.array(config))

    def misfit(pi):
        return float(np.sum((information @ (base.combination @ pi - target)) ** 2))

    assert misfit(found) < 0.5 * misfit(np.array(config))
    for group, kind, first, count in robot.model.inertial_groups:
        if kind == "rigid":
            m, h, (xx, xy, xz, yy, yz, zz) = found[first], found[first + 1:first + 4], found[first + 4:first + 10]
            inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
            pseudo = np.block([[0.5 * np.trace(inertia) * np.eye(3) - inertia, h[:, None]], [h[None, :], m]])
        elif kind == "axial":
            m, mc, transverse, axial = found[first:first + 4]
            pseudo = np.array([[transverse - axial / 2, mc], [mc, m]])
            assert axial >= 0.0
        else:
            assert (found[first:first + count] >= 0.0).all(), group
            continue
        assert np.linalg.eigvalsh(pseudo)[0] >= -1e-12 * np.abs(pseudo).max(), group
