"""What every ``paradyn`` command shares: the argument parser that reports a
bad command line in one line, the config argument, loading a config into a
robot, its motion, the output folder, and one-line errors for files that
cannot be written."""

import argparse
import pathlib
import re
import textwrap
from dataclasses import dataclass

from ..arrays import NON_NEGATIVE, POSITIVE, number_problem
from ..errors import ParadynError, PoseError
from ..io.config import Config, load_config
from ..robot import Robot
from ..runner import MotionSource
from ..limits import LIMIT_KEYS

DEFAULT_OUT = "paradyn-out"
"""The output folder of ``paradyn run`` and ``paradyn report``."""

PAPER_EXAMPLE = "the paper's example (section 4)"
"""What a command run without CONFIG says it ran."""

EPILOG = """\
examples:
  paradyn run                          the paper's example, into ./paradyn-out
  paradyn run examples/gough_stewart.toml
                                       a preset: the Gough-Stewart platform
  paradyn run robot.toml --out runs/1  your robot and trajectory
  paradyn run --help                   what a run computes and writes
  paradyn report                       one self-contained HTML report
  paradyn draw --time 1.5              a 3-D drawing of the robot at t = 1.5 s
  paradyn animate --out robot.gif      the robot following the motion
  paradyn fk 0.05 0.1 0.02             the poses of given strokes, one per leg
  paradyn workspace --out ws           the workspace and its quality maps
  paradyn workspace examples/gough_stewart.toml --position z=1.05
                                       the orientation workspace at a position
  paradyn simulate --payload 1.3       computed torque and stroke PD, wrong payload
  paradyn export-mjcf --out robot.xml  the robot as a MuJoCo model
  paradyn size robot.toml              cylinders, valves, pump, natural frequencies
  paradyn excite --duration 20         an exciting motion for identification
  paradyn identify robot.toml run.csv  masses and friction from a measured run
  paradyn study study.toml             a design study: sweep or optimise on a Dask cluster
"""

FORMATTER = argparse.RawDescriptionHelpFormatter


class UsageError(Exception):
    """A bad command line; the message suggests the (sub)command's help."""

    def __init__(self, message, prog):
        super().__init__(f"{message} (see '{prog} --help')")


class Parser(argparse.ArgumentParser):
    """An ArgumentParser that raises :class:`UsageError` instead of printing
    the usage and exiting, so that ``main`` reports it in one line and returns
    the exit code rather than exiting the caller."""

    def error(self, message):
        raise UsageError(message, self.prog)


def add_config_argument(parser):
    """The optional CONFIG argument of every command."""
    parser.add_argument("config", nargs="?", metavar="CONFIG",
                        help="TOML config file (default: the paper's example)")


@dataclass(frozen=True)
class Setup:
    """A loaded config and its robot.

    Attributes
    ----------
    config : Config
    robot : Robot
    what : str
        What is run, for titles and messages: the config's path as given,
        or :data:`PAPER_EXAMPLE`.
    """

    config: Config
    robot: Robot
    what: str

    def motion_source(self):
        """The :class:`~paradyn.runner.MotionSource` of the config's trajectory."""
        return MotionSource(self.config.trajectory, self.robot)

    def limits_given(self):
        """The config's ``[limits]`` as keyword arguments of the workspace
        functions (:data:`paradyn.limits.LIMIT_KEYS`; None: their default)."""
        return {key: getattr(self.config.limits, key) for key in LIMIT_KEYS}


def load(path):
    """Load the config at `path` (None: the paper's example) and make its robot.

    Raises
    ------
    ConfigError
        Naming the file: a bad file, a value the robot refuses, or a family
        member (see :meth:`paradyn.Robot.from_config`).
    """
    config = load_config(path)
    return Setup(config, Robot.from_config(config), path or PAPER_EXAMPLE)


def evaluate(path, methods=("virtual_powers",)):
    """Load a config and evaluate its whole motion by each of `methods`, as
    ``paradyn run`` does (the model refuses a singular sample).

    Returns
    -------
    setup : Setup
    title : str
        What was run: ``paradyn: <config>, <motion>``.
    results : list of Results
        One per method.
    """
    setup = load(path)
    source = setup.motion_source()
    motion = source.whole()
    try:
        results = [setup.robot.run(motion, method=method) for method in methods]
    except PoseError as error:
        raise PoseError(f"{setup.what}: {source.description}: {error}") from None  # which trajectory
    return setup, f"paradyn: {setup.what}, {source.description}", results


def output_folder(text):
    """The folder of ``--out``, as a path; a ParadynError if it is a file."""
    out = pathlib.Path(text)
    if out.exists() and not out.is_dir():
        raise ParadynError(f"--out {out}: exists and is not a folder")
    return out


def output_file(text, suffix, article="a"):
    """The file of ``--out``, as a path; a ParadynError unless it ends in `suffix` (".png")."""
    out = pathlib.Path(text)
    if out.suffix.lower() != suffix:
        raise ParadynError(f"--out {out}: expected {article} {suffix} file")
    return out


def make_folder(folder, option):
    """Create `folder` if needed, or raise a ParadynError naming `option`."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        reason = error.strerror or error
        raise ParadynError(f"{option}: cannot create the folder {folder}: {reason}") from None


def written(write):
    """Call `write`; an OSError becomes one line naming the file."""
    try:
        return write()
    except OSError as error:
        raise ParadynError(f"cannot write {error.filename}: {error.strerror or error}") from None


def finite_number(text, sign=None):
    """argparse type: a finite float (of `sign`, see :func:`paradyn.arrays.number_problem`)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    problem = number_problem(value, sign)
    if problem:
        raise argparse.ArgumentTypeError(f"{problem}, got {text!r}")
    return value


def positive_number(text):
    """argparse type: a finite float above 0."""
    return finite_number(text, POSITIVE)


def non_negative_number(text):
    """argparse type: a finite float of at least 0."""
    return finite_number(text, NON_NEGATIVE)


def positive_integer(text):
    """argparse type: an integer of at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value


TERMINAL_WIDTH = 100
"""The width (characters) a command's printed tables and sentences keep within."""


def wrapped(text, indent=""):
    """`text` broken into lines of at most TERMINAL_WIDTH characters, the
    first indented by `indent` and the rest by two more spaces; a short
    group in parentheses ("(leg E)") stays on one line."""
    kept = re.sub(r"\([^()]{1,12}\)", lambda group: group[0].replace(" ", "\0"), text)
    return textwrap.fill(kept, TERMINAL_WIDTH, initial_indent=indent, subsequent_indent=indent + "  ",
                         break_long_words=False, break_on_hyphens=False).replace("\0", " ")


def say(text):
    """Print `text` (a sentence, or several lines of them) wrapped to TERMINAL_WIDTH."""
    print("\n".join(wrapped(line) if line else "" for line in str(text).splitlines()))


def fixed(value, digits):
    """`value` with `digits` decimals, and no "-0.00" for a tiny negative number."""
    return f"{round(float(value), digits) + 0.0:.{digits}f}"
