"""``sizing.csv`` (one row per leg: its cylinder, forces, pressures, flows,
powers, valve and oil column; or, with a ``[drive]``, its motor's torques,
speeds and powers) and ``frequencies.csv`` (the natural
frequencies and the lowest mode along the motions), written whole or not at
all. SI units;
numbers are the shortest text that reads back to the same double."""

import csv

import numpy as np

from .atomic import atomic_write

SIZING_COLUMNS = {
    "leg": ("—", "the leg's name", lambda s: s.leg),
    "bore": ("m", "`D`, the piston's diameter", lambda s: s.bore),
    "rod": ("m", "`d`, the rod's diameter", lambda s: s.rod),
    "sized": ("—", "what was picked from ISO 3320: `bore rod`, `bore`, `rod` or empty (both given)",
              lambda s: " ".join(s.sized)),
    "area_cap": ("m²", "`A1 = π D² / 4`", lambda s: s.area_cap),
    "area_rod": ("m²", "`A2 = π (D² − d²) / 4`, the annulus", lambda s: s.area_rod),
    "stroke_min": ("m", "the cylinder's end with the piston at the cap", lambda s: s.demand.stroke_min),
    "stroke_max": ("m", "its end with the piston at the rod end", lambda s: s.demand.stroke_max),
    "peak_push": ("N", "the motions' largest extending force", lambda s: s.demand.push),
    "peak_pull": ("N", "their largest retracting force", lambda s: s.demand.pull),
    "stall_push": ("N", "`p_s A1 − p_r A2`", lambda s: s.stall_push),
    "stall_pull": ("N", "`p_s A2 − p_r A1`", lambda s: s.stall_pull),
    "cap_pressure": ("Pa", "the cap side's pressure at the peak push, `(F + p_r A2) / A1`", lambda s: s.cap_pressure),
    "rod_pressure": ("Pa", "the rod side's at the peak pull, `(F + p_r A1) / A2`", lambda s: s.rod_pressure),
    "buckling_length": ("m", "the extended leg's length that may buckle", lambda s: s.demand.buckling_length),
    "buckling_load": ("N", "Euler's, `π² E I / L²`, `I = π d⁴ / 64`", lambda s: s.buckling_load),
    "peak_speed": ("m/s", "the largest `|stroke rate|`", lambda s: s.peak_speed),
    "peak_cap_flow": ("m³/s", "`A1 |v|`, its peak", lambda s: s.peak_cap_flow),
    "mean_cap_flow": ("m³/s", "its mean over the motions' time", lambda s: s.mean_cap_flow),
    "peak_rod_flow": ("m³/s", "`A2 |v|`, its peak", lambda s: s.peak_rod_flow),
    "mean_rod_flow": ("m³/s", "its mean", lambda s: s.mean_rod_flow),
    "peak_supply_flow": ("m³/s", "the flow the leg draws: `A1 v` extending, `A2 |v|` retracting; its peak",
                         lambda s: s.peak_supply_flow),
    "mean_supply_flow": ("m³/s", "its mean", lambda s: s.mean_supply_flow),
    "peak_hydraulic_power": ("W", "`(p_s − p_r)` times the supply flow, its peak", lambda s: s.peak_hydraulic_power),
    "mean_hydraulic_power": ("W", "its mean", lambda s: s.mean_hydraulic_power),
    "peak_mechanical_power": ("W", "the largest `|f v|`", lambda s: s.peak_mechanical_power),
    "mean_mechanical_power": ("W", "the mean of `f v`", lambda s: s.mean_mechanical_power),
    "valve_flow": ("m³/s", "the valve's rated flow needed at `valve_rated_drop`", lambda s: s.valve_flow),
    "valve_rated_flow": ("m³/s", "the valve's, as set (empty: not set)", lambda s: s.valve_rated_flow),
    "stiffness_min": ("N/m", "the oil column's `k` over the motions, least", lambda s: s.stiffness_min),
    "stiffness_max": ("N/m", "most", lambda s: s.stiffness_max),
}
"""Column of ``sizing.csv`` -> (unit, meaning, its value of a :class:`paradyn.sizing.LegSizing`)."""


