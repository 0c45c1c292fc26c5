"""Calibration of the geometry from measured poses (docs/calibration.md).

The robot as built is each preset with every joint centre moved by up to
1 mm, every actuator's zero and rod by up to 0.5 mm and every slider's
axis tilted by up to 1 mrad, written as a config document; its
"measurements" are Pinocchio's (tests/pinocchio_family.py, which shares no
code with paradyn) at the poses ``paradyn calibration-poses`` designs for
the nominal config, with 1 µm of noise on the strokes and 5 µm and 10 µrad
on the poses.
"""

import copy
import csv
import tomllib
from pathlib import Path

import numpy as np
import pytest
from family_members import paper_document
from pinocchio_family import FamilyReference

from presets import WITH_PAPER
import paradyn
from paradyn.calibrate import Noise, PoseMeasurements, calibrate, write_pose_measurements
from paradyn.calibrate.accuracy import accuracy
from paradyn.calibrate.calibration import redundant
from paradyn.calibrate.geometry import Geometry
from paradyn.calibrate.poses import calibration_poses, candidate_poses
from paradyn.cli import main
from paradyn.identify import state_samples
from paradyn.io.config import config_from_document, load_config

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
PRESETS = WITH_PAPER
NOISE = Noise(stroke=1e-6, position=5e-6, angle=1e-5)


def document_of(name):
    if name == "paper":
        return paper_document()
    with open(EXAMPLES / f"{name}.toml", "rb") as file:
        return tomllib.load(file)


def robot_of(document):
    return paradyn.Robot.from_config(config_from_document(document))


def home_vector(document, leg):
    """From the leg's Hooke centre at zero stroke (a RUS crank's tip) to its ball joint, at home."""
    return np.add(document["platform"]["origin"], leg["platform"]) - np.asarray(leg.get("crank_tip", leg["base"]),
                                                                                  dtype=float)


def tilted(axis, rng, angle):
    """`axis` turned by up to `angle` about a random direction across it."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    across = np.cross(axis, rng.normal(size=3))
    across /= np.linalg.norm(across)
    turn = rng.uniform(-angle, angle)
    return axis * np.cos(turn) + np.cross(across, axis) * np.sin(turn)


def as_built(document, rng):
    """The document with its joints, zeros, rods and slider axes off (module docstring)."""
    built = copy.deepcopy(document)
    for leg in built["leg"]:
        length = float(np.linalg.norm(home_vector(document, leg)))
        leg["base"] = list(np.add(leg["base"], rng.uniform(-1e-3, 1e-3, 3)))
        leg["platform"] = list(np.add(leg["platform"], rng.uniform(-1e-3, 1e-3, 3)))
        if leg["kind"] == "UPS":
            closed = leg.get("closed_length", length)
            for body in ("cylinder", "piston"):  # as long as the nominal ones: only the geometry moves
                leg.setdefault(body, {}).setdefault("length", closed)
            leg["closed_length"] = closed + rng.uniform(-5e-4, 5e-4)
        elif leg["kind"] == "RUS":  # the motor axis off, the crank tip (its radius, offset and zero) off, the rod
            leg["axis"] = list(tilted(leg["axis"], rng, 1e-3))
            leg["crank_tip"] = list(np.add(leg["crank_tip"], rng.uniform(-1e-3, 1e-3, 3)))
            leg["rod_length"] = length + rng.uniform(-5e-4, 5e-4)
        else:
            axis = tilted(leg["axis"], rng, 1e-3)
            leg["base"] = list(np.add(leg["base"], rng.uniform(-5e-4, 5e-4) * axis))  # the slider's zero
            leg["axis"] = list(axis)
            leg["rod_length"] = length + rng.uniform(-5e-4, 5e-4)
    return built


def true_values(geometry, nominal_document, built):
    """The geometric parameters of `built`, in `geometry`'s terms (docs/calibration.md)."""
    values = {}
    for nominal, leg in zip(nominal_document["leg"], built["leg"]):
        name = leg["name"]
        for point in ("base", "platform"):
            values |= {f"leg.{name}.{point}.{c}": v for c, v in zip("xyz", leg[point])}
        if leg["kind"] == "UPS":
            values[f"leg.{name}.closed_length"] = leg["closed_length"]
            continue
        a0 = np.asarray(nominal["axis"], dtype=float) / np.linalg.norm(nominal["axis"])
        c = np.eye(3)[np.argmin(np.abs(a0))]
        e1 = np.cross(a0, c) / np.linalg.norm(np.cross(a0, c))
        e2 = np.cross(a0, e1)
        a = np.asarray(leg["axis"])
        values[f"leg.{name}.axis.tilt_1"] = a @ e1 / (a @ a0)
        values[f"leg.{name}.axis.tilt_2"] = a @ e2 / (a @ a0)
        values[f"leg.{name}.rod_length"] = leg["rod_length"]
        if leg["kind"] == "PUS":
            continue
        # RUS: the motor axis where it crosses the plane across the nominal one through its base.
        offset = np.subtract(leg["base"], nominal["base"])
        crossing = offset - (offset @ a0) / (a @ a0) * a
        values[f"leg.{name}.base.shift_1"], values[f"leg.{name}.base.shift_2"] = crossing @ e1, crossing @ e2
        values |= {f"leg.{name}.crank_tip.{c}": v for c, v in zip("xyz", leg["crank_tip"])}
    return np.array([values[name] for name in geometry.names])


