"""An exciting motion: a periodic one that determines the base parameters
well (Swevers, Ganseman, Tukel, De Schutter and Van Brussel 1997).

Each coordinate moves by a finite Fourier series about home,
``q_j(t) = home_j + sum_l A_jl sin(l w t) + B_jl (cos(l w t) - 1)``, which
starts at home and repeats every period ``2 pi / w``; the first harmonic's
coefficients are set by the others, ``A_j1 = -sum_l l A_jl`` and ``B_j1 =
-sum_l l^2 B_jl`` (l >= 2), so that the robot starts, and ends every
period, at rest at home (zero rate and acceleration): a motion a machine
can begin from standstill. Its coefficients
minimise the condition number of the base regressor stacked over a period,
each column scaled by a typical size of its parameter (so that the number
compares forces, not units; each Coulomb friction's ``sign`` of the
stroke rate smoothed as ``tanh(rate / (0.02 L_c / s))`` so that the
objective has a gradient), while every sample of the period keeps the
joint limits, a singularity measure below a bound, the Hooke joints' and
the platform's tilt below a bound, and the stroke rate and acceleration
bounds given: their excess enters the objective as a penalty.
scipy's L-BFGS-B minimises it from a small random motion, restarted
from a few of them; each minimum is then scaled towards rest at home until
it keeps every bound exactly (the penalty leaves it a little outside), at
the design's samples and then at every sample of the motion returned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParadynError
from ..motion import motion_from_arrays
from .base import base_parameters, typical_sizes
from .bounds import TILT_MAX, excess, sample_bounds

PENALTY = 1e3


@dataclass(frozen=True)
class Excitation:
    """A designed excitation.

    Attributes
    ----------
    motion : paradyn.Motion
        The samples of the whole run.
    period : float
        s.
    sine, cosine : ndarray, shape (k, harmonics)
        ``A_jl``, ``B_jl`` (m or rad).
    condition : float
        The scaled base regressor's condition number over a period, at
        the design's samples, Coulomb's sign smoothed (module docstring).
    base : BaseParameters
        The base parameters it was designed for.
    """

    motion: object
    period: float
    sine: np.ndarray
    cosine: np.ndarray
    condition: float
    base: object


def series(t, sine, cosine, period, home):
    """q, qd, qdd of the Fourier series at times `t`."""
    harmonics = np.arange(1, sine.shape[1] + 1)
    w = 2.0 * math.pi / period * harmonics  # (L,)
    phase = np.outer(t, w)  # (N, L)
    s, c = np.sin(phase), np.cos(phase)
    q = home + s @ sine.T + (c - 1.0) @ cosine.T
    qd = (c * w) @ sine.T - (s * w) @ cosine.T
    qdd = -(s * w**2) @ sine.T - (c * w**2) @ cosine.T
    return q, qd, qdd


def excitation(robot, duration, *, period=None, harmonics=5, rate=200.0, limits=None, condition_max=10.0,
               tilt_max=TILT_MAX, stroke_rate_max=None, stroke_accel_max=None, starts=2, iterations=200, seed=0,
               base=None) -> Excitation:
    """Design an excitation of `robot` (module docstring).

    Parameters
    ----------
    duration : float
        s; rounded up to whole periods.
    period : float, optional
        s; default ``min(duration, 2)``: harmonics up to 2.5 Hz by default.
    harmonics : int
        At least 2.
    rate : float
        Samples per second of the motion returned.
    limits : paradyn.Limits, optional
        The joint limits every sample keeps (default none but the robot's
        singularity condition).
    condition_max : float
        The largest singularity measure a sample may have.
    tilt_max : float
        The largest tilt of each Hooke joint and of the platform (rad),
        unless `limits` sets a lower one: a measure of how close a pose
        comes to a singularity says nothing of joints' ranges, and a
        motion free of them wanders to poses no machine takes.
    stroke_rate_max, stroke_accel_max : float, optional
        Bounds of every ``|stroke rate|``, ``|stroke acceleration|``.
    starts, iterations : int
        Random starts of the minimisation, and its iterations from each.
    seed : int
        Of the starts.
    base : BaseParameters, optional
        Default :func:`~paradyn.identify.base_parameters`.

    Raises
    ------
    ParadynError
        When no start keeps the bounds, or for fewer than 2 harmonics or a
        period longer than the duration.
    """
    from scipy.optimize import minimize

    if harmonics < 2:
        raise ParadynError(f"harmonics: at least 2 (the first is set by the others), got {harmonics}")
    period = min(duration, 2.0) if period is None else period
    if period > duration:
        raise ParadynError(f"period: {period:g} s is longer than the duration {duration:g} s")
    periods = max(1, math.ceil(duration / period - 1e-9))
    base = base_parameters(robot) if base is None else base
    k, names = len(robot.coordinates), robot.inertial_parameters.names
    scale = typical_sizes(robot)[base.independent]
    revolute = np.array(robot.joint_types) == "revolute"
    span = np.where(revolute, 0.1, 0.03 * robot.model.characteristic_length)
    design_t = np.linspace(0.0, period, 8 * harmonics * 4, endpoint=False)
    check_t = np.linspace(0.0, period, 16 * harmonics * 4, endpoint=False)
    bounds = sample_bounds(limits, condition_max, tilt_max, stroke_rate_max, stroke_accel_max)

    order = np.arange(2, harmonics + 1)
    coulomb = _coulomb_columns(robot, names, base)
    smooth_rate = 0.02 * robot.model.characteristic_length  # m/s

    def unpack(x):
        free = x.reshape(2, k, harmonics - 1) * span[None, :, None]
        sine = np.concatenate((-(free[0] @ order)[:, None], free[0]), axis=1)  # at rest at home
        cosine = np.concatenate((-(free[1] @ order**2)[:, None], free[1]), axis=1)
        return sine, cosine

    def violation(sine, cosine, times=check_t):
        motion = series(times, sine, cosine, period, robot.home)
        try:
            res = robot.evaluate(*motion, outputs=tuple(bounds), check=False, threads=1)
        except ParadynError:
            return math.inf
        total = 0.0
        for value in excess(res, bounds).values():
            total += float(np.sum(value))
        return total

    def objective(x):
        sine, cosine = unpack(x)
        excess = violation(sine, cosine)
        if not math.isfinite(excess):
            return 1e6
        try:
            y = robot.regressor(*series(design_t, sine, cosine, period, robot.home), check=False, threads=1)
        except ParadynError:
            return 1e6
        yb = base.regressor(y)
        for leg, column, viscous in coulomb:  # sign(rate) smoothed: a gradient the optimiser can follow
            yb[:, leg, column] = np.tanh(y[:, leg, viscous] / smooth_rate)
        w = yb.reshape(-1, base.count) * scale
        return math.log(_condition(w)) + PENALTY * excess

    rng = np.random.default_rng(seed)
    best, best_x = math.inf, None
    for _ in range(starts):
        x = _feasible(rng.uniform(-1.0, 1.0, 2 * k * (harmonics - 1)) / harmonics, lambda x: violation(*unpack(x)))
        if x is None:
            continue
        found = minimize(objective, x, method="L-BFGS-B", options={"maxiter": iterations})
        # The penalty leaves a minimum a little outside the bounds: back inside.
        x = _feasible(found.x, lambda x: violation(*unpack(x)))
        value = math.inf if x is None else objective(x)
        if value < best:
            best, best_x = value, x
    t = np.arange(0.0, periods * period + 0.5 / rate, 1.0 / rate)
    # Every sample of the motion written keeps the bounds, not only the design's.
    one_period = t[t < period]
    best_x = None if best_x is None else _feasible(best_x, lambda x: violation(*unpack(x), times=one_period))
    if best_x is None:
        raise ParadynError("no excitation found that keeps the limits: widen them or lower the speed bounds")
    sine, cosine = unpack(best_x)
    motion = motion_from_arrays(t, *series(t, sine, cosine, period, robot.home), names=robot.coordinates)
    return Excitation(motion, period, sine, cosine, float(math.exp(min(objective(best_x), 50.0))), base)


def _feasible(x, violation, shrink=0.9, tries=60):
    """`x` scaled down towards rest at home (which keeps every bound) until
    the motion keeps them, or None."""
    for _ in range(tries):
        if violation(x) == 0.0:
            return x
        x = shrink * x
    return None


def _coulomb_columns(robot, names, base):
    """(leg, its Coulomb base column, its viscous standard column) of each
    leg whose Coulomb friction is a base parameter of its own: its column is
    sign(stroke rate), the viscous one the stroke rate."""
    out = []
    for i, leg in enumerate(robot.legs):
        coulomb, viscous = names.index(f"leg.{leg}.friction.coulomb"), names.index(f"leg.{leg}.friction.viscous")
        at = np.flatnonzero(base.independent == coulomb)
        if at.size and np.count_nonzero(base.combination[at[0]]) == 1:
            out.append((i, int(at[0]), viscous))
    return out


def _condition(w):
    """cond(w), from the eigenvalues of w^T w (a small matrix: fast), at most 1e12."""
    eigenvalues = np.linalg.eigvalsh(w.T @ w)
    if not eigenvalues[0] > 1e-24 * eigenvalues[-1]:
        return 1e12
    return float(np.sqrt(eigenvalues[-1] / eigenvalues[0]))
