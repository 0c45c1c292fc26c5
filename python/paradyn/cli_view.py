"""The ``paradyn report``, ``paradyn draw`` and ``paradyn animate`` commands.

They evaluate a config as ``paradyn run`` does (same robot, motion and
singularity check, same one-line errors with exit code 2) and write what an
engineer looks at: a self-contained HTML report, a 3-D drawing of the robot
at one instant, an animation of the run. Each file is written whole or not
at all. :func:`add_commands` adds them to the ``paradyn`` parser.
"""

import argparse
import math
import pathlib

from . import cli
from .config import load_config
from .drawing import ANIMATION_SUFFIXES, check_animation_path, save_animation, save_drawing
from .errors import ParadynError, PoseError
from .limits import check_singularity
from .report import write_report

DEFAULT_DRAWING = "robot.png"
DEFAULT_ANIMATION = "robot.gif"

_REPORT_DESCRIPTION = """\
Evaluate the robot and trajectory of CONFIG (default: the paper's example)
by both inverse-dynamics methods and write DIR/report.html: one HTML file
that opens offline (images and data embedded, no scripts) with

  - the robot's parameters with units, marking which the config set and
    which are defaults (derived ones included: l0, centres of mass, inertias)
  - the motion, the strokes, stroke rates and accelerations, the actuator
    forces and powers (the paper's Figs. 3-5), the joint reactions
  - a table of peaks, the joint limits of [limits] and the samples past them
  - a verification: the power balance, the Newton-Euler residual and the
    agreement of the two methods, each against a relative tolerance
"""

_DRAW_DESCRIPTION = """\
Draw the robot of CONFIG (default: the paper's example) at time T of its
trajectory, in 3-D: the base with its Hooke joints A1, B1, C1, the legs
(cylinder from A1, piston from A3 to the ball joint A4) coloured by their
actuator force, the platform A4 B4 C4 and the passive leg D (link 1 from D1
to G). The sample nearest T is drawn; its time is in the title.
"""

_ANIMATE_DESCRIPTION = """\
Animate the robot of CONFIG (default: the paper's example) along its
trajectory, beside the actuator forces with a time cursor. FILE is a .gif,
or a .mp4 when ffmpeg is installed. Frames are samples evenly spaced over the
run.
"""


def add_commands(subparsers):
    """Add ``report``, ``draw`` and ``animate`` to the sub-parsers of ``paradyn``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        What ``ArgumentParser.add_subparsers`` returned; each command's
        handler is its ``command`` default, returning an exit code.
    """
    formatter = argparse.RawDescriptionHelpFormatter
    report = subparsers.add_parser("report", help="write a self-contained HTML report of a run",
                                   description=_REPORT_DESCRIPTION, formatter_class=formatter)
    _config_argument(report)
    report.add_argument("--out", metavar="DIR", default=cli.DEFAULT_OUT,
                        help=f"folder for report.html (default: {cli.DEFAULT_OUT})")
    report.set_defaults(command=report_command)

    draw = subparsers.add_parser("draw", help="draw the robot in 3-D at one instant",
                                 description=_DRAW_DESCRIPTION, formatter_class=formatter)
    _config_argument(draw)
    draw.add_argument("--time", metavar="T", type=float, default=0.0,
                      help="time of the pose to draw, s (default: 0)")
    draw.add_argument("--out", metavar="FILE", default=DEFAULT_DRAWING,
                      help=f"PNG file to write (default: {DEFAULT_DRAWING})")
    draw.set_defaults(command=draw_command)

    animate = subparsers.add_parser("animate", help="animate the robot along its trajectory",
                                    description=_ANIMATE_DESCRIPTION, formatter_class=formatter)
    _config_argument(animate)
    animate.add_argument("--out", metavar="FILE", default=DEFAULT_ANIMATION,
                         help=f"{' or '.join(ANIMATION_SUFFIXES)} file to write "
                              f"(default: {DEFAULT_ANIMATION})")
    animate.add_argument("--frames", metavar="N", type=_frames, default=60,
                         help="number of frames (default: 60)")
    animate.add_argument("--fps", metavar="N", type=_frames, default=15,
                         help="frames per second (default: 15)")
    animate.set_defaults(command=animate_command)