DRIVE_COLUMNS = {
    "leg": ("—", "the leg's name", lambda s: s.leg),
    "ratio": ("—", "`N` of a RUS leg's gearbox, motor turns per crank turn (empty: a screw)",
              lambda s: s.drive.ratio if s.drive.lead is None else None),
    "lead": ("m", "`L` of a UPS or PUS leg's screw, travel per motor turn (empty: a gearbox)", lambda s: s.drive.lead),
    "sized": ("—", "`ratio` or `lead` when picked here for the least RMS torque, else empty",
              lambda s: ("ratio" if s.drive.lead is None else "lead") if s.sized else ""),
    "transmission": ("rad/rad or rad/m", "`N` or `2π / L`: motor radians per crank radian or per metre of stroke",
                     lambda s: s.ratio),
    "efficiency": ("—", "`η` of the gearbox or screw", lambda s: s.drive.efficiency),
    "rotor_inertia": ("kg m²", "`J_m`, the rotor's", lambda s: s.drive.rotor_inertia),
    "peak_torque": ("N m", "the motor's largest `|τ_m|` over the motions", lambda s: s.peak_torque),
    "rms_torque": ("N m", "its RMS over the motions' time", lambda s: s.rms_torque),
    "peak_speed": ("rad/s", "the motor's largest `|ω_m|`", lambda s: s.peak_speed),
    "rms_speed": ("rad/s", "its RMS", lambda s: s.rms_speed),
    "peak_power": ("W", "the largest power the motor gives, `τ_m ω_m`", lambda s: s.peak_power),
    "peak_regenerated_power": ("W", "the largest power the load gives back to the motor",
                               lambda s: s.peak_regenerated_power),
    "regenerated_energy": ("J", "what the load gives back over the motions", lambda s: s.regenerated_energy),
    "rms_torque_margin": ("—", "`rated_torque / rms_torque − 1` (negative: the motor falls short)",
                          lambda s: s.margins["rms_torque"]),
    "peak_torque_margin": ("—", "`peak_torque / peak |τ_m| − 1`", lambda s: s.margins["peak_torque"]),
    "rms_speed_margin": ("—", "`rated_speed / rms_speed − 1`", lambda s: s.margins["rms_speed"]),
    "peak_speed_margin": ("—", "`max_speed / peak |ω_m| − 1`", lambda s: s.margins["peak_speed"]),
}
"""Column of ``sizing.csv`` with a ``[drive]`` -> (unit, meaning, its value of a
:class:`paradyn.drive_sizing.DriveSizing`)."""


def _cell(value):
    """A number as the shortest text that reads back to it; None as empty."""
    if value is None:
        return ""
    return repr(float(value)) if not isinstance(value, str) else value


def _write_legs(path, columns, legs):
    """One row per leg of `legs`, the values `columns` (name -> (unit, meaning, get)) get, atomically."""
    with atomic_write(path, "w", encoding="utf-8", newline="") as file:
        writer = csv.writer(file, lineterminator="\n")
        writer.writerow(columns)
        for leg in legs:
            writer.writerow(_cell(get(leg)) for _, _, get in columns.values())


def write_sizing_csv(path, sizing):
    """Write one row per leg of a :class:`paradyn.sizing.Sizing`, atomically
    (columns :data:`SIZING_COLUMNS`)."""
    _write_legs(path, SIZING_COLUMNS, sizing.legs)


def write_drive_csv(path, drives):
    """Write one row per leg of :func:`paradyn.drive_sizing.size_drives`'s list,
    atomically (columns :data:`DRIVE_COLUMNS`)."""
    _write_legs(path, DRIVE_COLUMNS, drives)


def write_frequencies_csv(path, runs, coordinates, legs):
    """Write the natural frequencies along the motions, atomically.

    Parameters
    ----------
    path : str or os.PathLike
    runs : sequence of (t, vibration)
        Per motion: its times (N,) and :func:`paradyn.sizing.natural_frequencies`'s
        dict (``frequency`` (N, k), ``modes`` (N, k, k), ``leg_stiffness`` (N, n)).
    coordinates, legs : sequence of str
        The robot's.

    Notes
    -----
    Columns: ``motion`` (0 for the config's, then the ``--motion`` files in
    order), ``t`` (s), ``frequency_1`` ... ``frequency_k`` (Hz, ascending),
    ``mode_1_NAME`` for each coordinate NAME (the lowest mode, ``v^T M v =
    1``, its largest component positive), ``stiffness_X`` (N/m, leg X's
    oil column).
    """
    k = len(coordinates)
    with atomic_write(path, "w", encoding="utf-8", newline="") as file:
        writer = csv.writer(file, lineterminator="\n")
        writer.writerow(["motion", "t", *(f"frequency_{j + 1}" for j in range(k)),
                         *(f"mode_1_{name}" for name in coordinates), *(f"stiffness_{leg}" for leg in legs)])
        for m, (t, vibration) in enumerate(runs):
            lowest = vibration["modes"][:, :, 0]
            sign = np.sign(lowest[np.arange(len(t)), np.abs(lowest).argmax(axis=1)])
            for s in range(len(t)):
                writer.writerow([m, _cell(t[s]), *map(_cell, vibration["frequency"][s]), *map(_cell, sign[s] * lowest[s]),
                                 *map(_cell, vibration["leg_stiffness"][s])])
