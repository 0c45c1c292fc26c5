"""What every sample of a designed motion or pose set keeps: the config's
joint limits, a singularity measure below a bound, the Hooke joints' and
the platform's tilt below a bound, and the stroke rate and acceleration
bounds given; and by how much a sample exceeds them."""

from __future__ import annotations

import math

import numpy as np

TILT_MAX = 0.35
"""rad (20 deg): the default bound of each Hooke joint's and the platform's tilt."""
_SIGNED = ("stroke_rate", "stroke_accel", "force")  # bounded in magnitude


def sample_bounds(limits, condition_max, tilt_max, stroke_rate_max=None, stroke_accel_max=None) -> dict:
    """output name -> its bound (for the stroke, (low, high)): what every sample keeps."""
    bounds = {"jacobian_cond": condition_max, "leg_cond": condition_max, "hooke_angle": tilt_max,
              "platform_tilt": tilt_max}
    if limits is not None:
        if limits.stroke_min is not None or limits.stroke_max is not None:
            low = -math.inf if limits.stroke_min is None else limits.stroke_min
            high = math.inf if limits.stroke_max is None else limits.stroke_max
            bounds["stroke"] = (low, high)
        for name in ("hooke_angle", "ball_angle", "platform_tilt"):
            bound = getattr(limits, f"{name}_max")
            if bound is not None:
                bounds[name] = min(bound, bounds.get(name, math.inf))
        if limits.force_max is not None:
            bounds["force"] = limits.force_max
    if stroke_rate_max is not None:
        bounds["stroke_rate"] = stroke_rate_max
    if stroke_accel_max is not None:
        bounds["stroke_accel"] = stroke_accel_max
    return bounds


def excess(results, bounds) -> dict:
    """output name -> the squared excess over its bound of each of its values
    in `results` (shape of the output; 0 within the bound, a non-finite
    value far beyond it)."""
    out = {}
    for name, bound in bounds.items():
        if name == "stroke":
            low, high = bound
            below, above = np.maximum(low - results[name], 0.0), np.maximum(results[name] - high, 0.0)
            out[name] = below**2 + above**2
            continue
        value = np.abs(results[name]) if name in _SIGNED else results[name]
        value = np.where(np.isfinite(value), value, 1e6 * bound)
        out[name] = np.maximum(value / bound - 1.0, 0.0) ** 2
    return out
