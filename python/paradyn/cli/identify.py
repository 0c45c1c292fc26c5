"""``paradyn identify``: the robot's inertial and friction parameters from a
measured run; the identified config, the parameters and a plot of the
forces. Files are written after every computation has succeeded."""

from ..errors import ConfigError, ParadynError
from ..io.atomic import atomic_write
from .common import FORMATTER, add_config_argument, load, make_folder, output_folder, positive_number, say, written

DEFAULT_OUT = "paradyn-identified"

_IDENTIFY_DESCRIPTION = f"""\
Identify the inertial and friction parameters of the robot of CONFIG from a
measured run DATA.csv (docs/identification.md): t (s, equally spaced),
either the coordinates by name or stroke_X (m) for every leg (the poses
then by forward kinematics, continued from home), and force_X (N) for
every leg. Poses and forces go through one zero-phase low-pass filter
(--cutoff; default from the data), rates and accelerations are its
derivatives; the base parameters are found by least squares weighted by
each leg's noise, with their standard deviations, and a physically
consistent set of every body's mass properties and every actuator's
friction (closest to CONFIG's) that has them.

Files written into DIR (default {DEFAULT_OUT}; created if needed):
  identified.toml  CONFIG with the identified masses, centres of mass,
                   inertias and friction (family form), ready for every
                   command
  parameters.csv   kind (base or standard), parameter, config, identified,
                   sigma, relative_sigma
  forces.png       the measured forces against the config's and the
                   identified model's
and the RMS force residual of the config and of the identified model is
printed.
"""


def add_command(commands):
    """Add ``identify`` to the sub-commands of ``paradyn``."""
    command = commands.add_parser("identify", help="identify masses and friction from a measured run",
                                  description=_IDENTIFY_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(command)
    command.add_argument("data", metavar="DATA.csv", help="the measured run")
    command.add_argument("--out", metavar="DIR", default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    command.add_argument("--cutoff", type=positive_number, metavar="HZ",
                         help="the low-pass filter's cutoff (default: ten times the motion's bandwidth)")
    command.set_defaults(command=identify_command)


def identify_command(args) -> int:
    """``paradyn identify``: read, identify, write, print."""
    from ..identify import base_parameters, filtered, identify, read_measurements
    from ..identify.estimate import cvxpy
    from ..io.config_writer import config_document
    from ..io.parameters_csv import write_parameters_csv
    from ..io.toml_writer import dumps
    from ..viz.figures import write_pngs
    from ..viz.identification_plots import forces_png

    cvxpy()  # before any work: its absence is not the data's fault
    setup = load(args.config)
    robot, what = setup.robot, setup.what
    out = output_folder(args.out)
    t, q, force = read_measurements(args.data, robot)  # its errors name the file
    try:
        measurements = filtered(t, q, force, args.cutoff)
        result = identify(robot, measurements, base_parameters(robot))
    except ParadynError as error:
        raise type(error)(f"{args.data}: {error}") from None
    try:
        identified = robot.with_inertial_parameters(result.standard)
    except ConfigError as error:
        raise ConfigError(f"{what}: the identified parameters: {error}") from None
    document = config_document(identified.model.mechanism, setup.config, out)
    header = [f"{what} with the masses, centres of mass, inertias and friction identified from {args.data}",
              f"(paradyn identify; cutoff {measurements.cutoff:.6g} Hz, {len(result.t)} samples): RMS force",
              f"residual {result.rms:.6g} N, the config's {result.rms_config:.6g} N."]
    text = dumps(document, header=header)
    png = forces_png(result, robot.legs, title=f"paradyn identify: {what}, {args.data}")  # before any file
    make_folder(out, f"--out {out}")

    def write():
        with atomic_write(out / "identified.toml", encoding="utf-8") as file:
            file.write(text)
        return [out / "identified.toml", write_parameters_csv(out / "parameters.csv", result),
                *write_pngs({"forces.png": png}, out)]

    files = written(write)
    base = result.base
    print(f"paradyn identify: {what}, {args.data}: {len(result.t)} samples at a {measurements.cutoff:.4g} Hz cutoff")
    say(f"{base.count} base parameters of {len(base.names)}; not identifiable by any motion: "
        f"{', '.join(base.unidentifiable) or 'none'}")
    say(f"RMS force residual: config {result.rms_config:.4g} N, identified {result.rms:.4g} N")
    print(f"wrote {', '.join(str(path) for path in files)}")
    return 0
