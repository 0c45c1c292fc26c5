"""``paradyn report``: one self-contained HTML report of a run, by both
inverse-dynamics methods; written whole or not at all."""

from .common import DEFAULT_OUT, FORMATTER, add_config_argument, evaluate, make_folder, output_folder, written

_REPORT_DESCRIPTION = """\
Evaluate the robot and trajectory of CONFIG (default: the paper's example;
any member of the family) by both inverse-dynamics methods and write
DIR/report.html: one HTML file that opens offline (images and data
embedded, no scripts) with

  - the robot's parameters with units: the paper's robot marking which the
    config set and which are defaults (derived ones included); another
    member one table per part (platform, each chain joint, each leg)
  - a 3-D view of the robot, as 'paradyn draw' draws it
  - the motion, the strokes, stroke rates and accelerations, the actuator
    forces and powers of every leg, the joint reactions
  - a table of peaks per leg, the singularity measure along the motion
  - workspace slices through the motion (a six-coordinate member's
    constant-orientation workspace at the motion's mean orientation)
  - the joint limits of [limits] and the samples past them
  - a verification: the power balance, the Newton-Euler residual and the
    agreement of the two methods, each against a relative tolerance
"""


def add_command(commands):
    """Add ``report`` to the sub-commands of ``paradyn``."""
    report = commands.add_parser("report", help="write a self-contained HTML report of a run",
                                 description=_REPORT_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(report)
    report.add_argument("--out", metavar="DIR", default=DEFAULT_OUT,
                        help=f"folder for report.html (default: {DEFAULT_OUT})")
    report.set_defaults(command=report_command)


def report_command(args) -> int:
    """``paradyn report``: evaluate by both methods, write DIR/report.html."""
    from ..viz.report import write_report
    out = output_folder(args.out)
    setup, title, (results, reactions) = evaluate(args.config, ("virtual_powers", "newton_euler"))
    make_folder(out, "--out")
    path = written(lambda: write_report(out / "report.html", setup.robot, setup.config, results, reactions,
                                        title=title))
    print(f"wrote {path}")
    return 0
