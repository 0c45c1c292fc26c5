"""``paradyn workspace``: map the reachable workspace, write workspace.csv
and its plots, print a summary. Files are written whole or not at all, after
every computation has succeeded."""

import argparse
import math
import time

import numpy as np

from ..errors import ParadynError
from ..unit_slips import position_slip
from ..robot import actuator_unit
from ..io.workspace_csv import write_workspace_csv
from ..viz.workspace_plots import over_orientations, save_workspace_plots
from ..workspace import PRESCAN_POINTS, default_slices, grid_axes, line_at_home, slice_maps, workspace_map
from .common import FORMATTER, add_config_argument, finite_number, load, output_folder, say

DEFAULT_OUT = "paradyn-workspace"

_WORKSPACE_DESCRIPTION = f"""\
Map the workspace of the robot of CONFIG (default: the paper's example): the
poses the legs can take, away from singularities (the singularity measure)
and within the joint limits of [limits] (a limit not set is not checked).

A map is a grid over three coordinates of the robot; the others, if any,
are fixed:
  - up to 3 coordinates (the paper's robot, a Tricept, a 3-PUS): all three
    are mapped, e.g. the paper's (z, alpha1, alpha2);
  - more (a Gough-Stewart platform: x, y, z, yaw, pitch, roll): by default the
    constant-orientation workspace, the positions reachable with the
    revolute coordinates at home; --orientation fixes them elsewhere, and
    --position instead fixes the prismatic ones, which maps the orientation
    workspace at that position.
Coordinates are named as in CONFIG's [[chain]]; lengths are in m, angles in
deg, and unnamed fixed coordinates stay at home:
  --orientation roll=5,pitch=0,yaw=-10   --position x=0.1,z=1.05
  --range x=-0.4:0.4,z=0.8:1.3
The figures slice the map across its coordinate whose joint axis is nearest
the vertical (the paper's z, a Gough-Stewart platform's z or, for
orientations, yaw) and draw each slice over the two others.

Default ranges: for the paper's robot z from 0 to the highest the legs
reach with strokes up to limits.stroke_max (not set: up to their closed
length), alpha1 and alpha2 in +- --alpha-max; for any other member, the box
around the reachable poses of a scan of {PRESCAN_POINTS} values per mapped
coordinate, over home +- --alpha-max for a revolute one and, for a
prismatic one, widened until the box holds them, two scan steps wider.

Files written into DIR (default {DEFAULT_OUT}; created if needed; SI units):
  workspace.csv     one row per reachable grid pose: each coordinate by name,
                    boundary, jacobian_singular, hooke_singular (0 or 1),
                    stroke_X, hooke_angle_X, ball_angle_X (each leg X),
                    platform_tilt, leg_cond_X, jacobian_det, jacobian_cond,
                    payload (N, downward force at G; with limits.force_max)
  workspace.png     slices at --slices: the singularity measure of J
  determinant.png   the same slices: det J
  payload.png       the same slices: static payload capacity (kg)
  height_range.png  reachable area against the slice coordinate, and its
                    span (NAME_range.png when it is not the height of G)
and a summary is printed: volume (in the mapped coordinates' units: m rad^2
for the paper's robot, m^3 for positions, rad^3 for orientations), range
of the slice coordinate, largest singularity measure of J, payload capacity
(with limits.force_max).
"""


