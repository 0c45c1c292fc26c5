"""``paradyn calibration-poses``: poses to measure for calibration, the
ones that determine the geometry best."""

from ..calibrate.calibration import synthetic_measurements
from ..calibrate.measurements import write_pose_measurements
from ..calibrate.poses import calibration_poses
from ..identify.bounds import TILT_MAX
from .calibrate import add_measurement_arguments, noise_of
from .common import (FORMATTER, add_config_argument, load, make_folder, output_file, positive_integer,
                     positive_number, say, written)

_DESCRIPTION = """\
Choose --count poses of the robot of CONFIG to measure for calibration
(docs/calibration.md): within the config's [limits], with a singularity
measure below --condition-max and Hooke joint and platform tilts below
--tilt-max, the poses that maximise the determinant of the information
the measurements give on the identifiable geometric parameters
(D-optimality; the poses it picks do not depend on the parameters' units).

Writes --out (a .csv file): pose, stroke_X for every leg and the pose as
measured (--measure pose: the coordinates; target: target_x, target_y,
target_z), the config's values there. Command the strokes, measure, and
overwrite the values with the measured ones: the file is then the
MEASUREMENTS.csv of paradyn calibrate.
"""


def add_command(commands):
    """Add ``calibration-poses`` to the sub-commands of ``paradyn``."""
    command = commands.add_parser("calibration-poses", help="poses to measure for calibration",
                                  description=_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(command)
    command.add_argument("--count", type=positive_integer, required=True, metavar="N", help="poses to choose")
    command.add_argument("--out", metavar="POSES.csv", required=True, help="the file to write")
    command.add_argument("--measure", choices=("pose", "target"), default="pose",
                         help="what is measured with the strokes: the pose in the coordinates (a six-degree-of-"
                              "freedom tracker) or a target's position (default pose)")
    command.add_argument("--condition-max", type=positive_number, default=10.0, metavar="C",
                         help="largest singularity measure of a pose (default 10)")
    command.add_argument("--tilt-max", type=positive_number, default=TILT_MAX, metavar="RAD",
                         help=f"bound of each Hooke joint's and the platform's tilt, unless [limits] sets a lower "
                              f"one (default {TILT_MAX:g} rad)")
    command.add_argument("--candidates", type=positive_integer, default=2000, metavar="M",
                         help="random poses to choose from (default 2000)")
    command.add_argument("--seed", type=int, default=0, help="of the random candidates (default 0)")
    add_measurement_arguments(command)
    command.set_defaults(command=calibration_poses_command)


def calibration_poses_command(args) -> int:
    """``paradyn calibration-poses``: design, write, print."""
    out = output_file(args.out, ".csv")
    setup = load(args.config)
    robot = setup.robot
    by_target = args.measure == "target"
    design = calibration_poses(robot, args.count, measured=args.measure, target=args.target, noise=noise_of(args),
                               limits=setup.config.limits, condition_max=args.condition_max,
                               tilt_max=args.tilt_max, candidates=args.candidates, seed=args.seed)
    measurements = synthetic_measurements(design.geometry, design.q, not by_target)
    make_folder(out.parent, f"--out {out}")
    written(lambda: write_pose_measurements(out, robot, measurements))
    worst = int(design.sigma.argmax())
    print(f"paradyn calibration-poses: {setup.what}: {args.count} poses determining {len(design.names)} "
          f"geometric parameters (measured: {'a target' if by_target else 'the pose'})")
    say(f"observability index O1 (Borm and Menq) {design.index:.4g}; with the noise given the largest expected "
        f"standard deviation is {design.names[worst]}'s, {design.sigma[worst]:.3g} {design.units[worst]}")
    print(f"wrote {out}")
    return 0
