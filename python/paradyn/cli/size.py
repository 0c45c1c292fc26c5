"""``paradyn size``: size the hydraulic legs (or, with a ``[drive]``, the
electric drives) for the config's motion (and more motions), print a table
per leg, write sizing.csv, frequencies.csv and the natural frequencies' plots. Files are written whole or not at all, after
every computation has succeeded."""

import sys
from argparse import ArgumentTypeError

import numpy as np

from ..errors import ConfigError, LimitError, ParadynError, PoseError
from ..drive_sizing import size_drives
from ..io.motion_csv import read_motion_csv
from ..io.sizing_csv import write_drive_csv, write_frequencies_csv, write_sizing_csv
from ..limits import LimitMonitor
from ..sizing import (design_warnings, frequency_map, motion_bandwidth, natural_frequencies, require_cylinders,
                      size_legs)
from ..viz.sizing_plots import save_sizing_plots
from ..viz.sizing_report import SIZES_NOTE, drive_rows, pump_lines, sizing_rows
from .common import FORMATTER, add_config_argument, finite_number, load, output_folder, positive_integer, say
from .run import table_text

DEFAULT_OUT = "paradyn-size"

_SIZE_DESCRIPTION = f"""\
Size the hydraulic legs of the robot of CONFIG, which needs an [actuator]
table (supply_pressure, dead_volume_cap, dead_volume_rod; every key:
docs/actuators.md), for the motion of its [trajectory] and every --motion
file: for each leg the smallest ISO 3320 bore and rod (unless given) that
hold the peak push and pull with the stall-force margin, leave p_v for the
valve and do not buckle (Euler, both ends pivoted); the flows, hydraulic and
mechanical powers, the valve's rated flow needed and the pump; the oil
columns' stiffness and the robot's natural frequencies along the motions
and over a map of one or two coordinates (the others at home).

Files written into DIR (default {DEFAULT_OUT}; created if needed; SI units):
  sizing.csv         one row per leg: bore, rod, areas, stroke ends, forces,
                     pressures, buckling, flows, powers, valve, stiffness
  frequencies.csv    motion, t, frequency_1..k (Hz), mode_1_NAME (the lowest
                     mode), stiffness_X (N/m)
  frequency.png      the lowest natural frequency along each motion
  frequency_map.png  the lowest natural frequency over the --map grid
and the table is printed, with the pump. A warning (stderr) when a given
size or valve falls short, or when the lowest natural frequency comes within
actuator.bandwidth_factor of the motions' bandwidth (--bandwidth, or the
frequency below which 99 % of the stroke accelerations' energy lies).

With a [drive] table instead (a servo motor turning each RUS leg's crank
through a gearbox, or each UPS or PUS leg's ball screw; docs/actuators.md):
each motor's peak and RMS torque, peak and RMS speed, peak power, the power
and energy it regenerates and the margins of its ratings, and the gear
ratio or lead of least RMS torque within its largest speed where "size" is
asked; sizing.csv then holds those, one row per leg.
"""


