"""``paradyn calibrate``: the robot's geometry from measured poses; the
calibrated config, the parameters, the residuals and, given validation
poses, the forward kinematics' accuracy. Files are written after every
computation has succeeded."""

from ..calibrate import Noise, calibrate, read_pose_measurements
from ..errors import ParadynError
from ..io.atomic import atomic_write
from .common import (FORMATTER, add_config_argument, finite_number, load, make_folder, output_folder,
                     positive_number, say, written)

DEFAULT_OUT = "paradyn-calibrated"
LOSSES = ("linear", "soft_l1", "huber", "cauchy", "arctan")

_CALIBRATE_DESCRIPTION = f"""\
Calibrate the geometry of the robot of CONFIG from measured poses
MEASUREMENTS.csv (docs/calibration.md): one row per pose, stroke_X (m) for
every leg and the measured pose, as the coordinates by name or as a
target's position target_x, target_y, target_z (m, base frame; --target
is its nominal place on the platform). The legs' joint centres, lengths
and slider axes (with a target, also the passive chain's axes and points
and the target's place) are found with the true poses by least squares on
the loop closures weighted by the noise (Levenberg-Marquardt); what the
measurements cannot determine is held at CONFIG's value and listed.

Files written into DIR (default {DEFAULT_OUT}; created if needed):
  calibrated.toml  CONFIG with the calibrated geometry (family form), ready
                   for every command
  parameters.csv   parameter, unit, nominal, calibrated, sigma, status
  residuals.csv    each measured quantity's residual before and after
  residuals.png    their histograms
  accuracy.csv     with --validation: the forward kinematics' pose error,
  accuracy.png     config and calibrated, at each validation pose
"""


def add_measurement_arguments(command):
    """The options of what is measured (its noise, the target's place), shared with ``paradyn calibration-poses``."""
    noise = Noise()
    command.add_argument("--stroke-noise", type=positive_number, default=noise.stroke, metavar="M",
                         help=f"standard deviation of a measured stroke (default {noise.stroke:g} m)")
    command.add_argument("--position-noise", type=positive_number, default=noise.position, metavar="M",
                         help=f"of a measured position: a target's, a prismatic coordinate (default {noise.position:g} m)")
    command.add_argument("--angle-noise", type=positive_number, default=noise.angle, metavar="RAD",
                         help=f"of a measured revolute coordinate (default {noise.angle:g} rad)")
    command.add_argument("--target", type=finite_number, nargs=3, metavar=("X", "Y", "Z"),
                         help="the measured target's nominal place on the platform, from G in platform axes "
                              "(m; default G)")


def noise_of(args) -> Noise:
    """The :class:`Noise` of the options of :func:`add_measurement_arguments`."""
    return Noise(args.stroke_noise, args.position_noise, args.angle_noise)


def add_command(commands):
    """Add ``calibrate`` to the sub-commands of ``paradyn``."""
    command = commands.add_parser("calibrate", help="calibrate the geometry from measured poses",
                                  description=_CALIBRATE_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(command)
    command.add_argument("measurements", metavar="MEASUREMENTS.csv", help="the measured poses")
    command.add_argument("--out", metavar="DIR", default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    command.add_argument("--validation", metavar="VALIDATION.csv",
                         help="other measured poses, to compare the forward kinematics of both geometries")
    command.add_argument("--loss", choices=LOSSES, default="linear",
                         help="linear: least squares; the others weigh residuals beyond 3 standard deviations "
                              "less (outliers) (default linear)")
    add_measurement_arguments(command)
    command.set_defaults(command=calibrate_command)


def calibrate_command(args) -> int:
    """``paradyn calibrate``: read, calibrate, validate, write, print."""
    from ..calibrate.accuracy import accuracy
    from ..io.calibration_csv import write_accuracy, write_calibration_parameters, write_residuals
    from ..io.config_writer import config_document
    from ..io.toml_writer import dumps
    from ..viz.calibration_plots import accuracy_png, residuals_png
    from ..viz.figures import write_pngs

    setup = load(args.config)
    robot, what = setup.robot, setup.what
    out = output_folder(args.out)
    measurements = read_pose_measurements(args.measurements, robot)  # its errors name the file
    validation = None if args.validation is None else read_pose_measurements(args.validation, robot)
    try:
        result = calibrate(robot, measurements, noise_of(args), target=args.target, loss=args.loss)
    except ParadynError as error:
        raise type(error)(f"{args.measurements}: {error}") from None
    checked = None
    if validation is not None:
        try:
            checked = accuracy(result, validation)
        except ParadynError as error:
            raise type(error)(f"{args.validation}: {error}") from None
    before, after = result.rms_stroke
    held = [name for name, identified in zip(result.geometry.names, result.identified) if not identified]
    header = [f"{what} with the geometry calibrated from {args.measurements} (paradyn calibrate;",
              f"{len(measurements)} poses): RMS stroke residual {after:.4g} m, the config's {before:.4g} m."]
    text = dumps(config_document(result.robot.model.mechanism, setup.config, out), header=header)
    title = f"paradyn calibrate: {what}, {args.measurements}"
    pngs = {"residuals.png": residuals_png(result, title)}  # every figure before any file
    if checked is not None:
        pngs["accuracy.png"] = accuracy_png(checked, f"paradyn calibrate: {what}, {args.validation}")
    make_folder(out, f"--out {out}")

    def write():
        with atomic_write(out / "calibrated.toml", encoding="utf-8") as file:
            file.write(text)
        files = [out / "calibrated.toml", write_calibration_parameters(out / "parameters.csv", result),
                 write_residuals(out / "residuals.csv", result, robot)]
        if checked is not None:
            files.append(write_accuracy(out / "accuracy.csv", checked))
        return files + write_pngs(pngs, out)

    files = written(write)
    count = int(result.identified.sum())
    print(f"paradyn calibrate: {what}, {args.measurements}: {len(measurements)} poses")
    say(f"{count} geometric parameters calibrated of {len(result.identified)}; held (redundant with the frames "
        f"or the others): {', '.join(held) or 'none'}")
    say(f"RMS stroke residual: config {before * 1e6:.4g} µm, calibrated {after * 1e6:.4g} µm; the weighted "
        f"residuals are {result.chi2 ** 0.5:.3g} times the noise given")
    if checked is not None:
        for line in checked.summary():
            print(f"{args.validation}: {line}")
    print(f"wrote {', '.join(str(path) for path in files)}")
    return 0