def measured(reference, q, rng, target=None, pose_noise=True):
    """Pinocchio's strokes and poses at `q`, with the noise of NOISE (the
    poses exact unless `pose_noise`); the coordinates as measured, or with
    `target` (platform frame) its position."""
    strokes, positions = [], []
    for pose in q:
        state = reference.solve(pose, np.zeros(len(pose)), np.zeros(len(pose)))
        strokes.append(state["stroke"])
        if target is not None:
            positions.append(state["platform_position"] + state["platform_rotation"] @ target)
    strokes = np.array(strokes) + rng.normal(0.0, NOISE.stroke, (len(q), len(strokes[0])))
    rows = tuple(f"pose {i}" for i in range(len(q)))
    if target is not None:
        return PoseMeasurements(strokes, None, np.array(positions) + pose_noise * rng.normal(0.0, NOISE.position,
                                                                                               (len(q), 3)), rows)
    revolute = np.array([joint["joint"] == "revolute" for joint in reference.document["chain"]])
    sigma = pose_noise * np.where(revolute, NOISE.angle, NOISE.position)
    return PoseMeasurements(strokes, q + rng.normal(0.0, 1.0, q.shape) * sigma, None, rows)


@pytest.fixture(scope="module", params=PRESETS)
def preset(request):
    """A preset, its robot as built, the nominal robot calibrated from 40
    designed poses, and 20 other poses measured for validation."""
    rng = np.random.default_rng(PRESETS.index(request.param))
    document = document_of(request.param)
    robot = robot_of(document)
    built = as_built(document, rng)
    reference = FamilyReference(built)
    design = calibration_poses(robot, 40, noise=NOISE)
    result = calibrate(robot, measured(reference, design.q, rng), NOISE)
    # Validated against the true poses: the error is the model's, not the tracker's.
    validation = measured(reference, state_samples(robot, 20, seed=5)[0], rng, pose_noise=False)
    return document, built, robot, result, validation


def translates(document):
    """Whether the member's platform only translates (its chain has no revolute joint: the Delta)."""
    return all(joint["joint"] == "prismatic" for joint in document["chain"])


def test_the_calibrated_parameters_are_the_real_ones_within_three_sigma(preset):
    document, built, robot, result, _ = preset
    if translates(document):  # below
        assert (~result.identified).sum() == 3 * len(document["leg"])
        return
    assert result.identified.all()  # a pose measured in the coordinates determines every leg's geometry
    truth = true_values(result.geometry, document, built)
    deviation = np.abs(result.values - truth) / result.sigma
    worst = int(np.argmax(deviation))
    assert deviation.max() < 3.0, f"{result.geometry.names[worst]}: {deviation[worst]:.2f} sigma"
    assert 0.5 < result.chi2 < 2.0  # the residuals are the noise's


def test_a_translating_platform_leaves_each_leg_free_to_move_with_its_ball_joint(preset):
    # Where the platform only translates, a leg moved as a whole with its
    # ball joint's place on the platform changes no stroke at any pose: three
    # parameters per leg are held (docs/calibration.md), the others still
    # determined, and the robot as found still finds the poses (below).
    document, _, _, result, _ = preset
    held = np.array(result.geometry.names)[~result.identified]
    legs = {name.split(".")[1] for name in held}
    assert len(held) == (3 * len(document["leg"]) if translates(document) else 0)
    assert legs == ({leg["name"] for leg in document["leg"]} if translates(document) else set())


def test_the_calibrated_robot_finds_the_real_poses(preset):
    _, _, _, result, validation = preset
    checked = accuracy(result, validation)
    assert checked.position[:, 1].max() < 20e-6 and checked.orientation[:, 1].max() < 50e-6
    assert checked.position[:, 0].max() > 0.2e-3  # the nominal geometry is off by tenths of mm or more
    assert np.sqrt(np.mean(checked.position[:, 0] ** 2)) > 20 * checked.position[:, 1].max()


