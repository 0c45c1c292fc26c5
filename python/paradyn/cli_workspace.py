"""The ``paradyn fk`` and ``paradyn workspace`` commands.

Registered by :mod:`paradyn.cli` through :func:`add_commands`; errors follow
its conventions (a :class:`~paradyn.errors.ParadynError` is printed as one
line ``paradyn: error: ...`` with exit code 2), and files are written whole
or not at all, after every computation has succeeded.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import time

import numpy as np

from . import _core
from ._atomic import atomic_write
from .config import load_config
from .errors import ConfigError, ParadynError
from .robot import LEGS, Robot
from .workspace import LIMIT_KEYS, assembly_modes, forward_kinematics, resolve_limits, workspace_map

DEFAULT_OUT = "paradyn-workspace"
_PAPER_EXAMPLE = "the paper's example (section 4)"

_FK_DESCRIPTION = """\
Forward kinematics: the platform poses (z, alpha1, alpha2) at which the legs
have the strokes STROKE_A, STROKE_B, STROKE_C (m, positive when a leg is
longer than at home).

By default every assembly mode is listed: all the solutions with z real and
alpha1, alpha2 in (-180, 180] deg, found by an interval search that proves
each solution unique and none missed (see docs/workspace.md), nearest to the
home pose first, each flagged reachable or not under the joint limits of
CONFIG's [limits] (defaults: strokes within +-50 % of l3 + l5, Hooke angles
<= 45 deg, ball angles <= 90 deg). With --from, Newton's method from that
pose gives the one solution a controller would track.
"""

_WORKSPACE_DESCRIPTION = f"""\
Map the workspace of the robot of CONFIG (default: the paper's example): the
poses (z, alpha1, alpha2) the legs can take within the joint limits of
[limits] (defaults: strokes within +-50 % of l3 + l5, Hooke joint angles
<= 45 deg, ball joint angles <= 90 deg, no tilt limit, force_max 1000 N).

Files written into DIR (default {DEFAULT_OUT}; created if needed; SI units):
  workspace.csv     one row per reachable grid pose: z, alpha1, alpha2,
                    boundary, jacobian_singular, hooke_singular (0 or 1),
                    stroke_X, hooke_angle_X, ball_angle_X (X = A, B, C),
                    platform_tilt, hooke_sine_X, jacobian_det, jacobian_cond,
                    payload (N, downward force at G)
  workspace.png     (alpha1, alpha2) slices at --heights: condition number
  determinant.png   the same slices: det J
  payload.png       the same slices: static payload capacity (kg)
  height_range.png  reachable area against height, and height span
and a summary is printed: volume (m rad^2), height range, worst condition
number, payload capacity.
"""


def add_commands(subparsers):
    """Add the ``fk`` and ``workspace`` sub-commands.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The ``paradyn`` parser's sub-commands; each new parser's ``command``
        default is its handler, which takes the parsed arguments and returns
        the exit code 0 (errors are raised as ParadynError).
    """
    formatter = argparse.RawDescriptionHelpFormatter
    fk = subparsers.add_parser("fk", help="platform poses of given strokes (every assembly mode)",
                               description=_FK_DESCRIPTION, formatter_class=formatter)
    for leg in LEGS:
        fk.add_argument(f"stroke_{leg.lower()}", metavar=f"STROKE_{leg}", type=_number,
                        help=f"stroke of actuator {leg} (m)")
    fk.add_argument("config", nargs="?", metavar="CONFIG", help="TOML config file (default: the paper's example)")
    fk.add_argument("--from", dest="start", nargs=3, type=_number, metavar=("Z", "ALPHA1", "ALPHA2"),
                    help="only Newton's solution from this pose (m, rad)")
    fk.set_defaults(command=run_fk)

    ws = subparsers.add_parser("workspace", help="map the workspace; write workspace.csv and plots",
                               description=_WORKSPACE_DESCRIPTION, formatter_class=formatter)
    ws.add_argument("config", nargs="?", metavar="CONFIG", help="TOML config file (default: the paper's example)")
    ws.add_argument("--out", metavar="DIR", default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    ws.add_argument("--z-range", nargs=2, type=_number, metavar=("ZMIN", "ZMAX"),
                    help="heights of G to map (m); default 0 to the highest the legs reach")
    ws.add_argument("--alpha-max", type=_number, default=90.0, metavar="DEG",
                    help="map alpha1, alpha2 in [-DEG, DEG] (default 90)")
    ws.add_argument("--points", nargs=2, type=int, default=(41, 61), metavar=("NZ", "NALPHA"),
                    help="grid values along z and along each angle (default 41 61)")
    ws.add_argument("--heights", nargs="+", type=_number, metavar="Z",
                    help="heights of the plotted slices (m); default 4 across the height range")
    ws.add_argument("--slice-points", type=int, default=181, metavar="N",
                    help="values along each angle in a plotted slice (default 181)")
    ws.set_defaults(command=run_workspace)


def _number(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def _setup(path):
    """The robot and the limit keyword arguments of a config file (None: the paper's example)."""
    config = load_config(path)
    try:
        robot = Robot(**config.robot)
    except ConfigError as error:
        raise ConfigError(f"{path}: {error}") from None
    limits = {key: getattr(config.limits, key) for key in LIMIT_KEYS}
    return robot, limits, path or _PAPER_EXAMPLE


def run_fk(args) -> int:
    """``paradyn fk``: print the assembly modes (or Newton's solution) of the strokes."""
    robot, limits, what = _setup(args.config)
    strokes = np.array([args.stroke_a, args.stroke_b, args.stroke_c])
    heading = f"paradyn fk: {what}: strokes A, B, C = {', '.join(f'{s:g}' for s in strokes)} m"
    if args.start is not None:
        solution = forward_kinematics(robot, strokes, np.array(args.start))
        print(heading)
        print(f"Newton from ({', '.join(f'{x:g}' for x in args.start)}): {solution.iterations} iterations, "
              f"residual {solution.residual:.2g} m")
        print(_pose_table([solution.q]))
        return 0
    modes = assembly_modes(robot, strokes, **{k: v for k, v in limits.items() if k != "force_max"})
    print(heading)
    if len(modes.q) == 0:
        print("no assembly mode: the legs cannot reach a common platform pose at these strokes")
        return 0
    if modes.complete:
        extent = "complete: every solution, each proven unique"
    elif modes.exhausted:
        extent = (f"{modes.undecided} boxes undecided near singular solutions: uncertified modes "
                  "may stand for two coincident ones")
    else:
        extent = "INCOMPLETE: the search stopped at its budget; more modes may exist"
    print(f"{len(modes.q)} assembly modes ({extent}; z real, alpha1, alpha2 in (-180, 180] deg), "
          f"{int(modes.reachable.sum())} reachable within the joint limits:")
    print(_pose_table(modes.q, modes.reachable, modes.certified, modes.jacobian_cond))
    return 0


def _pose_table(q, reachable=None, certified=None, cond=None):
    rows = [["mode" if reachable is not None else "solution", "z (m)", "alpha1 (rad)", "alpha2 (rad)", "alpha1 (deg)", "alpha2 (deg)"]]
    if reachable is not None:
        rows[0] += ["reachable", "certified", "cond(J)"]
    for k, pose in enumerate(q):
        row = [str(k + 1), f"{pose[0]:.6f}", f"{pose[1]:.6f}", f"{pose[2]:.6f}",
               f"{math.degrees(pose[1]):.3f}", f"{math.degrees(pose[2]):.3f}"]
        if reachable is not None:
            row += ["yes" if reachable[k] else "no", "yes" if certified[k] else "no", f"{cond[k]:.3g}"]
        rows.append(row)
    widths = [max(len(row[j]) for row in rows) for j in range(len(rows[0]))]
    return "\n".join("  ".join(cell.rjust(w) for cell, w in zip(row, widths)) for row in rows)


def _top_height(robot, limits):
    """Highest z any pose can have with every stroke <= stroke_max: |G - A1| <= l4 + L."""
    p = robot.model.parameters
    longest = p.piston_length + p.cylinder_offset + limits["stroke_max"]
    return math.sqrt(max((robot.model.platform_radius + longest) ** 2 - robot.base_radius ** 2, 0.0))


def run_workspace(args) -> int:
    """``paradyn workspace``: map the workspace, write the CSV and the plots, print the summary."""
    robot, given, what = _setup(args.config)
    nz, na = args.points
    if nz < 2 or na < 2 or args.slice_points < 2:
        raise ParadynError("--points and --slice-points: at least 2 values along every axis")
    if not args.alpha_max > 0:
        raise ParadynError(f"--alpha-max: must be positive, got {args.alpha_max:g}")
    started = time.perf_counter()
    limits = resolve_limits(robot, **given)
    z_lo, z_hi = args.z_range if args.z_range else (0.0, _top_height(robot, limits))
    if not math.isfinite(z_hi):
        raise ParadynError("--z-range: needed when limits.stroke_max is unbounded")
    if not z_lo < z_hi:
        raise ParadynError(f"--z-range: ZMIN must be below ZMAX, got {z_lo:g} {z_hi:g}")
    alpha = np.radians(args.alpha_max) * np.linspace(-1.0, 1.0, na)
    grid = workspace_map(robot, np.linspace(z_lo, z_hi, nz), alpha, alpha, **given)
    elapsed = time.perf_counter() - started
    level = workspace_map(robot, np.linspace(z_lo, z_hi, 20 * nz), 0.0, 0.0, statics=False, **given)
    heights = args.heights or _default_heights(grid)
    slice_alpha = np.radians(args.alpha_max) * np.linspace(-1.0, 1.0, args.slice_points)
    slices = [workspace_map(robot, h, slice_alpha, slice_alpha, **given) for h in heights]
    home = workspace_map(robot, robot.home_height, 0.0, 0.0, **given)

    out = pathlib.Path(args.out)
    if out.exists() and not out.is_dir():
        raise ParadynError(f"--out {out}: exists and is not a folder")
    from .workspace_plots import save_workspace_plots

    try:
        out.mkdir(parents=True, exist_ok=True)
        csv_path = out / "workspace.csv"
        write_workspace_csv(csv_path, grid)
        files = [csv_path, *save_workspace_plots(grid, slices, level, out, gravity=robot.model.parameters.gravity,
                                                 title=what)]
    except OSError as error:
        raise ParadynError(f"cannot write {error.filename or out}: {error.strerror or error}") from None

    print(f"paradyn workspace: {what}")
    print(f"grid: z {z_lo:g} .. {z_hi:.4g} m ({nz} values), alpha1, alpha2 -{args.alpha_max:g} .. "
          f"{args.alpha_max:g} deg ({na} values each): {grid.reachable.size} poses in {elapsed:.2f} s")
    print(summary(grid, level, home, robot.model.parameters.gravity))
    print(f"wrote {', '.join(str(path) for path in files)}")
    return 0


def _default_heights(grid):
    """Four heights evenly inside the reachable range (or the grid's), to the centimetre."""
    low, high = grid.height_range
    if math.isnan(low):
        low, high = grid.z[0], grid.z[-1]
    return [round(h, 2) for h in np.linspace(low, high, 6)[1:-1]]


def summary(grid, level, home, gravity):
    """The lines ``paradyn workspace`` prints about a map.

    Parameters
    ----------
    grid : WorkspaceMap
        The 3-D map (with statics).
    level : WorkspaceMap
        The level platform over heights.
    home : WorkspaceMap
        The home pose alone.
    gravity : float
        m/s^2, to give payloads in kg.

    Returns
    -------
    str
    """
    lim = grid.limits
    deg = math.degrees
    angle = {key: "none" if math.isinf(lim[key]) else f"<= {deg(lim[key]):g} deg"
             for key in ("hooke_angle_max", "ball_angle_max", "platform_tilt_max")}
    lines = [
        f"limits: stroke {lim['stroke_min']:g} .. {lim['stroke_max']:g} m, Hooke angle "
        f"{angle['hooke_angle_max']}, ball angle {angle['ball_angle_max']}, "
        f"platform tilt {angle['platform_tilt_max']}, force_max {lim['force_max']:g} N",
    ]
    reachable = grid.reachable
    count = int(reachable.sum())
    lines.append(f"reachable: {count} of {reachable.size} grid poses ({100 * count / reachable.size:.1f} %)")
    if count == 0:
        lines.append("the workspace is empty on this grid")
        return "\n".join(lines)
    low, high = grid.height_range
    level_low, level_high = level.height_range
    lines.append(f"volume: {grid.volume:.4g} m rad^2 (trapezoidal rule on the grid)")
    lines.append(f"height range: {low:.4g} .. {high:.4g} m over all orientations; level platform: "
                 + ("none" if math.isnan(level_low) else f"{level_low:.4g} .. {level_high:.4g} m"))
    singular = int((grid.jacobian_singular & reachable).sum())
    lines.append(f"worst condition number: {grid.worst_condition:.4g}"
                 + (f" ({singular} reachable poses next to det J = 0: the singular locus crosses the workspace)"
                    if singular else ""))
    hooke = int((grid.hooke_singular & reachable).sum())
    if hooke:
        lines.append(f"Hooke joint near-singular (sin psi < 0.05) at {hooke} reachable poses")
    unit, scale = ("kg", 1.0 / gravity) if gravity > 0 else ("N", 1.0)
    payload = grid.payload[reachable] * scale
    at_home = home.payload[0, 0, 0] * scale if home.reachable[0, 0, 0] else math.nan
    lines.append(f"payload capacity at G (force_max {lim['force_max']:g} N): {at_home:.4g} {unit} at home; "
                 f"over the reachable poses min {payload.min():.4g}, median {np.median(payload):.4g}, "
                 f"max {payload.max():.4g} {unit}")
    if grid.touches_edge:
        lines.append("warning: reachable poses on the grid's edge: the workspace goes on beyond it "
                     "(widen --z-range or --alpha-max); the volume is a lower bound")
    return "\n".join(lines)


_CSV_FLAGS = ("boundary", "jacobian_singular", "hooke_singular")
_CSV_PER_LEG = ("stroke", "hooke_angle", "ball_angle")
_CSV_TAIL = ("platform_tilt",)
_CSV_COLUMNS = (("z", "alpha1", "alpha2") + _CSV_FLAGS + tuple(f"{k}_{leg}" for k in _CSV_PER_LEG for leg in LEGS)
                + _CSV_TAIL + tuple(f"hooke_sine_{leg}" for leg in LEGS) + ("jacobian_det", "jacobian_cond", "payload"))


def write_workspace_csv(path, grid):
    """Write the reachable poses of a map as CSV, atomically.

    Parameters
    ----------
    path : str or os.PathLike
        The file; its folder must exist.
    grid : WorkspaceMap

    Notes
    -----
    Columns, SI units: ``z`` (m), ``alpha1, alpha2`` (rad), the flags
    ``boundary, jacobian_singular, hooke_singular`` (0 or 1), ``stroke_X``
    (m), ``hooke_angle_X, ball_angle_X`` (rad) for X in A, B, C,
    ``platform_tilt`` (rad), ``hooke_sine_X``, ``jacobian_det``
    (m^2/rad^2), ``jacobian_cond``, ``payload`` (N). Numbers are the
    shortest text that reads back to the same double.
    """
    index = np.nonzero(grid.reachable)
    r = grid.reachable
    columns = [grid.z[index[0]], grid.alpha1[index[1]], grid.alpha2[index[2]]]
    columns += [getattr(grid, flag)[r].astype(float) for flag in _CSV_FLAGS]
    columns += [getattr(grid, key)[r][:, i] for key in _CSV_PER_LEG for i in range(3)]
    columns += [grid.platform_tilt[r]]
    columns += [grid.hooke_sine[r][:, i] for i in range(3)]
    columns += [grid.jacobian_det[r], grid.jacobian_cond[r], grid.payload[r]]
    table = np.ascontiguousarray(np.column_stack(columns), dtype=np.float64).reshape(-1, len(_CSV_COLUMNS))
    with atomic_write(path, "wb") as file:
        file.write((",".join(_CSV_COLUMNS) + "\n").encode())
        file.write(_core.format_csv_rows(table))