def report_command(args) -> int:
    """``paradyn report``: evaluate by both methods, write DIR/report.html."""
    out = pathlib.Path(args.out)
    if out.exists() and not out.is_dir():
        raise ParadynError(f"--out {out}: exists and is not a folder")
    config, robot, title, (results, reactions) = _evaluate(args.config, ("virtual_powers", "newton_euler"))
    _make_folder(out, "--out")
    path = _written(lambda: write_report(out / "report.html", robot, config, results, reactions, title=title))
    print(f"wrote {path}")
    return 0


def draw_command(args) -> int:
    """``paradyn draw``: the robot at the sample nearest ``--time``, as a PNG file."""
    out = pathlib.Path(args.out)
    if out.suffix.lower() != ".png":
        raise ParadynError(f"--out {out}: expected a .png file")
    if not math.isfinite(args.time):
        raise ParadynError(f"--time {args.time}: expected a finite time (s)")
    _, robot, title, (results,) = _evaluate(args.config)
    t = results["t"]
    step = (t[-1] - t[0]) / max(len(t) - 1, 1)
    if not t[0] - step / 2 <= args.time <= t[-1] + step / 2:
        raise ParadynError(f"--time {args.time:g}: outside the motion, t = {t[0]:g} .. {t[-1]:g} s")
    index = int(abs(t - args.time).argmin())
    _make_folder(out.parent, f"--out {out}")
    _written(lambda: save_drawing(robot, results, index, out, title=title))
    print(f"{title}: t = {t[index]:g} s (sample {index})")
    print(f"wrote {out}")
    return 0


def animate_command(args) -> int:
    """``paradyn animate``: the robot along the run, as a GIF or MP4 file."""
    out = pathlib.Path(args.out)
    try:
        check_animation_path(out)
    except ValueError as error:
        raise ParadynError(f"--out {error}") from None
    _, robot, title, (results,) = _evaluate(args.config)
    _make_folder(out.parent, f"--out {out}")
    frames = _written(lambda: save_animation(robot, results, out, frames=args.frames, fps=args.fps,
                                             title=title))
    print(f"{title}: {frames} frames at {args.fps} frames/s")
    print(f"wrote {out}")
    return 0


def _config_argument(parser):
    parser.add_argument("config", nargs="?", metavar="CONFIG",
                        help="TOML config file (default: the paper's example)")


def _evaluate(config_path, methods=("virtual_powers",)):
    """Load a config and evaluate its motion by each of `methods`, as ``paradyn run`` does.

    Returns
    -------
    config, robot, title, list of Results
        `title` says what was run: ``paradyn: <config>, <motion>``.
    """
    config = load_config(config_path)
    robot = cli._robot(config, config_path)
    motion, source = cli._motion(config.trajectory, robot)
    what = config_path or cli._PAPER_EXAMPLE
    try:
        results = [robot.run(motion, method=method) for method in methods]
        check_singularity(results[0], config.limits)
    except PoseError as error:
        raise PoseError(f"{what}: {source}: {error}") from None  # which trajectory
    return config, robot, f"paradyn: {what}, {source}", results


def _make_folder(folder, option):
    """Create `folder` if needed, or raise a ParadynError naming `option`."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        reason = error.strerror or error
        raise ParadynError(f"{option}: cannot create the folder {folder}: {reason}") from None


def _written(write):
    """Call `write`; an OSError becomes one line naming the file."""
    try:
        return write()
    except OSError as error:
        raise ParadynError(f"cannot write {error.filename}: {error.strerror or error}") from None


def _frames(text):
    """argparse type: an integer of at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value
