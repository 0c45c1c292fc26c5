"""Values far outside a robot's scale, which are most often a unit typed
wrong (millimetres for metres, bar for pascals): each check returns the
message that names the likely slip, or None. SI units throughout paradyn."""

from __future__ import annotations

import math

BAR = 1e5
"""Pa: no supply, valve drop or oil stiffness of a real machine is below one bar."""

POSE_SIZES = 20.0
"""A prismatic coordinate this many robot sizes from home is past any robot's reach."""


def pressure_slip(key, value):
    """`key` = `value` (Pa) below a bar: in bar or MPa?"""
    if 0.0 < value < BAR:
        return (f"{key} = {value:g} Pa is below 1 bar: a pressure in bar or MPa? The config's unit is Pa "
                f"({value:g} bar is {value * BAR:g} Pa, {value:g} MPa is {value * 1e6:g} Pa)")
    return None


def diameter_slip(key, value, length):
    """`key` = `value` (m), a diameter, larger than its leg's `length` (m): in mm?"""
    if value > length:
        return (f"{key} = {value:g} m is larger than the leg ({length:.3g} m long): a diameter in mm? The config's "
                f"unit is m ({value:g} mm is {value / 1000:g} m)")
    return None


def position_slip(key, value, home, size):
    """`key` = `value` (m), a prismatic coordinate, more than :data:`POSE_SIZES`
    robot sizes `size` (m) from its `home` (m): in mm?"""
    if math.isfinite(value) and abs(value - home) > POSE_SIZES * size:
        return (f"{key} = {value:g} m is {abs(value - home) / size:.0f} times the robot's size ({size:.3g} m) from "
                f"home: a position in mm? The unit is m ({value:g} mm is {value / 1000:g} m)")
    return None