@pytest.mark.parametrize("name", ("paper", "hexaglide"))
def test_a_measured_target_calibrates_the_robot_and_the_target(name):
    rng = np.random.default_rng(11)
    document = document_of(name)
    robot = robot_of(document)
    reference = FamilyReference(as_built(document, rng))
    target = np.array([0.05, -0.03, 0.02])  # where it really is on the platform
    design = calibration_poses(robot, 40, measured="target", noise=NOISE)
    result = calibrate(robot, measured(reference, design.q, rng, target), NOISE, target=np.zeros(3))
    checked = accuracy(result, measured(reference, state_samples(robot, 20, seed=5)[0], rng, target, pose_noise=False))
    assert checked.orientation is None
    assert checked.position[:, 1].max() < 20e-6 and checked.position[:, 0].min() > 1e-3
    # The platform's frame is a choice too: the target's place and the ball
    # joints' are found in the frame the measurements fix, not the config's.


def test_a_free_platform_s_chain_is_a_choice_of_frames():
    # With the target measured and the poses unknown, any change of the six
    # coordinates' axes and points is taken up by the poses: held, every one.
    robot = robot_of(document_of("gough_stewart"))
    geometry = Geometry(robot, target=np.zeros(3))
    held = redundant(geometry, coordinates=False)
    names = np.array(geometry.names)
    assert all(held[np.char.startswith(names, "chain.")])
    assert not any(held[np.char.endswith(names, "closed_length")])
    # Measured in the coordinates, the chain is the frame of the measurement: no parameter of it.
    assert not any(name.startswith("chain.") for name in Geometry(robot).names)


def test_designed_poses_determine_the_parameters_better_than_random_ones():
    robot = robot_of(document_of("gough_stewart"))
    limits = load_config(EXAMPLES / "gough_stewart.toml").limits
    design = calibration_poses(robot, 20, noise=NOISE, limits=limits)
    others = candidate_poses(robot, 20, limits=limits, seed=3)

    def largest_sigma(q):
        strokes = robot.evaluate(q, 0 * q, 0 * q, outputs=("stroke",))["stroke"]
        measurements = PoseMeasurements(strokes, q, None, tuple(str(i) for i in range(len(q))))
        from paradyn.calibrate.fit import Residuals
        residuals = Residuals(design.geometry, measurements, NOISE, np.ones(len(design.names), bool))
        matrix, _ = residuals.eliminated(residuals.join(design.geometry.nominal, q), residuals.free)
        return np.sqrt(np.diag(np.linalg.inv(matrix.T @ matrix))).max()

    assert largest_sigma(design.q) == pytest.approx(design.sigma.max(), rel=1e-6)
    assert largest_sigma(design.q) < 0.5 * largest_sigma(others)
    out = robot.evaluate(design.q, 0 * design.q, 0 * design.q, outputs=("stroke", "jacobian_cond", "leg_cond"))
    assert np.all((out.stroke >= limits.stroke_min) & (out.stroke <= limits.stroke_max))
    assert out.jacobian_cond.max() < 10.0 and out.leg_cond.max() < 10.0


# --- the commands -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def measured_files(tmp_path_factory):
    """The paper's robot as built, measured at ``paradyn calibration-poses``'
    poses and at 20 others."""
    folder = tmp_path_factory.mktemp("calibration")
    rng = np.random.default_rng(21)
    config = EXAMPLES / "paper.toml"
    robot = paradyn.Robot.from_config(load_config(config))
    reference = FamilyReference(as_built(paper_document(), rng))
    poses = folder / "poses.csv"
    assert main(["calibration-poses", str(config), "--count", "20", "--out", str(poses)]) == 0
    with open(poses, newline="") as file:
        q = np.array([[float(row[name]) for name in robot.coordinates] for row in csv.DictReader(file)])
    write_pose_measurements(folder / "measured.csv", robot, measured(reference, q, rng))
    write_pose_measurements(folder / "validation.csv", robot,
                            measured(reference, state_samples(robot, 20, seed=9)[0], rng))
    return config, robot, folder


