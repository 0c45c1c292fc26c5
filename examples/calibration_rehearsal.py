"""Calibration rehearsed: the Gough-Stewart platform as built.

The machine on the floor is examples/gough_stewart.toml with every ball and
Hooke centre up to 1 mm from where the config puts it and every actuator's
zero (its closed length) up to 0.5 mm off. This script plays the metrology
lab: it asks paradyn for 40 poses to measure (paradyn calibration-poses),
"measures" the machine there with a six-degree-of-freedom tracker (the
machine's strokes with 1 um of noise, its poses with 5 um and 10 urad),
measures 20 other poses for validation, calibrates (paradyn calibrate) and
compares the calibrated geometry with the machine's. The machine's strokes
are paradyn's inverse kinematics of its geometry (the tests measure with
Pinocchio instead). Files go into the folder given (default ./rehearsal):

    python examples/calibration_rehearsal.py [FOLDER]
"""

import csv
import os
import pathlib
import sys

import numpy as np

import paradyn
from paradyn.calibrate import Geometry, PoseMeasurements, read_pose_measurements, write_pose_measurements
from paradyn.calibrate.poses import candidate_poses
from paradyn.cli import main as paradyn_command

CONFIG = pathlib.Path(os.path.relpath(pathlib.Path(__file__).resolve().parent / "gough_stewart.toml"))
JOINTS, ZEROS = 1e-3, 0.5e-3  # m: how far the machine's joints and actuator zeros are from the config's
STROKE_NOISE, POSITION_NOISE, ANGLE_NOISE = 1e-6, 5e-6, 1e-5  # m, m, rad


def measure(machine, q, rng):
    """The machine's strokes at poses `q` and the tracker's reading of them, with noise."""
    strokes = machine.evaluate(q, 0 * q, 0 * q, outputs=("stroke",))["stroke"]
    revolute = np.array(machine.joint_types) == "revolute"
    noise = np.where(revolute, ANGLE_NOISE, POSITION_NOISE)
    return PoseMeasurements(strokes + rng.normal(0.0, STROKE_NOISE, strokes.shape),
                            q + rng.normal(0.0, 1.0, q.shape) * noise, None, ("",) * len(q))


def main(folder):
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(2)
    config = paradyn.load_config(CONFIG)
    robot = paradyn.Robot.from_config(config)
    geometry = Geometry(robot)
    lengths = np.char.endswith(np.array(geometry.names), "closed_length")
    truth = geometry.nominal + np.where(lengths, ZEROS, JOINTS) * rng.uniform(-1.0, 1.0, len(geometry.names))
    machine = geometry.robot_at(truth)

    poses = folder / "poses.csv"
    assert paradyn_command(["calibration-poses", str(CONFIG), "--count", "40", "--out", str(poses)]) == 0
    q = read_pose_measurements(poses, robot).q
    write_pose_measurements(folder / "measured.csv", robot, measure(machine, q, rng))
    others = candidate_poses(robot, 20, limits=config.limits, seed=7)
    write_pose_measurements(folder / "validation.csv", robot, measure(machine, others, rng))
    print(f"measured the machine at {len(q)} poses and {len(others)} for validation")

    out = folder / "calibrated"
    assert paradyn_command(["calibrate", str(CONFIG), str(folder / "measured.csv"), "--out", str(out),
                            "--validation", str(folder / "validation.csv"), "--stroke-noise", str(STROKE_NOISE),
                            "--position-noise", str(POSITION_NOISE), "--angle-noise", str(ANGLE_NOISE)]) == 0
    with open(out / "parameters.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    calibrated = np.array([float(row["calibrated"]) for row in rows])
    sigma = np.array([float(row["sigma"]) for row in rows])
    print(f"the config's geometry is off the machine's by up to {np.abs(geometry.nominal - truth).max() * 1e3:.3g} mm")
    print(f"the calibrated geometry's errors: up to {np.abs(calibrated - truth).max() * 1e3:.3g} mm, none beyond "
          f"{np.max(np.abs(calibrated - truth) / sigma):.3g} standard deviations")

if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "rehearsal"))