def add_command(commands):
    """Add ``workspace`` to the sub-commands of ``paradyn``."""
    ws = commands.add_parser("workspace", help="map the workspace; write workspace.csv and plots",
                             description=_WORKSPACE_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(ws)
    ws.add_argument("--out", metavar="DIR", default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    ws.add_argument("--orientation", metavar="NAME=DEG,...",
                    help="fix the revolute coordinates (named ones at these angles, the others at home) and map "
                         "the others: the constant-orientation workspace (the default with more than 3 coordinates)")
    ws.add_argument("--position", metavar="NAME=M,...",
                    help="fix the prismatic coordinates (named ones at these values, the others at home) and map "
                         "the others: the orientation workspace at that position")
    ws.add_argument("--range", dest="ranges", metavar="NAME=LO:HI,...",
                    help="range of mapped coordinates (m, deg); default: see above")
    ws.add_argument("--z-range", nargs=2, type=finite_number, metavar=("ZMIN", "ZMAX"),
                    help="range of the coordinate z (m), as --range z=ZMIN:ZMAX; for the paper's robot the heights "
                         "of G")
    ws.add_argument("--alpha-max", type=finite_number, default=90.0, metavar="DEG",
                    help="map each revolute coordinate within home +- DEG (default 90; the paper's alpha1, alpha2: "
                         "the whole of it)")
    ws.add_argument("--points", nargs=2, type=int, default=(41, 61), metavar=("NSLICE", "NPLANE"),
                    help="grid values along the slice coordinate and along each of the two others "
                         "(default 41 61: the paper's z and alpha1, alpha2)")
    ws.add_argument("--slices", "--heights", dest="slices", nargs="+", type=finite_number, metavar="V",
                    help="values of the slice coordinate to plot (m or deg; --heights: the paper's z); default 4 "
                         "across its reachable range")
    ws.add_argument("--slice-points", type=int, default=181, metavar="N",
                    help="values along each coordinate of a plotted slice (default 181)")
    ws.set_defaults(command=run_workspace)


def _to_si(joint, value):
    """A command-line value (m, deg) of a coordinate of this joint type in SI (m, rad)."""
    return math.radians(value) if joint == "revolute" else value


def _shown(joint, value):
    """An SI value of a coordinate of this joint type in the command line's unit (m, deg)."""
    return math.degrees(value) if joint == "revolute" else value


def _unit(joint):
    return "deg" if joint == "revolute" else "m"


def _assignments(option, text, names, allowed, what, parse):
    """``NAME=VALUE,...`` of `option` as {coordinate index: parse(value)}; the
    names must be among `allowed` (indices), described as `what`."""
    values = {}
    for item in text.split(","):
        name, equals, value = item.partition("=")
        name = name.strip()
        if not equals or not name:
            raise ParadynError(f"{option}: expected NAME=VALUE[,NAME=VALUE...], got {item!r}")
        if name not in names or names.index(name) not in allowed:
            choices = ", ".join(names[j] for j in allowed) or "none"
            raise ParadynError(f"{option}: {name}: not {what} of this robot ({choices})")
        j = names.index(name)
        if j in values:
            raise ParadynError(f"{option}: {name} given twice")
        values[j] = parse(f"{option}: {name}", value.strip())
    return values


def _number(where, text):
    try:
        return finite_number(text)
    except argparse.ArgumentTypeError as error:
        raise ParadynError(f"{where}: {error}") from None


def _interval(where, text):
    low, colon, high = text.partition(":")
    if not colon:
        raise ParadynError(f"{where}: expected LO:HI, got {text!r}")
    low, high = _number(where, low), _number(where, high)
    if not low < high:
        raise ParadynError(f"{where}: LO must be below HI, got {low:g}:{high:g}")
    return low, high


def _fixed_coordinates(robot, args):
    """{coordinate index: SI value} of the coordinates the map does not vary."""
    names, types = robot.coordinates, robot.joint_types
    revolute = [j for j, kind in enumerate(types) if kind == "revolute"]
    prismatic = [j for j, kind in enumerate(types) if kind == "prismatic"]
    if args.orientation is not None and args.position is not None:
        raise ParadynError("--orientation and --position: give one of them; the coordinates neither fixes are mapped")
    if args.orientation is not None:
        chosen, kinds = _assignments("--orientation", args.orientation, names, revolute, "a revolute coordinate",
                                     _number), revolute
    elif args.position is not None:
        chosen, kinds = _assignments("--position", args.position, names, prismatic, "a prismatic coordinate",
                                     _number), prismatic
    else:
        chosen, kinds = {}, revolute if len(names) > 3 else []
    fixed = {j: float(robot.home[j]) for j in kinds}
    fixed.update({j: _to_si(robot.joint_types[j], value) for j, value in chosen.items()})
    for j in chosen if args.position is not None else ():
        problem = position_slip(f"--position {names[j]}", fixed[j], float(robot.home[j]),
                                robot.model.characteristic_length)
        if problem:
            raise ParadynError(problem)
    mapped = [j for j in range(len(names)) if j not in fixed]
    if len(mapped) != 3:
        option = ("--orientation" if args.orientation is not None else "--position" if args.position is not None
                  else "CONFIG")
        raise ParadynError(f"{option}: a map varies 3 coordinates; this leaves {len(mapped)} "
                           f"({', '.join(names[j] for j in mapped) or 'none'}) of {', '.join(names)}")
    return fixed


def _ranges(robot, args, fixed):
    """{coordinate index: (low, high)} in SI of the mapped coordinates given
    by --range and --z-range."""
    names = robot.coordinates
    mapped = [j for j in range(len(names)) if j not in fixed]
    ranges = {}
    if args.ranges is not None:
        ranges = _assignments("--range", args.ranges, names, mapped, "a mapped coordinate", _interval)
    if args.z_range is not None:
        if "z" not in names or names.index("z") not in mapped:
            raise ParadynError("--z-range: this robot has no mapped coordinate z (see --range)")
        if names.index("z") in ranges:
            raise ParadynError("--z-range and --range z: give one of them")
        low, high = args.z_range
        if not low < high:
            raise ParadynError(f"--z-range: ZMIN must be below ZMAX, got {low:g} {high:g}")
        ranges[names.index("z")] = (low, high)
    return {j: tuple(_to_si(robot.joint_types[j], v) for v in interval) for j, interval in ranges.items()}


def run_workspace(args) -> int:
    """``paradyn workspace``: map the workspace, write the CSV and the plots, print the summary."""
    setup = load(args.config)
    robot, given, what = setup.robot, setup.limits_given(), setup.what
    if min(args.points) < 2 or args.slice_points < 2:
        raise ParadynError("--points and --slice-points: at least 2 values along every axis")
    if not args.alpha_max > 0:
        raise ParadynError(f"--alpha-max: must be positive, got {args.alpha_max:g}")
    started = time.perf_counter()
    fixed = _fixed_coordinates(robot, args)
    axes = grid_axes(robot, fixed, _ranges(robot, args, fixed), points=args.points,
                     half_angle=math.radians(args.alpha_max), **given)
    grid = workspace_map(robot, *axes, **given)
    elapsed = time.perf_counter() - started
    home_line = line_at_home(robot, grid, **given)
    cut = grid.slice_axis
    values = [_to_si(robot.joint_types[cut], v) for v in args.slices] if args.slices else default_slices(grid)
    slices = slice_maps(robot, grid, values, args.slice_points, **given)
    home = workspace_map(robot, *robot.home, **given)

    out = output_folder(args.out)

    try:
        out.mkdir(parents=True, exist_ok=True)
        csv_path = out / "workspace.csv"
        write_workspace_csv(csv_path, grid)
        files = [csv_path, *save_workspace_plots(grid, slices, home_line, out, gravity=robot.model.gravity,
                                                 title=what)]
    except OSError as error:
        raise ParadynError(f"cannot write {error.filename or out}: {error.strerror or error}") from None

    print(f"paradyn workspace: {what}")
    if fixed:
        kind = ("constant-orientation workspace" if all(robot.joint_types[j] == "revolute" for j in fixed)
                else "orientation workspace" if all(robot.joint_types[j] == "prismatic" for j in fixed)
                else "workspace")
        say(f"{kind} at " + ", ".join(f"{robot.coordinates[j]} {_shown(robot.joint_types[j], v):g} {_unit(robot.joint_types[j])}"
                                      for j, v in sorted(fixed.items())))
    say(f"grid: {_grid_text(robot, grid)}: {grid.reachable.size} poses in {elapsed:.2f} s")
    say(summary(grid, home_line, home, robot.model.gravity, robot.actuator_joints))
    print(f"wrote {', '.join(str(path) for path in files)}")
    return 0


def _grid_text(robot, grid):
    """The grid's mapped axes, e.g. "z 0 .. 2.049 m (11 values), alpha1, alpha2 -90 .. 90 deg (13 values each)"."""
    def extent(j):
        axis = grid.axes[j]
        joint = robot.joint_types[j]
        return f"{_shown(joint, axis[0]):g} .. {_shown(joint, axis[-1]):.4g} {_unit(joint)}"

    cut, (a, b) = grid.slice_axis, grid.plane
    names = robot.coordinates
    text = f"{names[cut]} {extent(cut)} ({len(grid.axes[cut])} values), "
    if extent(a) == extent(b):
        return text + f"{names[a]}, {names[b]} {extent(a)} ({len(grid.axes[a])} values each)"
    return text + f"{names[a]} {extent(a)}, {names[b]} {extent(b)} ({len(grid.axes[a])} values each)"


def summary(grid, home_line, home, gravity, actuator_joints):
    """The lines ``paradyn workspace`` prints about a map.

    Parameters
    ----------
    grid : WorkspaceMap
        The 3-D map (with statics).
    home_line : WorkspaceMap
        A line along the slice coordinate, the plane coordinates at home.
    home : WorkspaceMap
        The home pose alone.
    gravity : float
        m/s^2, to give payloads in kg.
    actuator_joints : sequence of str
        The joint each actuator drives (:attr:`paradyn.Robot.actuator_joints`):
        the limits' units.

    Returns
    -------
    str
    """
    lim = grid.limits
    stroke_unit, force_unit = (actuator_unit(actuator_joints, key) for key in ("stroke", "force"))

    def angle(value):
        return "none" if value is None else f"<= {math.degrees(value):g} deg"

    low_stroke, high_stroke = lim.stroke_min, lim.stroke_max
    stroke = ("none" if low_stroke is None and high_stroke is None else
              f"{low_stroke:g} .. {high_stroke:g} {stroke_unit}" if None not in (low_stroke, high_stroke) else
              f">= {low_stroke:g} {stroke_unit}" if high_stroke is None else f"<= {high_stroke:g} {stroke_unit}")
    force = "none" if lim.force_max is None else f"{lim.force_max:g} {force_unit}"
    lines = [
        f"limits: stroke {stroke}, Hooke angle {angle(lim.hooke_angle_max)}, ball angle "
        f"{angle(lim.ball_angle_max)}, platform tilt {angle(lim.platform_tilt_max)}, force_max {force}",
    ]
    reachable = grid.reachable
    count = int(reachable.sum())
    lines.append(f"reachable: {count} of {reachable.size} grid poses ({100 * count / reachable.size:.1f} %)")
    if count == 0:
        lines.append("the workspace is empty on this grid")
        return "\n".join(lines)
    cut = grid.slice_axis
    joint = grid.joint_types[cut]

    def shown(value):
        return f"{_shown(joint, value):.4g}"

    unit = _unit(joint)
    low, high = grid.slice_range
    home_low, home_high = home_line.slice_range
    lines.append(f"volume: {grid.volume:.4g} {grid.volume_unit} (trapezoidal rule on the grid)")
    lines.append(f"{grid.slice_name} range: {shown(low)} .. {shown(high)} {unit} over all {_plane_text(grid, home_line)}: "
                 + ("none" if math.isnan(home_low) else f"{shown(home_low)} .. {shown(home_high)} {unit}"))
    singular = int((grid.jacobian_singular & reachable).sum())
    lines.append(f"largest singularity measure of J: {grid.largest_jacobian_cond:.4g}"
                 + (f" ({singular} reachable poses next to det J = 0: the singular locus crosses the workspace)"
                    if singular else ""))
    unit, scale = ("kg", 1.0 / gravity) if gravity > 0 else ("N", 1.0)
    payload = grid.payload[reachable] * scale
    at_home = home.payload.flat[0] * scale if home.reachable.flat[0] else math.nan
    if lim.force_max is None:
        lines.append("payload capacity at G: not bounded (set limits.force_max)")
    else:
        lines.append(f"payload capacity at G (force_max {lim.force_max:g} {force_unit}): {at_home:.4g} {unit} at home; "
                     f"over the reachable poses min {payload.min():.4g}, median {np.median(payload):.4g}, "
                     f"max {payload.max():.4g} {unit}")
    if grid.touches_edge:
        lines.append("warning: reachable poses on the grid's edge: the workspace goes on beyond it "
                     f"(widen {' or '.join(_range_options(grid))}); the volume is a lower bound")
    return "\n".join(lines)


def _plane_text(grid, home_line):
    """What a slice spans, and the line with its coordinates at home:
    "orientations; level platform" (the paper's robot), else "a, b; a, b at home"."""
    if over_orientations(grid, home_line):
        return "orientations; level platform"
    names = ", ".join(grid.coordinates[a] for a in grid.plane)
    return f"{names}; {names} at home"


def _range_options(grid):
    """The options that widen the mapped ranges, in the coordinates' order:
    --z-range for z, --alpha-max for a revolute coordinate, else --range."""
    options = []
    for a in grid.mapped:
        option = ("--z-range" if grid.coordinates[a] == "z" else
                  "--alpha-max" if grid.joint_types[a] == "revolute" else "--range")
        if option not in options:
            options.append(option)
    return options
