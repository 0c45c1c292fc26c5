"""``paradyn run``: evaluate a robot and a trajectory, write CSV and plots.

Every failure caused by the input (config, motion file, a pose the legs cannot
take, an output folder that cannot be written) is printed as one line,
``paradyn: error: <message>``, with exit code 2, and leaves the output folder
as it was: the evaluation runs to the end before any file is written, and
each file is replaced whole or not at all. ``results.csv`` is written before
the plots, so once it is replaced it holds this run's results.
"""

import dataclasses
import sys

import numpy as np

from ..arrays import ROUND_OFF, negligible
from ..errors import LimitError, ParadynError, PoseError
from ..io.results_csv import reaction_keys
from ..runner import run_to_folder
from ..robot import actuator_unit
from ..viz.plots import save_plots, save_reactions_plot
from .common import DEFAULT_OUT, EPILOG, FORMATTER, add_config_argument, fixed, load, output_folder, say, wrapped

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

CONFIG (TOML, SI units) is either the paper's robot, setting only what
differs from the example, e.g.
    [platform]
    mass = 8.0                   # kg
    [trajectory]
    z_amplitude = 0.05           # z*, m
or any member of the family: [[chain]] tables (the passive chain, whose
joint coordinates, by name, are q) and as many [[leg]] tables (UPS, PUS or RUS),
e.g. examples/gough_stewart.toml; its cosine motion takes NAME_amplitude
per coordinate, q = home + amplitude (1 - cos(2 pi t / T)). To follow
sampled poses: kind = "csv" and file = "motion.csv" (columns t and the
coordinates by name). All keys: python -m pydoc paradyn.schema

Files written into DIR (created if needed; SI units):
  results.csv  one row per sample: t, each coordinate by name (the paper's
               z, alpha1, alpha2), their first (_dot) and second (_ddot)
               derivatives, the paper's lambda_D, then for each leg X:
               stroke_X, stroke_rate_X, stroke_accel_X, phi10_X, phi21_X,
               force_X, power_X
  power.png    the power of each actuator against time (the paper's Figs. 3-5)
  force.png    the actuator forces
  stroke.png   the strokes and stroke rates
and a summary is printed: peak force, peak power and stroke range of each
actuator, and the largest singularity measure. results.csv ends with
jacobian_cond (the singularity measure: the Jacobian's normalised Frobenius
condition number, its revolute columns scaled by the robot's size; 1 when
isotropic) and, with --on-limit warn, limit_violated (0 or 1).

With --reactions, also (Newton-Euler, body by body; SI units, base axes):
  reactions.csv  t, then for each leg X: ball_force_X_{x,y,z},
                 prismatic_force_X_{x,y,z}, prismatic_moment_X_{x,y,z},
                 hooke_force_X_{x,y,z}, hooke_moment_X_{x,y,z}; then the
                 passive chain's, per coordinate NAME:
                 chain_force_NAME_{x,y,z}, chain_moment_NAME_{x,y,z}
                 (the paper's robot: passive_prismatic_force_{x,y,z},
                 passive_prismatic_moment_{x,y,z},
                 platform_hooke_force_{x,y,z}, platform_hooke_moment_{x,y,z});
                 then newton_euler_force_X, the actuator forces by Newton-Euler
  reactions.png  the magnitude of every reaction against time
and a table of their peaks, and how closely Newton-Euler's actuator forces
agree with the virtual powers' (force_X is the same with and without
--reactions).

Joint limits ([limits] in CONFIG: stroke_min, stroke_max, force_max,
hooke_angle_max, ball_angle_max, platform_tilt_max; a limit not set is not
checked) are checked at every sample: a violation stops the run, or with
--on-limit warn (on_limit = "warn") is reported once per limit with its
first and worst sample. A singular pose, whose singularity measure (of the
Jacobian or of a leg) is above singularity_condition (default 1e8), always
stops the run. Long runs are evaluated and written in chunks, with a
progress bar on a terminal (--quiet: none).

