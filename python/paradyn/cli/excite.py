"""``paradyn excite``: design an exciting motion for identification and
write it as a motion CSV file, with its plot."""

from ..identify.bounds import TILT_MAX
from .common import (FORMATTER, add_config_argument, load, make_folder, output_file, positive_integer, positive_number,
                     say, written)

DEFAULT_OUT = "excite.csv"

_EXCITE_DESCRIPTION = """\
Design a motion that excites the robot of CONFIG (default: the paper's
example) for identification (paradyn identify; docs/identification.md): each
coordinate a finite Fourier series about home, periodic, starting and
ending each period at rest at home, its coefficients chosen to minimise the condition
number of the base regressor stacked over a period (Swevers et al. 1997)
while every sample keeps the config's [limits], a singularity measure below
--condition-max, Hooke joint and platform tilts below --tilt-max and the
stroke rate and acceleration bounds given.

Writes FILE (default excite.csv): t and the coordinates with their rates and
accelerations (a motion every command reads: [trajectory] kind = "csv"),
and FILE's name with .png: the coordinates against time. Prints the
condition number reached.
"""


def add_command(commands):
    """Add ``excite`` to the sub-commands of ``paradyn``."""
    excite = commands.add_parser("excite", help="design an exciting motion for identification",
                                 description=_EXCITE_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(excite)
    excite.add_argument("--duration", type=positive_number, required=True, metavar="S",
                        help="the motion's length (s), rounded up to whole periods")
    excite.add_argument("--out", metavar="FILE", default=DEFAULT_OUT, help=f"CSV file (default: {DEFAULT_OUT})")
    excite.add_argument("--period", type=positive_number, metavar="S", help="the period (default: min(duration, 2 s))")
    excite.add_argument("--harmonics", type=positive_integer, default=5, metavar="N",
                        help="harmonics, at least 2 (default 5)")
    excite.add_argument("--rate", type=positive_number, default=1000.0, metavar="HZ",
                        help="samples per second of the file (default 1000)")
    excite.add_argument("--condition-max", type=positive_number, default=10.0, metavar="C",
                        help="largest singularity measure of a sample (default 10)")
    excite.add_argument("--tilt-max", type=positive_number, default=TILT_MAX, metavar="RAD",
                        help=f"bound of each Hooke joint's and the platform's tilt, unless [limits] sets a lower "
                             f"one (default {TILT_MAX:g} rad)")
    excite.add_argument("--stroke-rate-max", type=positive_number, metavar="V", help="bound of |stroke rate| (m/s)")
    excite.add_argument("--stroke-accel-max", type=positive_number, metavar="A",
                        help="bound of |stroke acceleration| (m/s^2)")
    excite.add_argument("--seed", type=int, default=0, help="of the optimiser's random starts (default 0)")
    excite.set_defaults(command=excite_command)


def excite_command(args) -> int:
    """``paradyn excite``: design, then write the CSV file and its plot, each whole or not at all."""
    from ..identify import excitation
    from ..io.motion_csv import write_motion_csv
    from ..viz.figures import write_pngs
    from ..viz.identification_plots import excitation_png

    out = output_file(args.out, ".csv")
    setup = load(args.config)
    limits = setup.config.limits
    design = excitation(setup.robot, args.duration, period=args.period, harmonics=args.harmonics, rate=args.rate,
                        limits=limits, condition_max=args.condition_max, tilt_max=args.tilt_max,
                        stroke_rate_max=args.stroke_rate_max, stroke_accel_max=args.stroke_accel_max, seed=args.seed)
    plot = out.with_suffix(".png")
    units = ["rad" if joint == "revolute" else "m" for joint in setup.robot.joint_types]
    png = excitation_png(design.motion, units, title=f"paradyn excite: {setup.what}")
    make_folder(out.parent, f"--out {out}")

    def write():
        write_motion_csv(out, design.motion)
        write_pngs({plot.name: png}, plot.parent)

    written(write)
    periods = round((design.motion.t[-1] - design.motion.t[0]) / design.period)
    print(f"paradyn excite: {setup.what}: {periods} period{'s' if periods > 1 else ''} of {design.period:g} s, "
          f"{args.harmonics} harmonics, {len(design.motion.t)} samples")
    say(f"condition number of the scaled base regressor: {design.condition:.4g} "
        f"({design.base.count} base parameters)")
    print(f"wrote {out}, {plot}")
    return 0
