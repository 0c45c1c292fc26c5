"""The ``paradyn`` command: evaluate a robot and a trajectory, write CSV and plots.

Every failure caused by the input (config, motion file, a pose the legs cannot
take, an output folder that cannot be written) is printed as one line,
``paradyn: error: <message>``, with exit code 2, and leaves the output folder
as it was: the evaluation runs to the end before any file is written, and
each file is replaced whole or not at all. ``results.csv`` is written before
the plots, so once it is replaced it holds this run's results.
"""

import argparse
import pathlib
import sys

import numpy as np

from . import __version__
from .config import load_config
from .errors import ConfigError, ParadynError, PoseError
from .motion import cosine_motion, read_motion_csv
from .plots import save_plots
from .results_csv import write_results_csv
from .robot import LEGS, Robot

DEFAULT_OUT = "paradyn-out"
_PAPER_EXAMPLE = "the paper's example (section 4)"

_DESCRIPTION = """\
Inverse kinematics and dynamics of the 3-DOF parallel robot with prismatic
actuators of D. Zhang and St. Staicu ("Dynamics analysis of the 3-DOF
parallel robot with prismatic actuators"): three legs A, B, C of variable
length (Hooke joint, actuated prismatic joint, ball joint) and a passive leg D
hold a triangular platform. Given the platform's motion (height z of its
centre and the angles alpha1, alpha2 of the passive leg's Hooke joint),
paradyn computes at every instant the actuator strokes, stroke rates and
accelerations, the base Hooke joint angles, and the forces and powers the
three actuators must deliver (method of virtual powers, eq. (19)-(21)).

"paradyn run" alone evaluates the paper's example (section 4, the motion of
eq. (5)) and writes results.csv (every quantity at every sample), power.png
(the paper's Figs. 3-5), force.png and stroke.png into ./paradyn-out; a TOML
config file changes the robot or the trajectory.
"""

_EPILOG = """\
examples:
  paradyn run                          the paper's example, into ./paradyn-out
  paradyn run robot.toml --out runs/1  your robot and trajectory
  paradyn run --help                   what a run computes and writes
"""

_RUN_DESCRIPTION = """\
Evaluate the robot and trajectory of a TOML config file (CONFIG) and write
the results into the folder DIR.

Without CONFIG, run the paper's example (section 4): platform edge l = 0.75 m,
l1 = 0.65 m, l2 = 1.2 m, l3 = 1.25 m, l5 = 0.25 m, l6 = 0.1 m; masses 1, 2.5,
1.5 and 5 kg; and the motion of eq. (5),
    z      = l1 + l6 + z* (1 - cos(2 pi t / T))
    alphai =          alphai* (1 - cos(2 pi t / T))     (i = 1, 2)
with z* = 0.1 m, alpha1* = pi/12, alpha2* = pi/18, T = 3 s, sampled at
t = 0, 0.01, ..., 3 s (301 samples).

CONFIG (TOML, SI units) sets only what differs from the example, e.g.
    [platform]
    mass = 8.0                   # kg
    [trajectory]
    z_amplitude = 0.05           # z*, m
or, to follow sampled poses, kind = "csv" and file = "motion.csv" (columns
t, z, alpha1, alpha2). All keys: python -m pydoc paradyn.config

Files written into DIR (created if needed; SI units):
  results.csv  one row per sample: t, z, alpha1, alpha2 and their first
               (_dot) and second (_ddot) derivatives, lambda_D, then for each
               actuator X in A, B, C: stroke_X, stroke_rate_X, stroke_accel_X,
               phi10_X, phi21_X, force_X, power_X
  power.png    the power of each actuator against time (the paper's Figs. 3-5)
  force.png    the three actuator forces
  stroke.png   the strokes and stroke rates
and a summary is printed: peak force, peak power and stroke range of each
actuator.

A run that fails (bad config, bad motion file, a pose the legs cannot take)
prints one line "paradyn: error: ..." (exit code 2) and writes nothing: the
files of an earlier run in DIR are kept as they were. Files are replaced
whole, never left half-written.
"""


class _UsageError(Exception):
    """A bad command line; ``prog`` is the (sub)command whose help to suggest."""

    def __init__(self, message, prog):
        super().__init__(f"{message} (see '{prog} --help')")


class _Parser(argparse.ArgumentParser):
    # argparse prints the usage and exits; raise instead, so that main() reports
    # it in one line and returns the exit code rather than exiting the caller.
    def error(self, message):
        raise _UsageError(message, self.prog)


