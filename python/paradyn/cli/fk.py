"""``paradyn fk``: the platform poses of given actuator strokes."""

import argparse
import math

import numpy as np

from ..errors import ParadynError
from ..assembly import ASSEMBLY_SEARCH_STARTS, assembly_modes
from ..forward import forward_kinematics
from ..robot import actuator_unit
from .common import FORMATTER, TERMINAL_WIDTH, finite_number, fixed, load, positive_integer, say, wrapped

_FK_DESCRIPTION = f"""\
Forward kinematics: the poses of the robot of CONFIG (default: the paper's
example) at which its legs have the given strokes (m, one per leg in the
config's order; for the paper's robot STROKE_A STROKE_B STROKE_C, positive
when a leg is longer than at home).

Every assembly mode is listed by default, nearest to the home pose first,
with its coordinates by name (m and rad, revolute ones in deg too; in deg
only where the table would pass 100 columns), flagged
reachable or not (not singular, and within the joint limits of CONFIG's
[limits]; a limit not set is not checked), with its singularity measure:
  - up to 3 coordinates (the paper's robot, a Tricept, a 3-PUS): all the
    solutions with the prismatic coordinates real and the revolute ones in
    (-180, 180] deg, found by an interval search that proves each solution
    unique and none missed;
  - more (a Gough-Stewart platform, a Hexaglide): the distinct solutions
    that Newton's method reaches from --starts points (default
    {ASSEMBLY_SEARCH_STARTS}) of a low-discrepancy sequence over the same
    space, each with the number of starts that reached it: a search, which
    does not prove that no other mode exists.
See docs/workspace.md. With --from, Newton's method from the pose given
gives the one solution a controller would track, and says whether it
converged, and whether at a singular pose.
"""


def add_command(commands):
    """Add ``fk`` to the sub-commands of ``paradyn``."""
    fk = commands.add_parser("fk", help="poses of given strokes (every assembly mode)",
                             description=_FK_DESCRIPTION, formatter_class=FORMATTER)
    fk.add_argument("values", nargs="+", metavar="STROKE",
                    help="each leg's stroke (m; a RUS leg's crank angle, rad), then optionally the TOML config file (default: the paper's example)")
    fk.add_argument("--from", dest="start", nargs="+", type=finite_number, metavar="Q",
                    help="only Newton's solution from this pose (each coordinate, m or rad)")
    fk.add_argument("--starts", type=positive_integer, default=ASSEMBLY_SEARCH_STARTS, metavar="N",
                    help="Newton starts of the search of a member with more than 3 coordinates "
                         f"(default {ASSEMBLY_SEARCH_STARTS})")
    fk.set_defaults(command=run_fk)


def _strokes_and_config(values):
    """The STROKE values and the optional CONFIG that ends them."""
    config = None
    if values and not _is_number(values[-1]):
        config, values = values[-1], values[:-1]
    strokes = []
    for i, text in enumerate(values):
        try:
            strokes.append(finite_number(text))
        except argparse.ArgumentTypeError as error:
            raise ParadynError(f"STROKE {i + 1}: {error}") from None
    return np.array(strokes), config


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def run_fk(args) -> int:
    """``paradyn fk``: print the assembly modes (or Newton's solution) of the strokes."""
    strokes, config = _strokes_and_config(args.values)
    setup = load(config)
    robot, limits, what = setup.robot, setup.limits_given(), setup.what
    legs = robot.legs
    if len(strokes) != len(legs):
        raise ParadynError(f"STROKE: expected {len(legs)} strokes, one per leg {', '.join(legs)}; got {len(strokes)}")
    unit = actuator_unit(robot.actuator_joints, "stroke")
    heading = f"paradyn fk: {what}: strokes {', '.join(legs)} = {', '.join(f'{s:g}' for s in strokes)} {unit}"
    if args.start is not None:
        start = np.array(args.start)
        if len(start) != len(robot.coordinates):
            raise ParadynError(f"--from: expected {len(robot.coordinates)} values ({', '.join(robot.coordinates)}), "
                               f"got {len(start)}")
        solution = forward_kinematics(robot, strokes, start, check=False)
        print(heading)
        say(f"Newton from ({', '.join(f'{x:g}' for x in start)}): {solution.outcome} in {solution.iterations} "
            f"iterations, residual {_residual(solution.residual)}, singularity measure {solution.measure:.4g}")
        print(_pose_table(robot, [solution.q]))
        return 0
    modes = assembly_modes(robot, strokes, starts=args.starts,
                           **{k: v for k, v in limits.items() if k != "force_max"})
    print(heading)
    past = _past_stroke_limits(legs, strokes, limits, unit)
    if past:
        say(f"no mode is reachable: {past}")
    proven = modes.method == "interval"
    if proven and not modes.bounded:
        say("not searched: the passive chain's prismatic axes can line up, so no bound on its coordinates follows")
        return 0
    if len(modes.q) == 0:
        say("no assembly mode: the legs cannot reach a common platform pose at these strokes"
            + ("" if proven else f" (none found from {modes.starts} Newton starts)"))
        return 0
    if not proven:
        extent = (f"found by Newton from {modes.starts} starts, {modes.converged} converged; "
                  + ("the list is FULL: more modes exist" if modes.full else "a search: more modes may exist")
                  + ("" if modes.bounded else "; the starts span a scale of the robot, not a proven bound"))
    elif modes.complete:
        extent = "complete: every solution, each proven unique"
    elif modes.exhausted:
        extent = (f"{modes.undecided} boxes undecided near singular solutions: uncertified modes "
                  "may stand for two coincident ones")
    else:
        extent = "INCOMPLETE: the search stopped at its budget; more modes may exist"
    say(f"{len(modes.q)} assembly modes ({extent}; {_domain(robot)}), "
        f"{int(modes.reachable.sum())} reachable within the joint limits:")
    print(_pose_table(robot, modes.q, modes.reachable, modes.measure,
                      certified=modes.certified if proven else None, hits=None if proven else modes.hits))
    if not past:
        for k, reasons in enumerate(modes.why_not):
            if reasons:
                print(f"mode {k + 1} not reachable:" + "".join(f"\n{wrapped(reason, '  ')}" for reason in reasons))
    return 0


