"""The hydraulic legs' sizing as rows of a table (``paradyn size`` prints
them, the report shows them), and the report's section on it::

    from paradyn.viz import sizing_report
    html = sizing_report.sizing_section(robot, config, results)   # "" without [actuator]
"""

import base64
import html
import math

from ..sizing import END_CONDITION, design_warnings, motion_bandwidth, natural_frequencies, size_legs
from .figures import new_figure, png_bytes
from .sizing_plots import plot_lowest_frequency

_L_PER_MIN = 60_000.0  # m^3/s -> L/min


SIZES_NOTE = "bore and rod: the smallest ISO 3320 sizes that hold the motions, but those marked given"
"""What the bore and rod cells of :func:`sizing_rows` are."""


def drive_rows(drives):
    """Each leg's drive (:func:`paradyn.drive_sizing.size_drives`), one row
    per quantity, a cell per leg, in the units a designer reads (rpm, W).

    Returns
    -------
    list of (str, str, list of str)
        (quantity, unit, the legs' cells).
    """
    def row(label, unit, get, digits=4):
        return label, unit, [f"{get(leg):.{digits}g}" for leg in drives]

    def transmission(leg):  # a sized ratio or lead plain, a given one marked
        value = f"{leg.drive.ratio:.4g}" if leg.drive.lead is None else f"{leg.drive.lead * 1000:.4g} mm"
        return value + ("" if leg.sized else " given")

    rpm = 60.0 / (2.0 * math.pi)
    return [
        ("ratio or lead", "—", [transmission(leg) for leg in drives]),
        row("peak torque", "N m", lambda s: s.peak_torque),
        row("motor's peak torque", "N m", lambda s: s.drive.peak_torque),
        row("RMS torque", "N m", lambda s: s.rms_torque),
        row("motor's rated torque", "N m", lambda s: s.drive.rated_torque),
        row("peak speed", "rpm", lambda s: s.peak_speed * rpm),
        row("motor's max speed", "rpm", lambda s: s.drive.max_speed * rpm),
        row("RMS speed", "rpm", lambda s: s.rms_speed * rpm),
        row("peak power", "W", lambda s: s.peak_power),
        row("peak regenerated power", "W", lambda s: s.peak_regenerated_power),
        row("regenerated energy", "J", lambda s: s.regenerated_energy),
        *(row(f"margin, {name.replace('_', ' ')}", "—", lambda s, name=name: s.margins[name], 3)
          for name in ("rms_torque", "peak_torque", "rms_speed", "peak_speed")),
    ]


def sizing_rows(sizing):
    """The sizing, one row per quantity, a cell per leg, in the units a
    designer reads (mm, MPa, L/min, kW).

    Returns
    -------
    list of (str, str, list of str)
        (quantity, unit, the legs' cells).
    """
    def row(label, unit, get, digits=4):
        return label, unit, [f"{get(leg):.{digits}g}" for leg in sizing.legs]

    def sized(leg, name):  # a picked ISO 3320 size plain, a given one marked (SIZES_NOTE)
        return f"{getattr(leg, name) * 1000:g}" + ("" if name in leg.sized else " given")

    return [
        ("bore", "mm", [sized(leg, "bore") for leg in sizing.legs]),
        ("rod", "mm", [sized(leg, "rod") for leg in sizing.legs]),
        ("stroke", "m", [f"{leg.demand.stroke_min:.4g} .. {leg.demand.stroke_max:.4g}" for leg in sizing.legs]),
        row("peak push", "kN", lambda s: s.demand.push / 1000),
        row("stall push", "kN", lambda s: s.stall_push / 1000),
        row("peak pull", "kN", lambda s: s.demand.pull / 1000),
        row("stall pull", "kN", lambda s: s.stall_pull / 1000),
        row("cap side at peak push", "MPa", lambda s: s.cap_pressure / 1e6),
        row("rod side at peak pull", "MPa", lambda s: s.rod_pressure / 1e6),
        row("buckling length", "m", lambda s: s.demand.buckling_length),
        row("Euler load / stall push", "—", lambda s: s.buckling_load / s.stall_push if s.stall_push > 0 else math.inf,
            3),
        row("peak speed", "m/s", lambda s: s.peak_speed),
        row("cap flow, peak", "L/min", lambda s: s.peak_cap_flow * _L_PER_MIN),
        row("cap flow, mean", "L/min", lambda s: s.mean_cap_flow * _L_PER_MIN),
        row("rod flow, peak", "L/min", lambda s: s.peak_rod_flow * _L_PER_MIN),
        row("rod flow, mean", "L/min", lambda s: s.mean_rod_flow * _L_PER_MIN),
        row("hydraulic power, peak", "kW", lambda s: s.peak_hydraulic_power / 1000),
        row("hydraulic power, mean", "kW", lambda s: s.mean_hydraulic_power / 1000),
        row("mechanical power, peak", "kW", lambda s: s.peak_mechanical_power / 1000),
        row("mechanical power, mean", "kW", lambda s: s.mean_mechanical_power / 1000, 3),
        row("valve flow at its rated drop", "L/min", lambda s: s.valve_flow * _L_PER_MIN),
        ("valve's rated flow", "L/min", ["—" if leg.valve_rated_flow is None else
                                          f"{leg.valve_rated_flow * _L_PER_MIN:.4g}" for leg in sizing.legs]),
        row("oil column k, least", "N/µm", lambda s: s.stiffness_min / 1e6),
        row("oil column k, most", "N/µm", lambda s: s.stiffness_max / 1e6),
    ]


