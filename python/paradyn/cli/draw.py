"""``paradyn draw``: a 3-D drawing of the robot at one instant, as a PNG file."""

from ..arrays import number_problem
from ..errors import ParadynError
from ..viz.drawing import COLOUR_BY, VIEW, save_drawing
from .common import (FORMATTER, add_config_argument, evaluate, finite_number, make_folder, output_file, positive_integer,
                     written)

DEFAULT_DRAWING = "robot.png"

_DRAW_DESCRIPTION = """\
Draw the robot of CONFIG (default: the paper's example) at time T of its
trajectory, in 3-D: the base through the legs' base points (and each PUS
leg's rail), every leg (UPS: cylinder from its Hooke joint X1, piston from
X3 to the ball joint X4; PUS: slider on its rail at X1, rod to X4)
coloured by its actuator force, the platform through the ball joints, and
the passive chain through its joints to G unless all its bodies are
massless (the paper's passive leg D, link 1 from D1 to G). The sample
nearest T is drawn; its time is in the title.
"""


def add_command(commands):
    """Add ``draw`` to the sub-commands of ``paradyn``."""
    draw = commands.add_parser("draw", help="draw the robot in 3-D at one instant",
                               description=_DRAW_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(draw)
    draw.add_argument("--time", metavar="T", type=float, default=0.0,
                      help="time of the pose to draw, s (default: 0)")
    draw.add_argument("--out", metavar="FILE", default=DEFAULT_DRAWING,
                      help=f"PNG file to write (default: {DEFAULT_DRAWING})")
    add_view_argument(draw)
    draw.add_argument("--colour-by", choices=COLOUR_BY, default=COLOUR_BY[0],
                      help="colour the legs by actuator force, or each in its own colour (default: force)")
    draw.add_argument("--dpi", metavar="N", type=positive_integer, default=120,
                      help="pixels per inch of the 8 x 6 in picture (default: 120)")
    draw.set_defaults(command=draw_command)


def add_view_argument(parser):
    """The ``--view ELEV AZIM`` option of ``draw`` and ``animate``."""
    parser.add_argument("--view", metavar=("ELEV", "AZIM"), nargs=2, type=finite_number, default=VIEW,
                        help=f"elevation and azimuth of the view, degrees (default: {VIEW[0]:g} {VIEW[1]:g})")


def draw_command(args) -> int:
    """``paradyn draw``: the robot at the sample nearest ``--time``, as a PNG file."""
    out = output_file(args.out, ".png")
    if number_problem(args.time):
        raise ParadynError(f"--time {args.time}: expected a finite time (s)")
    setup, title, (results,) = evaluate(args.config)
    t = results["t"]
    step = (t[-1] - t[0]) / max(len(t) - 1, 1)
    if not t[0] - step / 2 <= args.time <= t[-1] + step / 2:
        raise ParadynError(f"--time {args.time:g}: outside the motion, t = {t[0]:g} .. {t[-1]:g} s")
    index = int(abs(t - args.time).argmin())
    make_folder(out.parent, f"--out {out}")
    written(lambda: save_drawing(setup.robot, results, index, out, title=title, view=tuple(args.view),
                                 colour_by=args.colour_by, dpi=args.dpi))
    print(f"{title}: t = {t[index]:g} s (sample {index})")
    print(f"wrote {out}")
    return 0
