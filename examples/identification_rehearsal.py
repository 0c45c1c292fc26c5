"""Identification rehearsed in MuJoCo: the paper's robot as built.

The machine on the floor carries a 1.5 kg payload 5 cm off the platform's
centre, its pistons are 20 % heavier than drawn, and each cylinder's seals
take 150 N s/m of viscous and 25 N of Coulomb friction: none of it is in
examples/paper.toml. This script plays the test bench: it designs an
excitation (paradyn excite), runs the machine's MuJoCo model along it under
a stroke PD controller with the config's feed-forward, records strokes and
forces at 1 kHz with noise (1 um, 5 N), identifies the machine (paradyn
identify) and compares the config's and the identified model's forces with
the machine's on the paper's own motion (eq. 5), which identification never
saw. Files go into the folder given (default ./rehearsal):

    python examples/identification_rehearsal.py [FOLDER]
"""

import os
import pathlib
import sys

import numpy as np

import paradyn
from paradyn.cli import main as paradyn_command
from paradyn.identify import measured_run, write_measurements
from paradyn.io.motion_csv import read_motion_csv

CONFIG = pathlib.Path(os.path.relpath(pathlib.Path(__file__).resolve().parent / "paper.toml"))  # as titles show it
PAYLOAD = 1.5  # kg
PAYLOAD_AT = np.array([0.05, -0.03, 0.02])  # m, from G in platform axes
PISTONS = 1.2  # their mass, first moment and transverse inertia, times the config's
VISCOUS, COULOMB = 150.0, 25.0  # N s/m, N, every actuator


def as_built(robot):
    """The machine: the config's parameters with the payload, the pistons
    and the friction of the module's description."""
    names, values = robot.inertial_parameters
    pi = dict(zip(names, values))
    pi["platform.m"] += PAYLOAD
    for axis, c in zip("xyz", PAYLOAD_AT):
        pi[f"platform.m{axis}"] += PAYLOAD * c
    inertia = PAYLOAD * (PAYLOAD_AT @ PAYLOAD_AT * np.eye(3) - np.outer(PAYLOAD_AT, PAYLOAD_AT))
    for key, (a, b) in {"Ixx": (0, 0), "Ixy": (0, 1), "Ixz": (0, 2), "Iyy": (1, 1), "Iyz": (1, 2),
                        "Izz": (2, 2)}.items():
        pi[f"platform.{key}"] += inertia[a, b]
    for leg in robot.legs:
        for name in ("m", "mc", "I_transverse"):
            pi[f"leg.{leg}.piston.{name}"] *= PISTONS
        pi[f"leg.{leg}.friction.viscous"], pi[f"leg.{leg}.friction.coulomb"] = VISCOUS, COULOMB
    return robot.with_inertial_parameters([pi[name] for name in names])


def rms(values):
    return float(np.sqrt(np.mean(np.square(values))))


def main(folder):
    folder.mkdir(parents=True, exist_ok=True)
    config = paradyn.load_config(CONFIG)
    robot = paradyn.Robot.from_config(config)
    machine = as_built(robot)

    assert paradyn_command(["excite", str(CONFIG), "--duration", "10", "--out", str(folder / "excite.csv")]) == 0
    excitation = read_motion_csv(folder / "excite.csv", robot.coordinates)
    t, strokes, forces = measured_run(machine, excitation, controller=robot, rate=1000.0, stroke_noise=1e-6,
                                      force_noise=5.0, seed=1)
    write_measurements(folder / "data.csv", robot.legs, t, strokes, forces)
    print(f"measured {len(t)} samples in MuJoCo: wrote {folder / 'data.csv'}")
    assert paradyn_command(["identify", str(CONFIG), str(folder / "data.csv"), "--out", str(folder)]) == 0

    identified = paradyn.Robot.from_config(paradyn.load_config(folder / "identified.toml"))
    trajectory = config.trajectory
    motion = paradyn.cosine_motion(np.linspace(0.0, trajectory.duration, trajectory.samples),
                                   home_height=robot.home_height)
    real = machine.run(motion).force
    print("on the paper's motion (eq. 5), RMS force error against the machine's:")
    for label, model in (("config", robot), ("identified", identified)):
        error = rms(model.run(motion).force - real)
        print(f"  {label:10s} {error:8.3f} N  ({100 * error / rms(real):.2f} % of the machine's RMS force)")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "rehearsal"))
