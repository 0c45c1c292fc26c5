"""Joint limits, checked at every sample by the C++ core.

The ``[limits]`` table of a config file (every key optional; a key left out
is not checked, everywhere: runs, forward kinematics, workspace maps,
reports)::

    [limits]
    stroke_min = -0.2            # m, each actuator's stroke
    stroke_max = 0.3             # m
    force_max = 500.0            # N, |force|
    hooke_angle_max = 0.6        # rad, tilt of a leg's axis from its home axis
    ball_angle_max = 1.2         # rad, leg axis to the ball joint's axis (default the platform normal)
    platform_tilt_max = 0.5      # rad, platform normal to z0
    on_limit = "error"           # or "warn": go on, report, flag the samples
    singularity_condition = 1e8  # the singularity measure above which a pose is singular

Inside paradyn a bound not set is None, and only None: :meth:`Limits.core`
turns it into the core's infinite bound, at the call into the core.

A singular pose (the singularity measure of the Jacobian or of a leg's
Hooke-joint system above ``singularity_condition``, docs/method.md) is
refused by the model itself, whatever ``on_limit`` says.

The assembly-mode and workspace functions take the same bounds as keyword
arguments (:data:`LIMIT_KEYS`, :func:`resolve_limits`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _core
from .arrays import real_number
from .errors import ConfigError, LimitError

BOUNDS = ("stroke_min", "stroke_max", "force_max", "hooke_angle_max", "ball_angle_max", "platform_tilt_max")
"""The limits' keys, as the core names them."""

LIMIT_KEYS = BOUNDS
"""The limits the workspace functions take as keyword arguments (m, rad, N)."""

# limit -> (what it bounds, unit, "below" or "above")
_WORDING = {
    "stroke_min": ("stroke", "m", "below"),
    "stroke_max": ("stroke", "m", "above"),
    "force_max": ("|force|", "N", "above"),
    "hooke_angle_max": ("Hooke joint angle", "rad", "above"),
    "ball_angle_max": ("ball joint angle", "rad", "above"),
    "platform_tilt_max": ("platform tilt", "rad", "above"),
}


@dataclass(frozen=True)
class Limits:
    """Joint limits (None: not checked) and what to do when one is passed.

    Attributes
    ----------
    stroke_min, stroke_max : float or None
        Bounds of each actuator's stroke (m).
    force_max : float or None
        Bound of each actuator's ``|force|`` (N).
    hooke_angle_max : float or None
        Bound of each leg axis's tilt from its home axis (rad).
    ball_angle_max : float or None
        Bound of the angle between each leg axis and its ball joint's axis (rad).
    platform_tilt_max : float or None
        Bound of the platform normal's tilt from ``z0`` (rad).
    on_limit : {"error", "warn"}
        ``"error"``: a violation stops the run; ``"warn"``: the run goes on,
        each violated limit is reported once and the samples are flagged.
    singularity_condition : float
        The singularity measure above which a pose is singular (> 1); the
        model's (:class:`paradyn.Robot`), read here from the config.

    Raises
    ------
    ValueError
        Naming the key, for a bad value (the core's check of the bounds).
    """

    stroke_min: float | None = None
    stroke_max: float | None = None
    force_max: float | None = None
    hooke_angle_max: float | None = None
    ball_angle_max: float | None = None
    platform_tilt_max: float | None = None
    on_limit: str = "error"
    singularity_condition: float = _core.SINGULARITY_CONDITION

    def __post_init__(self):
        if self.on_limit not in ("error", "warn"):
            raise ValueError(f'limits.on_limit: expected "error" or "warn", got {self.on_limit!r}')
        for name in (*BOUNDS, "singularity_condition"):
            value = getattr(self, name)
            if value is not None or name == "singularity_condition":
                object.__setattr__(self, name, real_number(f"limits.{name}", value, ValueError))
        _core.validate_singularity_condition(self.singularity_condition)
        self.core().validate()

    def core(self) -> _core.Limits:
        """The bounds for the core: one not set (None) is the core's infinite
        bound, not checked; the one place where "no bound" is an infinity."""
        limits = _core.Limits()
        for name in BOUNDS:
            value = getattr(self, name)
            if value is not None:
                setattr(limits, name, value)
        return limits

    @property
    def checked(self) -> bool:
        """Whether any bound is set."""
        return any(getattr(self, name) is not None for name in BOUNDS)


def default_limits(robot) -> dict:
    """The joint limits used where none is given: none. paradyn checks only
    the limits you set (a config's ``[limits]``, or the workspace functions'
    keyword arguments).

    Returns
    -------
    dict
        ``{key: None}`` for every key of :data:`LIMIT_KEYS`: None is "not
        checked", everywhere in paradyn (the core's infinite bound is made
        by :meth:`Limits.core` alone).
    """
    return dict.fromkeys(LIMIT_KEYS)