A run that fails (bad config, bad motion file, a pose the legs cannot take
or a singular one, a joint limit) prints one line "paradyn: error: ..."
(exit code 2) and writes nothing: the files of an earlier run in DIR are
kept as they were. Files are replaced whole, never left half-written;
Ctrl-C stops with exit code 130.
"""


def add_command(commands):
    """Add ``run`` to the sub-commands of ``paradyn``."""
    run = commands.add_parser(
        "run", help="evaluate a robot and trajectory; write results.csv and plots",
        description=_RUN_DESCRIPTION, epilog=EPILOG, formatter_class=FORMATTER,
    )
    add_config_argument(run)
    run.add_argument("--out", metavar="DIR", default=DEFAULT_OUT,
                     help=f"output folder (default: {DEFAULT_OUT})")
    run.add_argument("--reactions", action="store_true",
                     help="also compute every joint's reaction (Newton-Euler) into reactions.csv "
                          "and reactions.png")
    run.add_argument("--on-limit", choices=("error", "warn"), default=None,
                     help="when a sample passes a joint limit of the config's [limits]: stop "
                          "(error, the default) or go on, report and flag the samples (warn)")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.set_defaults(command=run_command)


def run_command(args):
    """``paradyn run``: evaluate and write chunk by chunk, then plot and summarise."""
    # The inputs, each read once: the config, its robot and limits, the folder, the motion.
    setup = load(args.config)
    robot, what = setup.robot, setup.what
    limits = setup.config.limits
    if args.on_limit is not None:
        limits = dataclasses.replace(limits, on_limit=args.on_limit)
    out = output_folder(args.out)
    source = setup.motion_source()
    # The run, streaming results.csv; then the plots and the summary.
    try:
        summary = run_to_folder(robot, source, out, limits=limits, reactions=args.reactions,
                                progress=not args.quiet)
        title = f"paradyn: {what}, {source.description}"
        files = summary.files + save_plots(summary.plotted, out, title=title)
        if args.reactions:
            files.append(save_reactions_plot(summary.plotted, out, title=title))
        else:
            _remove_stale(out, ("reactions.csv", "reactions.png"))
    except (PoseError, LimitError) as error:
        raise type(error)(f"{what}: {source.description}: {error}") from None  # which trajectory
    except OSError as error:
        reason = error.strerror or error
        raise ParadynError(f"cannot write {error.filename or out}: {reason}") from None

    first, last = summary.t_range
    print(f"{title}: {summary.samples} samples, t = {first:g} .. {last:g} s")
    print()
    print(summary_table(summary.peaks, robot.legs, robot.actuator_joints))
    say(f"largest singularity measure {summary.peaks['singularity_measure']:.4g} "
        f"(singular above {robot.model.singularity_condition:g})")
    if args.reactions:
        print()
        print(reactions_table(summary.peaks, robot))
        scale = max(1.0, float(summary.peaks["force"].max()))
        difference, unit = summary.peaks["newton_euler_difference"], actuator_unit(robot.actuator_joints, "force")
        say(f"actuator forces: Newton-Euler's agree with the virtual powers' to {difference:.3g} {unit} "
            f"({difference / scale:.1e} of the peak)")
    for line in summary.limit_report:
        print(f"paradyn: warning: {line}", file=sys.stderr)
    print()
    print(f"wrote {', '.join(str(path) for path in files)}")


def _remove_stale(out, names):
    """Remove files an earlier run left that this run does not replace."""
    for name in names:
        (out / name).unlink(missing_ok=True)


def summary_table(peaks, legs, actuator_joints):
    """The per-actuator summary printed by ``paradyn run``.

    Parameters
    ----------
    peaks : dict
        ``force`` and ``power`` (peak absolute values) and ``stroke_min``,
        ``stroke_max``, each of shape (n,), as :func:`paradyn.runner.run_to_folder`
        gathers them.
    legs : sequence of str
        The legs' names, in order.
    actuator_joints : sequence of str
        The joint each actuator drives (:attr:`paradyn.Robot.actuator_joints`),
        which gives their units.

    Returns
    -------
    str
        One header line and one line per actuator: peak ``|force|`` (N; a
        crank's torque, N m), peak ``|power|`` (W) and the stroke range
        ``min .. max`` (m; a crank's angle, rad).
    """
    rows = [("actuator", f"peak |force| ({actuator_unit(actuator_joints, 'force')})", "peak |power| (W)",
             f"stroke range ({actuator_unit(actuator_joints, 'stroke')})")]
    for i, leg in enumerate(legs):
        rows.append((
            leg,
            fixed(peaks["force"][i], 2),
            fixed(peaks["power"][i], 3),
            f"{fixed(peaks['stroke_min'][i], 4)} .. {fixed(peaks['stroke_max'][i], 4)}",
        ))
    return table_text(rows)


_JOINTS = {
    "ball_force": ("ball joint force", "N"),
    "prismatic_force": ("prismatic joint force", "N"),
    "prismatic_moment": ("prismatic joint moment", "N m"),
    "hooke_force": ("Hooke joint force", "N"),
    "hooke_moment": ("Hooke joint moment", "N m"),
    "passive_prismatic_force": ("passive prismatic force", "N"),
    "passive_prismatic_moment": ("passive prismatic moment", "N m"),
    "platform_hooke_force": ("platform Hooke force", "N"),
    "platform_hooke_moment": ("platform Hooke moment", "N m"),
    "chain_force": ("chain joint force", "N"),
    "chain_moment": ("chain joint moment", "N m"),
}


def reactions_table(peaks, robot):
    """Peak magnitudes of the joint reactions, as ``paradyn run --reactions``
    prints them: per leg, then the passive chain's (per coordinate; the
    paper's leg D by its joints' names)."""
    rows = [("joint", *(f"leg {leg}" for leg in robot.legs), "unit")]
    leg_keys, chain_keys = reaction_keys(robot.is_paper)[:5], reaction_keys(robot.is_paper)[5:]
    scale = float(np.max(peaks["force"]))
    zero = []  # what is zero by construction along the motion: a sentence, not rows of 0.00
    for key in leg_keys:
        joint, unit = _JOINTS[key]
        if all(negligible(v, scale) for v in peaks[key]):
            zero.append(joint)
            continue
        rows.append((f"peak |{joint}|", *(_reaction(v) for v in peaks[key]), unit))
    blank = ("",) * (len(robot.legs) - 1)
    for key in chain_keys:
        joint, unit = _JOINTS[key]
        values = [peaks[key]] if robot.is_paper else list(peaks[key])
        names = ["leg D"] if robot.is_paper else list(robot.coordinates)
        kept = [(name, v) for name, v in zip(names, values) if not negligible(v, scale)]
        if len(kept) < len(names):
            zero.append(f"{joint} ({', '.join(n for n, v in zip(names, values) if negligible(v, scale))})")
        rows += [(f"peak |{joint}| ({name})", _reaction(v), *blank, unit) for name, v in kept]
    text = table_text(rows)
    if zero:
        text += "\n" + wrapped(f"zero along the motion (below {ROUND_OFF:g} of the peak force, round-off): "
                                + "; ".join(zero))
    return text


def table_text(rows):
    """Rows of cells as aligned text: the first column to the left, numbers to the right."""
    widths = [max(len(cell) for cell in column) for column in zip(*rows)]
    return "\n".join(
        "  ".join(cell.rjust(width) if j else cell.ljust(width)
                  for j, (cell, width) in enumerate(zip(row, widths))).rstrip()
        for row in rows
    )


def _reaction(value):
    """A reaction's peak: two decimals, or two significant digits below 0.005 (not a 0.00 that is not zero)."""
    return fixed(value, 2) if abs(value) >= 0.005 else f"{float(value):.2g}"

