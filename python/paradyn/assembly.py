"""Every assembly mode of a set of actuator strokes: the platform poses the
legs can hold at them, proven complete up to three coordinates (interval
branch and bound), searched by Newton from many starts above
(docs/workspace.md)::

    >>> import paradyn
    >>> len(paradyn.assembly_modes(paradyn.Robot(), [0.05, 0.0, -0.02]).q)
    8

Joint limits, for the modes' ``reachable`` flags, are keyword arguments
named as the ``[limits]`` keys of a config file; one left at None is not
checked, as everywhere in paradyn.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from .arrays import vectors
from .errors import MotionError, PoseError
from .forward import stroke_problem
from .limits import broken_limits, resolve_limits

ASSEMBLY_SEARCH_STARTS = _core.ASSEMBLY_SEARCH_STARTS
"""Newton starts of the assembly-mode search of members with more than
:data:`MAX_PROVEN_COORDINATES` coordinates (the core's default)."""

MAX_PROVEN_COORDINATES = _core.MAX_PROVEN_COORDINATES
"""The most coordinates whose assembly modes the interval search proves complete."""


@dataclass(frozen=True)
class AssemblyModeSet:
    """The assembly modes of one set of strokes (:func:`assembly_modes`),
    nearest to the home pose first.

    Attributes
    ----------
    coordinates : tuple of str
        The robot's coordinate names, the columns of `q`.
    q : ndarray, shape (M, k)
        The poses, revolute coordinates in (-pi, pi] (m, rad).
    residual : ndarray, shape (M,)
        ``max_i |stroke_i(q) - strokes_i|`` (m).
    certified : ndarray of bool, shape (M,)
        Proven the only solution in a box around it (the interval search;
        False only near a singular, double, solution). Always False for the
        search by Newton starts.
    reachable : ndarray of bool, shape (M,)
        Not singular and within the joint limits.
    why_not : tuple of tuple of str
        Why each mode is not reachable: the limits it breaks, with the legs
        and the worst value (``limits.ball_angle_max = 0.5 rad exceeded by
        leg C: ball joint angle 0.587 rad``), or that it is singular; none
        for a reachable one.
    measure : ndarray, shape (M,)
        The singularity measure there (the larger of the Jacobian's and the
        legs'; ``inf``: singular).
    jacobian_cond : ndarray, shape (M,)
        The singularity measure of the Jacobian alone.
    method : str
        ``"interval"``: the interval branch and bound, which proves its
        list complete (members with up to three coordinates);
        ``"newton"``: Newton from many starts, which does not.
    complete : bool
        Proven: the whole domain was searched and every box decided, so the
        list is every solution, each once. Never for ``"newton"``.
    exhausted : bool
        The interval search ran to the end (no budget or capacity limit was
        hit, and its domain is bounded).
    undecided : int
        Boxes left undecided at the smallest width (near singular solutions).
    boxes : int
        Boxes the interval search examined.
    starts : int
        Newton starts of the search (0 for ``"interval"``).
    converged : int
        Of them, those that converged to a solution.
    hits : ndarray of int, shape (M,)
        The starts that converged to each mode (zeros for ``"interval"``).
    bounded : bool
        The search's domain is a proven bound on the solutions' prismatic
        coordinates. False: ``"interval"`` searched nothing (the passive
        chain's prismatic axes can line up, so no bound follows);
        ``"newton"`` spread its starts over a scale of the robot instead.
    full : bool
        ``"newton"``: the list reached its capacity and a mode found was
        left out.
    """

    coordinates: tuple
    q: np.ndarray
    residual: np.ndarray
    certified: np.ndarray
    reachable: np.ndarray
    why_not: tuple
    measure: np.ndarray
    jacobian_cond: np.ndarray
    method: str
    complete: bool
    exhausted: bool
    undecided: int
    boxes: int
    starts: int
    converged: int
    hits: np.ndarray
    bounded: bool
    full: bool


def assembly_modes(robot, strokes, *, stroke_min=None, stroke_max=None, hooke_angle_max=None,
                   ball_angle_max=None, platform_tilt_max=None, method=None, min_width=1e-9,
                   max_boxes=4_000_000, starts=ASSEMBLY_SEARCH_STARTS) -> AssemblyModeSet:
    """The platform poses the legs can hold at the given strokes.

    Members with up to three coordinates: every one, by interval branch and
    bound with the Krawczyk test over the whole configuration space of the
    passive chain (docs/workspace.md); when ``complete``, the list is proven
    to hold every solution exactly once. More coordinates (the Gough-Stewart
    platform): the distinct solutions that Newton's method reaches from
    `starts` points of a low-discrepancy (Halton) sequence over the space, a
    search that proves nothing about what it did not find.

    Parameters
    ----------
    robot : Robot
    strokes : array_like, shape (n,)
        One stroke per leg (m).
    stroke_min, stroke_max, hooke_angle_max, ball_angle_max, platform_tilt_max : float, optional
        Joint limits (m, rad) for the ``reachable`` flags; None: not checked.
    method : {None, "interval", "newton"}, optional
        The search; None: ``"interval"`` for up to three coordinates, else
        ``"newton"``.
    min_width : float, optional
        ``"interval"``: boxes are not cut below this width (rad; prismatic
        coordinates in units of the characteristic length).
    max_boxes : int, optional
        ``"interval"``: budget of the search.
    starts : int, optional
        ``"newton"``: Newton starts.

    Returns
    -------
    AssemblyModeSet
        Zero modes when the strokes cannot be assembled.

    Raises
    ------
    PoseError
        For strokes a leg cannot take (NaN, infinite, or a UPS leg no longer
        than zero), naming the first such leg and why.
    MotionError
        For strokes of the wrong shape.
    ValueError
        For an unknown method, ``"interval"`` with more than three
        coordinates, or a bad budget.
    """
    k = len(robot.coordinates)
    strokes, single = vectors("strokes", strokes, k)
    if not single:
        raise MotionError(f"strokes: expected shape ({k},), got {strokes.shape}")
    method = method or ("interval" if k <= MAX_PROVEN_COORDINATES else "newton")
    if method not in ("interval", "newton"):
        raise ValueError(f"method: expected 'interval' or 'newton', got {method!r}")
    if method == "interval" and k > MAX_PROVEN_COORDINATES:
        raise ValueError(f"method 'interval': proves the modes of up to {MAX_PROVEN_COORDINATES} coordinates; "
                         f"this robot has {k}")
    for name, value in (("max_boxes", max_boxes), ("starts", starts)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise ValueError(f"{name}: expected a positive integer, got {value!r}")
    limits = resolve_limits(robot, stroke_min=stroke_min, stroke_max=stroke_max, hooke_angle_max=hooke_angle_max,
                            ball_angle_max=ball_angle_max, platform_tilt_max=platform_tilt_max)
    problem = stroke_problem(robot, strokes[0])
    if problem:
        raise PoseError(f"strokes ({', '.join(f'{x:.6g}' for x in strokes[0])}) m: {problem}")
    try:
        if method == "interval":
            out = _core.assembly_modes(robot.model, strokes, float(min_width), int(max_boxes))
        else:
            out = _core.assembly_search(robot.model, strokes, int(starts))
    except ValueError as error:
        raise PoseError(f"strokes ({', '.join(f'{x:.6g}' for x in strokes[0])}) m: {error}") from None
    q = out["q"]  # nearest home first
    measures = _core.measure_poses_batch(robot.model, q, limits.core(), False, 1)
    measure = np.maximum(measures["jacobian_cond"], np.nan_to_num(measures["leg_cond"], nan=np.inf).max(axis=1,
                                                                                                        initial=0.0))
    measure[measures["status"] != 0] = np.inf  # exactly on a Hooke joint singularity: no measures
    interval = method == "interval"
    exhausted = bool(interval and out["exhausted"] and out["bounded"])
    return AssemblyModeSet(
        coordinates=robot.coordinates, q=q, residual=out["residual"], certified=out["certified"],
        reachable=measures["within_limits"], why_not=_why_not(robot, q, measures["within_limits"], measure, limits),
        measure=measure,
        jacobian_cond=np.where(measures["status"] == 0, measures["jacobian_cond"], np.inf), method=method,
        complete=bool(exhausted and out["undecided"] == 0), exhausted=exhausted,
        undecided=int(out["undecided"]) if interval else 0, boxes=int(out["boxes"]) if interval else 0,
        starts=0 if interval else int(out["starts"]), converged=0 if interval else int(out["converged"]),
        hits=np.zeros(len(q), dtype=np.int32) if interval else out["hits"],
        bounded=bool(out["bounded"] if interval else out["box_proven"]), full=bool(not interval and out["full"]),
    )


def _why_not(robot, q, reachable, measure, limits):
    """Each mode's reason not to be reachable (:attr:`AssemblyModeSet.why_not`)."""
    condition = robot.model.singularity_condition
    reasons = []
    for pose, ok, value in zip(q, reachable, measure):
        if ok:
            reasons.append(())
        elif not value <= condition:
            reasons.append((f"singular: measure {value:.3g} above limits.singularity_condition {condition:g}",))
        else:
            at_rest = np.zeros((1, len(pose)))
            one = robot.evaluate(pose[None], at_rest, at_rest, limits=limits, check=False)
            reasons.append(tuple(broken_limits(limits, robot.legs, one)))
    return tuple(reasons)