def add_command(commands):
    """Add ``size`` to the sub-commands of ``paradyn``."""
    size = commands.add_parser("size", help="size the hydraulic legs or electric drives; write sizing.csv",
                               description=_SIZE_DESCRIPTION, formatter_class=FORMATTER)
    add_config_argument(size)
    size.add_argument("--out", metavar="DIR", default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    size.add_argument("--motion", metavar="FILE", action="append", default=[],
                      help="a motion CSV file to size for too (t and the coordinates; repeatable)")
    size.add_argument("--map", nargs=3, action="append", metavar=("NAME", "LO", "HI"), default=[],
                      help="a coordinate of the frequency map and its range (m or rad; once or twice; default the "
                           "first two coordinates over twice the motions' span)")
    size.add_argument("--map-points", type=positive_integer, default=41, metavar="N",
                      help="grid values along each mapped coordinate (default 41)")
    size.add_argument("--bandwidth", type=finite_number, metavar="HZ",
                      help="the motions' bandwidth (Hz); default from their stroke accelerations' spectrum")
    size.set_defaults(command=size_command)


def _runs(setup, files):
    """Evaluate the config's motion and the motion files: [(label, Results)]."""
    robot, limits = setup.robot, setup.config.limits
    source = setup.motion_source()
    motions = [(source.description, source.whole())]
    motions += [(f"motion file {path}", read_motion_csv(path, robot.coordinates)) for path in files]
    runs = []
    for label, motion in motions:
        try:
            results = robot.run(motion, limits=limits if limits.checked else None)
            if limits.checked:
                LimitMonitor(limits, robot.legs).update(results)
        except (PoseError, LimitError) as error:
            raise type(error)(f"{setup.what}: {label}: {error}") from None
        runs.append((label, results))
    return runs


def _map_axes(robot, runs, given, points):
    """{name: values} of the frequency map: as --map gives, else the first
    two coordinates over twice their span in the motions (at least 0.1 m or rad)."""
    if len(given) > 2:
        raise ParadynError("--map: at most two coordinates")
    axes = {}
    for name, low, high in given:
        if name not in robot.coordinates:
            raise ParadynError(f"--map: {name!r} is not a coordinate (one of {', '.join(robot.coordinates)})")
        try:
            low, high = finite_number(low), finite_number(high)
        except ArgumentTypeError as error:
            raise ParadynError(f"--map {name}: {error}") from None
        if not low < high:
            raise ParadynError(f"--map {name}: LO must be below HI, got {low:g} {high:g}")
        axes[name] = np.linspace(low, high, points)
    if not axes:
        q = np.concatenate([results["q"] for _, results in runs])
        for j, name in enumerate(robot.coordinates[:2]):
            centre, span = (q[:, j].max() + q[:, j].min()) / 2, max(q[:, j].max() - q[:, j].min(), 0.1)
            axes[name] = np.linspace(centre - span, centre + span, points)
    return axes


def _print_table(what, runs, robot, rows):
    """The command's heading and its table: a row per quantity, a column per leg."""
    print(f"paradyn size: {what}, {len(runs)} motion{'s' if len(runs) > 1 else ''}: "
          + "; ".join(label for label, _ in runs))
    print()
    print(table_text([("", "unit", *(f"leg {leg}" for leg in robot.legs)),
                      *((label, unit, *cells) for label, unit, cells in rows)]))


def _drives_command(args, setup):
    """``paradyn size`` of a config with a ``[drive]``: each leg's motor along the motions."""
    robot, config, what = setup.robot, setup.config, setup.what
    if config.actuator is not None:
        raise ConfigError(f"{what}: drive: paradyn size sizes hydraulic cylinders ([actuator]) or electric drives "
                          "([drive]), not both in one config")
    out = output_folder(args.out)
    runs = _runs(setup, args.motion)
    own = [leg.drive for leg in config.mechanism.legs] if config.mechanism is not None else None
    try:
        drives = size_drives(robot, config.drive, [results for _, results in runs], own)
    except ConfigError as error:
        raise ConfigError(f"{what}: {error}") from None
    try:
        out.mkdir(parents=True, exist_ok=True)
        path = out / "sizing.csv"
        write_drive_csv(path, drives)
    except OSError as error:
        raise ParadynError(f"cannot write {error.filename or out}: {error.strerror or error}") from None
    _print_table(what, runs, robot, drive_rows(drives))
    for leg in drives:
        for problem in leg.problems:
            print(f"paradyn: warning: leg {leg.leg}: {problem}", file=sys.stderr)
    print()
    print(f"wrote {path}")
    return 0


def size_command(args):
    """``paradyn size``: size, compute the frequencies, write, print."""
    setup = load(args.config)
    robot, config, what = setup.robot, setup.config, setup.what
    if config.drive is not None:
        return _drives_command(args, setup)
    try:
        require_cylinders(robot)
    except ConfigError as error:
        raise ConfigError(f"{what}: {error}") from None
    if config.actuator is None:
        raise ConfigError(f"{what}: actuator: paradyn size needs an [actuator] table (supply_pressure, "
                          "dead_volume_cap, dead_volume_rod; docs/actuators.md)")
    out = output_folder(args.out)
    runs = _runs(setup, args.motion)
    try:
        sizing = size_legs(robot, config, [results for _, results in runs], labels=[label for label, _ in runs])
    except (ConfigError, PoseError) as error:
        raise type(error)(f"{what}: {error}") from None
    cylinders, beta = sizing.cylinders(), config.actuator.bulk_modulus
    along = [natural_frequencies(robot, cylinders, beta, results["q"]) for _, results in runs]
    bandwidth = args.bandwidth if args.bandwidth is not None else max(
        motion_bandwidth(results["t"], results["stroke_accel"]) for _, results in runs)
    axes = _map_axes(robot, runs, args.map, args.map_points)
    fmap = frequency_map(robot, cylinders, beta, axes)
    lowest = float(min(v["frequency"][:, 0].min() for v in along))
    threshold = config.actuator.bandwidth_factor * bandwidth
    columns = [robot.coordinates.index(name) for name in fmap.names]

    try:
        out.mkdir(parents=True, exist_ok=True)
        files = [out / "sizing.csv", out / "frequencies.csv"]
        write_sizing_csv(files[0], sizing)
        write_frequencies_csv(files[1], [(results["t"], v) for (_, results), v in zip(runs, along)], robot.coordinates,
                              robot.legs)
        files += save_sizing_plots([(label, results["t"], v["frequency"]) for (label, results), v in zip(runs, along)],
                                   fmap, threshold, out, paths=[results["q"][:, columns] for _, results in runs],
                                   title=f"paradyn size: {what}")
    except OSError as error:
        raise ParadynError(f"cannot write {error.filename or out}: {error.strerror or error}") from None

    _print_table(what, runs, robot, sizing_rows(sizing))
    print(SIZES_NOTE)
    print()
    for line in pump_lines(sizing):
        print(line)
    mapped = np.isfinite(fmap.lowest)
    say(f"lowest natural frequency: {lowest:.4g} Hz along the motions; over the map "
        + (f"{np.nanmin(fmap.lowest):.4g} .. {np.nanmax(fmap.lowest):.4g} Hz at {int(mapped.sum())} of "
           f"{mapped.size} poses" if mapped.any() else "no pose within the cylinders' strokes"))
    say(f"motions' bandwidth: {bandwidth:.4g} Hz (x {config.actuator.bandwidth_factor:g} = {threshold:.4g} Hz)")
    for line in design_warnings(sizing, lowest, bandwidth):
        print(f"paradyn: warning: {line}", file=sys.stderr)
    print()
    print(f"wrote {', '.join(str(path) for path in files)}")
    return 0
