"""The forward maps: the poses of given actuator strokes (Newton's forward
kinematics) and the coordinates' rates of given stroke rates.

The math is in the C++ core (docs/workspace.md); this module checks the
arguments, calls it over threads and returns numpy arrays::

    >>> import numpy as np, paradyn
    >>> robot = paradyn.Robot()
    >>> paradyn.forward_kinematics(robot, [0.05, 0.0, -0.02]).q         # Newton from home
    array([ 0.76219936,  0.06467842, -0.1710935 ])

Poses are the robot's coordinates ``q`` (:attr:`paradyn.Robot.coordinates`),
strokes one per leg in m. Every assembly mode of the strokes, rather than
the one Newton reaches: :func:`paradyn.assembly_modes`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from .arrays import thread_count, vectors
from .errors import MotionError, PoseError, SingularityError


@dataclass(frozen=True)
class ForwardSolution:
    """Result of :func:`forward_kinematics`. Without a sample axis when one
    stroke vector was given.

    Attributes
    ----------
    q : ndarray, shape (N, k)
        The coordinates found, revolute ones in (-pi, pi].
    iterations : ndarray of int, shape (N,)
        Newton steps taken.
    residual : ndarray, shape (N,)
        ``max_i |stroke_i(q) - strokes_i|`` (m).
    measure : ndarray, shape (N,)
        The singularity measure at ``q`` (the larger of the Jacobian's and
        the legs'; docs/method.md).
    outcome : ndarray of str, shape (N,)
        ``"converged"``, or ``"converged at a singular pose"`` (with
        ``check=False`` only).
    rejected_trials : ndarray of int, shape (N,)
        Trial poses of the step halving that the legs could not take.
    """

    q: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray
    measure: np.ndarray
    outcome: np.ndarray
    rejected_trials: np.ndarray


def stroke_problem(robot, strokes):
    """Why `robot` cannot take `strokes` (one per leg), naming the first leg
    that cannot: ``stroke_A = -1.5 m shortens the leg to -0.5 m, its
    closed_length 1 m plus the stroke``; None when it can (the core's rule
    of each leg kind)."""
    problem = _core.stroke_problem(robot.model, np.asarray(strokes, dtype=np.float64))
    if problem is None:
        return None
    leg, why = problem
    return f"stroke_{robot.legs[leg]} = {float(strokes[leg]):g} m {why}"


def forward_kinematics(robot, strokes, q0=None, *, continuation=False, tolerance=1e-13, max_iterations=30,
                       threads=None, check=True) -> ForwardSolution:
    """The coordinates of given actuator strokes, by Newton's method.

    Newton with the analytic Jacobian from the start pose `q0`; it converges,
    in a few steps from a nearby start, to the assembly mode whose basin holds
    `q0`. For every mode use :func:`paradyn.assembly_modes`.

    Parameters
    ----------
    robot : Robot
    strokes : array_like, shape (n,) or (N, n)
        One stroke per leg (m).
    q0 : array_like, shape (k,) or (N, k), optional
        Start pose(s); default the home pose.
    continuation : bool, optional
        Start each sample from the previous sample's solution (the first from
        `q0`): for a trajectory of strokes in time order. Runs on one thread.
    tolerance : float, optional
        Stop when the largest stroke error is at most this (m).
    max_iterations : int, optional
        Newton steps before giving up.
    threads : int, optional
        Threads to split the samples over; default all cores.
    check : bool, optional
        True: converging at a singular pose is an error (SingularityError);
        False: it is returned, with its outcome and measure.

    Returns
    -------
    ForwardSolution

    Raises
    ------
    MotionError
        For arrays of the wrong shape or type.
    SingularityError
        At the first sample where Newton converged at, or stopped on, a
        singular pose (the latter whatever `check`).
    PoseError
        At the first sample whose strokes are invalid (NaN, or a leg no longer
        than zero) or where Newton did not converge, naming the sample, its
        strokes, the residual and the trial poses it could not evaluate.
    """
    k = len(robot.coordinates)
    strokes, single = vectors("strokes", strokes, k)
    q0, _ = vectors("q0", robot.home if q0 is None else q0, k)
    if not continuation and len(q0) == 1:
        q0 = np.ascontiguousarray(np.broadcast_to(q0, strokes.shape))
    if not continuation and len(q0) != len(strokes):
        raise MotionError(f"q0: expected 1 or {len(strokes)} poses, got {len(q0)}")
    if continuation:
        q0 = q0[:1]
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, int) or max_iterations < 0:
        raise ValueError(f"max_iterations: expected a non-negative integer, got {max_iterations!r}")
    if not tolerance > 0:
        raise ValueError(f"tolerance: must be positive, got {tolerance!r}")
    out = _core.forward_kinematics_batch(robot.model, strokes, q0, continuation, float(tolerance),
                                         max_iterations, thread_count(threads))
    singular = np.isin(out["status"], _core.SINGULAR_STATUSES)
    accepted = (out["status"] == 0) | (singular & out["converged"] & (not check))
    failed = np.flatnonzero(~accepted)
    if failed.size:
        s = int(failed[0])
        where = "" if single else f"sample {s}: "
        what = _core.describe_status(int(out["status"][s]))
        problem = stroke_problem(robot, strokes[s])
        if problem:
            raise PoseError(f"{where}strokes ({', '.join(f'{x:.6g}' for x in strokes[s])}) m: {problem}")
        if singular[s]:
            state = "converged at a singular pose" if out["converged"][s] else "stopped at a singular pose"
            raise SingularityError(f"{where}strokes ({', '.join(f'{x:.6g}' for x in strokes[s])}) m: {state}: "
                                   f"{what}: singularity measure {out['measure'][s]:.3g} above "
                                   f"limits.singularity_condition {robot.model.singularity_condition:.3g}")
        raise PoseError(f"{where}strokes ({', '.join(f'{x:.6g}' for x in strokes[s])}) m: {what} (residual "
                        f"{out['residual'][s]:.3g} m after {out['iterations'][s]} iterations, "
                        f"{out['rejected_trials'][s]} trial poses out of reach)")
    outcome = np.where(singular, "converged at a singular pose", "converged")
    fields = (out["q"], out["iterations"], out["residual"], out["measure"], outcome, out["rejected_trials"])
    return ForwardSolution(*(f[0] for f in fields) if single else fields)


def forward_rates(robot, q, stroke_rate, stroke_accel=None, *, threads=None):
    """The coordinates' rates and accelerations from the actuators' (forward
    velocity and acceleration maps).

    ``qd = J^-1 stroke_rate`` and ``qdd = J^-1 (stroke_accel - b)``, where
    ``b`` (the velocity-product terms of eq. (17)) is the stroke acceleration
    at ``qdd = 0``.

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (k,) or (N, k)
        Poses (m, rad), e.g. from :func:`forward_kinematics`.
    stroke_rate : array_like, shape like `q`
        Stroke rates (m/s).
    stroke_accel : array_like, shape like `q`, optional
        Stroke accelerations (m/s^2); default zero.
    threads : int, optional
        Threads to split the samples over; default all cores.

    Returns
    -------
    qd, qdd : ndarray, shape like `q`
        The coordinates' rates (m/s, rad/s) and accelerations (m/s^2, rad/s^2).

    Raises
    ------
    PoseError
        At the first sample where the pose cannot be taken or the Jacobian is
        singular.
    """
    k = len(robot.coordinates)
    q, single = vectors("q", q, k)
    stroke_rate, _ = vectors("stroke_rate", stroke_rate, k)
    stroke_accel, _ = vectors("stroke_accel", np.zeros_like(q) if stroke_accel is None else stroke_accel, k)
    out = _core.forward_rates_batch(robot.model, q, stroke_rate, stroke_accel, thread_count(threads))
    failed = np.flatnonzero(out["status"])
    if failed.size:
        s = int(failed[0])
        where = "" if single else f"sample {s}: "
        raise PoseError(f"{where}q = ({', '.join(f'{x:.6g}' for x in q[s])}): "
                        f"{_core.describe_status(int(out['status'][s]))}")
    if single:
        return out["qd"][0], out["qdd"][0]
    return out["qd"], out["qdd"]