def pump_lines(sizing):
    """What the pump must give, as lines of text."""
    a = sizing.actuator
    return [
        f"pump: peak flow {sizing.pump_flow * _L_PER_MIN:.4g} L/min at {a.supply_pressure / 1e6:.4g} MPa, "
        f"{sizing.pump_power / 1000:.4g} kW (mean flow {sizing.pump_mean_flow * _L_PER_MIN:.4g} L/min, "
        "what it must give with an accumulator)",
        f"strokes from {'[limits]' if sizing.strokes_from == 'limits' else 'the motions'}; buckling: "
        f"{END_CONDITION}; valve: p_v = {a.valve_pressure_used / 1e6:.4g} MPa left at the peak force",
    ]


def sizing_section(robot, config, results):
    """The report's section on the hydraulic legs, for the report's motion.

    Parameters
    ----------
    robot : Robot
    config : paradyn.Config
        Without an ``[actuator]`` table there is no section.
    results : Results
        Of ``robot.run(motion)``.

    Returns
    -------
    str
        HTML (``<h2>`` and its content), or ``""``.
    """
    if config.actuator is None:
        return ""
    sizing = size_legs(robot, config, [results])
    vibration = natural_frequencies(robot, sizing.cylinders(), config.actuator.bulk_modulus, results["q"])
    bandwidth = motion_bandwidth(results["t"], results["stroke_accel"])
    threshold = config.actuator.bandwidth_factor * bandwidth
    lowest = float(vibration["frequency"][:, 0].min())
    figure = new_figure(7.5, 4.0)
    plot_lowest_frequency([("the motion", results["t"], vibration["frequency"])], threshold, figure.subplots())
    png = base64.b64encode(png_bytes(figure, None)).decode("ascii")
    head = "".join(f"<th>{html.escape(name)}</th>" for name in ("quantity", "unit", *robot.legs))
    body = "".join(
        "<tr><td>" + html.escape(label) + "</td><td>" + html.escape(unit) + "</td>"
        + "".join(f'<td class="num">{html.escape(cell)}</td>' for cell in cells) + "</tr>"
        for label, unit, cells in sizing_rows(sizing))
    notes = [SIZES_NOTE, *pump_lines(sizing),
             f"lowest natural frequency on the oil columns: {lowest:.4g} Hz; the motion's bandwidth "
             f"{bandwidth:.4g} Hz (x {config.actuator.bandwidth_factor:g} = {threshold:.4g} Hz)"]
    notes += [f"warning: {line}" for line in design_warnings(sizing, lowest, bandwidth)]
    return ("<h2>Hydraulic legs: sizing and natural frequencies</h2>\n"
            '<p class="note">Cylinders of the ISO 3320 series for this motion, the valves, the pump and the oil '
            "columns' stiffness, as <code>paradyn size</code> gives them (docs/actuators.md).</p>\n"
            f"<table><tr>{head}</tr>{body}</table>\n"
            + "".join(f'<p class="note">{html.escape(line)}</p>\n' for line in notes)
            + f'<img src="data:image/png;base64,{png}" alt="lowest natural frequency along the motion">\n')