def main(argv=None) -> int:
    """Run the ``paradyn`` command.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the command name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit code: 0 on success, 2 on bad input (after printing one line
        ``paradyn: error: <message>`` to stderr), 130 when interrupted.
    """
    parser = _parser()
    try:
        args = parser.parse_args(argv)
        args.command(args)
    except SystemExit as done:  # --help and --version
        return done.code or 0
    except (_UsageError, ParadynError) as error:
        print(f"paradyn: error: {error}", file=sys.stderr)
        return 2
    except MemoryError:
        print("paradyn: error: out of memory (too many samples?)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("paradyn: interrupted", file=sys.stderr)
        return 130
    return 0


def _parser():
    formatter = argparse.RawDescriptionHelpFormatter
    parser = _Parser(prog="paradyn", description=_DESCRIPTION, epilog=_EPILOG,
                     formatter_class=formatter)
    parser.add_argument("--version", action="version", version=f"paradyn {__version__}")
    commands = parser.add_subparsers(title="commands", metavar="COMMAND", required=True)
    run = commands.add_parser(
        "run", help="evaluate a robot and trajectory; write results.csv and plots",
        description=_RUN_DESCRIPTION, epilog=_EPILOG, formatter_class=formatter,
    )
    run.add_argument("config", nargs="?", metavar="CONFIG",
                     help="TOML config file (default: the paper's example)")
    run.add_argument("--out", metavar="DIR", default=DEFAULT_OUT,
                     help=f"folder for results.csv and the plots (default: {DEFAULT_OUT})")
    run.set_defaults(command=_run)
    return parser


def _run(args):
    """``paradyn run``: evaluate, then write the files and print the summary."""
    config = load_config(args.config)
    try:
        robot = Robot(**config.robot)
    except ConfigError as error:
        raise ConfigError(f"{args.config}: {error}") from None  # Robot does not know the file
    motion, source = _motion(config.trajectory, robot)
    what = args.config or _PAPER_EXAMPLE
    try:
        results = robot.run(motion)
    except PoseError as error:
        raise PoseError(f"{what}: {source}: {error}") from None  # which trajectory

    title = f"paradyn: {what}, {source}"
    written = _write(pathlib.Path(args.out), results, title)
    print(f"{title}: {len(motion.t)} samples, t = {motion.t[0]:g} .. {motion.t[-1]:g} s")
    print()
    print(summary_table(results))
    print()
    print(f"wrote {', '.join(str(path) for path in written)}")


def _motion(trajectory, robot):
    """The motion of a :class:`~paradyn.config.Trajectory`, and what it is."""
    if trajectory.kind == "csv":
        return read_motion_csv(trajectory.file), f"motion file {trajectory.file}"
    t = np.linspace(0.0, trajectory.duration, trajectory.samples)
    motion = cosine_motion(
        t, home_height=robot.home_height, z_amplitude=trajectory.z_amplitude,
        alpha1_amplitude=trajectory.alpha1_amplitude,
        alpha2_amplitude=trajectory.alpha2_amplitude, period=trajectory.period,
    )
    return motion, "motion of eq. (5)"


def _write(out, results, title):
    """Write results.csv, then the plots, into the folder `out`; return the paths."""
    if out.exists() and not out.is_dir():
        raise ParadynError(f"--out {out}: exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ParadynError(f"--out {out}: cannot create the folder: {error.strerror}") from None
    csv_path = out / "results.csv"
    try:
        write_results_csv(csv_path, results)
        return [csv_path, *save_plots(results, out, title=title)]
    except OSError as error:
        reason = error.strerror or error
        raise ParadynError(f"cannot write {error.filename or out}: {reason}") from None


def summary_table(results):
    """The per-actuator summary printed by ``paradyn run``.

    Parameters
    ----------
    results : Results
        Of :meth:`paradyn.Robot.run`.

    Returns
    -------
    str
        One header line and one line per actuator A, B, C: peak ``|force|``
        (N), peak ``|power|`` (W) and the stroke range ``min .. max`` (m).
    """
    rows = [("actuator", "peak |force| (N)", "peak |power| (W)", "stroke range (m)")]
    for i, leg in enumerate(LEGS):
        stroke = results["stroke"][:, i]
        rows.append((
            leg,
            _fixed(np.max(np.abs(results["force"][:, i])), 2),
            _fixed(np.max(np.abs(results["power"][:, i])), 3),
            f"{_fixed(stroke.min(), 4)} .. {_fixed(stroke.max(), 4)}",
        ))
    widths = [max(len(cell) for cell in column) for column in zip(*rows)]
    # Actuator names to the left, numbers to the right.
    return "\n".join(
        "  ".join(cell.rjust(width) if j else cell.ljust(width)
                  for j, (cell, width) in enumerate(zip(row, widths)))
        for row in rows
    )


def _fixed(value, digits):
    """`value` with `digits` decimals, and no "-0.00" for a tiny negative number."""
    return f"{round(float(value), digits) + 0.0:.{digits}f}"