def _past_stroke_limits(legs, strokes, limits, unit):
    """The legs whose strokes (in `unit`) are past limits.stroke_min or stroke_max, as a phrase ("" if none)."""
    low, high = limits["stroke_min"], limits["stroke_max"]
    past = [f"stroke_{leg} = {s:g} {unit} {'below limits.stroke_min' if s < low else 'above limits.stroke_max'} = "
            f"{low if s < low else high:g} {unit}" for leg, s in zip(legs, strokes)
            if (low is not None and s < low) or (high is not None and s > high)]
    return ", ".join(past)


def _residual(value):
    """Newton's residual (m): its value, or round-off ("below 1e-12 m", whose digits differ from one build of
    the core to another)."""
    return f"{value:.2g} m" if value >= 1e-12 else "below 1e-12 m"


def _domain(robot):
    """Where the modes were searched: e.g. "z real, alpha1, alpha2 in (-180, 180] deg"."""
    names = {kind: [n for n, t in zip(robot.coordinates, robot.joint_types) if t == kind]
             for kind in ("prismatic", "revolute")}
    parts = ([f"{', '.join(names['prismatic'])} real"] if names["prismatic"] else []) + \
        ([f"{', '.join(names['revolute'])} in (-180, 180] deg"] if names["revolute"] else [])
    return ", ".join(parts)


def _pose_table(robot, q, reachable=None, measure=None, *, certified=None, hits=None):
    """The poses as a table: each coordinate in its unit and revolute ones in
    degrees too (in degrees only where both would not fit TERMINAL_WIDTH),
    with the modes' flags (interval search: each proven unique; Newton's
    search: the starts that reached each) and singularity measure."""
    table = _table_text(robot, q, reachable, measure, certified, hits, radians=True)
    if max(map(len, table.splitlines())) <= TERMINAL_WIDTH:
        return table
    return _table_text(robot, q, reachable, measure, certified, hits, radians=False)


def _table_text(robot, q, reachable, measure, certified, hits, radians):
    revolute = [j for j, kind in enumerate(robot.joint_types) if kind == "revolute"]
    columns = [j for j in range(len(robot.coordinates)) if radians or j not in revolute]
    rows = [["mode" if reachable is not None else "solution"]
            + [f"{robot.coordinates[j]} ({'rad' if j in revolute else 'm'})" for j in columns]
            + [f"{robot.coordinates[j]} (deg)" for j in revolute]]
    if reachable is not None:
        rows[0] += ["reachable", "proven" if hits is None else "hits", "measure"]
    for k, pose in enumerate(q):
        row = ([str(k + 1)] + [fixed(pose[j], 6) for j in columns]
               + [fixed(math.degrees(pose[j]), 3 if radians else 4) for j in revolute])
        if reachable is not None:
            row += ["yes" if reachable[k] else "no",
                    ("yes" if certified[k] else "no") if hits is None else str(hits[k]), f"{measure[k]:.3g}"]
        rows.append(row)
    widths = [max(len(row[j]) for row in rows) for j in range(len(rows[0]))]
    return "\n".join("  ".join(cell.rjust(w) for cell, w in zip(row, widths)) for row in rows)