def resolve_limits(robot=None, **given) -> Limits:
    """The limits the workspace functions check: `given`, the rest unchecked.

    Parameters
    ----------
    robot : Robot, optional
        Unused: the limits do not depend on the robot.
    **given : float or None
        Any of :data:`LIMIT_KEYS` (m, rad, N); None or an infinite bound is
        not checked.

    Returns
    -------
    Limits

    Raises
    ------
    ConfigError
        For an unknown key or a bad value, naming its ``limits.`` key.
    """
    values = {}
    for key, value in given.items():
        if key not in LIMIT_KEYS:
            raise ConfigError(f"limits.{key}: unknown limit (expected one of {', '.join(LIMIT_KEYS)})")
        if value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
            raise ConfigError(f"limits.{key}: expected a number, got {type(value).__name__}")
        value = float(value)
        if math.isnan(value):
            raise ConfigError(f"limits.{key}: expected a number, got {value!r}")
        if not math.isinf(value):
            values[key] = value
    try:
        return Limits(**values)
    except ValueError as error:
        raise ConfigError(str(error)) from None


def _limit_leg(limit, legs, leg):
    """The leg a limit's record names (none for the platform's tilt)."""
    return None if limit == "platform_tilt_max" else legs[leg]


def broken_limits(limits: Limits, legs, results) -> list[str]:
    """One line per limit `results` break (evaluated with ``limits=limits``),
    the legs that break it and the worst value: ``limits.stroke_max = 0.4 m
    exceeded by leg B: stroke 0.41 m``, ``... by legs A, B: stroke up to 0.45
    m (leg B)``, ``... by every leg: ...``."""
    worst = {}  # limit -> [(value, leg name)], in the report's order
    for limit, leg, _, _, _, _, value in results.limit_report.records():
        worst.setdefault(limit, []).append((value, _limit_leg(limit, legs, leg)))
    lines = []
    for limit, breaks in worst.items():
        what, unit, side = _WORDING[limit]
        value, leg = (min if side == "below" else max)(breaks, key=lambda b: b[0])
        head = f"limits.{limit} = {getattr(limits, limit):g} {unit} exceeded"
        if leg is None:
            lines.append(f"{head}: {what} {value:.6g} {unit}")
        elif len(breaks) == 1:
            lines.append(f"{head} by leg {leg}: {what} {value:.6g} {unit}")
        else:
            extreme = "down to" if side == "below" else "up to"
            by = "every leg" if len(breaks) == len(legs) else f"legs {', '.join(name for _, name in breaks)}"
            lines.append(f"{head} by {by}: {what} {extreme} {value:.6g} {unit} (leg {leg})")
    return lines


def _where(t, index, leg):
    return f"t = {t:.6g} s (sample {index})" + (f", leg {leg}" if leg else "")


class LimitMonitor:
    """Gathers the core's limit reports of a run, chunk after chunk.

    In ``"error"`` mode :meth:`update` raises LimitError at the first
    violation; in ``"warn"`` mode it returns which samples violate a limit
    and keeps, per limit and leg, the first and the worst sample for
    :meth:`report`.

    Parameters
    ----------
    limits : Limits
    legs : sequence of str
        The robot's legs, in order.
    """

    def __init__(self, limits: Limits, legs):
        self.limits = limits
        self._legs = tuple(legs)
        self._report = _core.LimitReport()
        self._times = {}  # sample -> t, for the first and worst samples

    def _leg(self, limit, leg):
        return _limit_leg(limit, self._legs, leg)

    def update(self, results, offset: int = 0) -> np.ndarray:
        """Fold one chunk's results (evaluated with ``limits=``) in; return
        its per-sample violation flags (N,) bool. `offset`: the index of the
        chunk's first sample in the run."""
        t = results["t"]
        records = results.limit_report.records()
        for limit, leg, count, first, first_value, worst, worst_value in records:
            self._times[offset + first] = t[first]
            self._times[offset + worst] = t[worst]
        if records and self.limits.on_limit == "error":
            limit, leg, _, first, value, _, _ = min(records, key=lambda r: r[3])
            what, unit, side = _WORDING[limit]
            raise LimitError(f"{_where(t[first], offset + first, self._leg(limit, leg))}: {what} {value:.6g} {unit} "
                             f"{side} limits.{limit} = {getattr(self.limits, limit):g} {unit}")
        self._report.merge(results.limit_report, offset)
        return results["limit_violated"].astype(bool)

    def report(self) -> list[str]:
        """One line per violated limit (and leg): first and worst sample."""
        lines = []
        for limit, leg, count, first, first_value, worst, worst_value in self._report.records():
            what, unit, _ = _WORDING[limit]
            leg_name = self._leg(limit, leg)
            lines.append(
                f"limits.{limit} = {getattr(self.limits, limit):g} {unit} exceeded"
                + (f" by leg {leg_name}" if leg_name else "")
                + f" in {count} samples: first at t = {self._times[first]:.6g} s ({what} {first_value:.6g} {unit}),"
                f" worst at t = {self._times[worst]:.6g} s ({what} {worst_value:.6g} {unit})")
        return lines