def rows_of(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def test_calibrate_writes_a_config_every_command_reads(measured_files, capsys):
    config, robot, folder = measured_files
    out = folder / "out"
    assert main(["calibrate", str(config), str(folder / "measured.csv"), "--out", str(out),
                 "--validation", str(folder / "validation.csv"), "--stroke-noise", "1e-6",
                 "--position-noise", "5e-6", "--angle-noise", "1e-5"]) == 0
    printed = capsys.readouterr().out
    assert "21 geometric parameters calibrated of 21" in printed and "validation.csv: position error" in printed
    assert sorted(p.name for p in out.iterdir()) == ["accuracy.csv", "accuracy.png", "calibrated.toml",
                                                    "parameters.csv", "residuals.csv", "residuals.png"]
    parameters = rows_of(out / "parameters.csv")
    assert list(parameters[0]) == ["parameter", "unit", "nominal", "calibrated", "sigma", "status"]
    calibrated = paradyn.Robot.from_config(load_config(out / "calibrated.toml"))
    by_name = {row["parameter"]: float(row["calibrated"]) for row in parameters}
    assert np.allclose(calibrated.model.leg_base[1], [by_name[f"leg.B.base.{c}"] for c in "xyz"], rtol=0, atol=1e-15)
    # Its strokes at the measured poses are the measured ones, to their noise.
    measurements = rows_of(folder / "measured.csv")
    q = np.array([[float(row[name]) for name in robot.coordinates] for row in measurements])
    strokes = np.array([[float(row[f"stroke_{leg}"]) for leg in robot.legs] for row in measurements])
    modelled = calibrated.evaluate(q, 0 * q, 0 * q, outputs=("stroke",))["stroke"]
    assert np.abs(modelled - strokes).max() < 2e-5 < np.abs(robot.evaluate(q, 0 * q, 0 * q).stroke - strokes).max()
    residuals = rows_of(out / "residuals.csv")
    assert len(residuals) == len(measurements) and "stroke_A_before" in residuals[0] and "alpha2_after" in residuals[0]
    accuracy_rows = rows_of(out / "accuracy.csv")
    assert list(accuracy_rows[0]) == ["pose", "position_config", "position_calibrated", "orientation_config",
                                      "orientation_calibrated"]
    assert max(float(row["position_calibrated"]) for row in accuracy_rows) < 20e-6


def test_calibrating_the_config_s_own_strokes_changes_nothing(measured_files, tmp_path):
    config, robot, folder = measured_files
    out = tmp_path / "out"
    assert main(["calibrate", str(config), str(folder / "poses.csv"), "--out", str(out)]) == 0
    rows = rows_of(out / "parameters.csv")
    assert max(abs(float(row["calibrated"]) - float(row["nominal"])) for row in rows) < 1e-12


def _edited(source, target, edit):
    lines = source.read_text().splitlines()
    target.write_text("\n".join(edit(lines)) + "\n")
    return target


BAD = {
    "a missing stroke column": (lambda lines: [",".join(c for c in line.split(",")
                                                        if c != "stroke_B") for line in lines[:1]] + [
        ",".join(v for j, v in enumerate(line.split(",")) if j != 2) for line in lines[1:]], "stroke_B"),
    "no pose columns": (lambda lines: [",".join(line.split(",")[:4]) for line in lines], "missing column"),
    "a NaN": (lambda lines: lines[:3] + [lines[3].replace(lines[3].split(",")[1], "nan", 1)] + lines[4:], "line 4"),
    "too few poses": (lambda lines: lines[:4], "fewer than the 21 parameters"),
    "a stroke 5 cm off": (lambda lines: lines[:5] + [",".join(
        [lines[5].split(",")[0], repr(float(lines[5].split(",")[1]) + 0.05), *lines[5].split(",")[2:]])] + lines[6:],
        "line 6"),
}


@pytest.mark.parametrize("problem", list(BAD))
def test_calibrate_refuses_bad_measurements_and_writes_nothing(measured_files, tmp_path, capsys, problem):
    config, _, folder = measured_files
    edit, expected = BAD[problem]
    data = _edited(folder / "measured.csv", tmp_path / "bad.csv", edit)
    out = tmp_path / "out"
    assert main(["calibrate", str(config), str(data), "--out", str(out)]) == 2
    error = capsys.readouterr().err.strip()
    assert error.startswith("paradyn: error: ") and "\n" not in error and str(data) in error
    assert expected in error, error
    assert not out.exists()


def test_calibration_poses_refuses_too_few_poses(tmp_path, capsys):
    out = tmp_path / "poses.csv"
    assert main(["calibration-poses", str(EXAMPLES / "paper.toml"), "--count", "3", "--out", str(out)]) == 2
    error = capsys.readouterr().err.strip()
    assert "ask for at least 7" in error and "\n" not in error
    assert not out.exists()


def test_a_robust_loss_keeps_an_outlier_from_the_geometry(measured_files):
    config, robot, folder = measured_files
    from paradyn.calibrate import read_pose_measurements

    measurements = read_pose_measurements(folder / "measured.csv", robot)
    validation = read_pose_measurements(folder / "validation.csv", robot)
    strokes = measurements.strokes.copy()
    strokes[4, 1] += 3e-3  # a misread encoder: 3 mm
    spoiled = PoseMeasurements(strokes, measurements.q, None, measurements.rows)
    error = {loss: accuracy(calibrate(robot, spoiled, NOISE, loss=loss), validation).position[:, 1].max()
             for loss in ("linear", "soft_l1")}
    clean = accuracy(calibrate(robot, measurements, NOISE), validation).position[:, 1].max()
    assert error["soft_l1"] < 2 * clean < error["linear"], (error, clean)
