"""Workspace maps: the reachable poses and their quality measures on a grid
of poses, the volume and slices of the reachable set, and the default grid
of ``paradyn workspace``.

The math is in the C++ core (docs/workspace.md); this module checks the
arguments, calls it over threads and returns numpy arrays::

    >>> import paradyn
    >>> from paradyn.workspace import grid_axes
    >>> robot = paradyn.Robot()
    >>> grid = paradyn.workspace_map(robot, *grid_axes(robot, points=(11, 13)))
    >>> grid.volume_unit
    'm rad^2'

Poses are the robot's coordinates ``q`` (:attr:`paradyn.Robot.coordinates`).
Joint limits are keyword arguments named as the ``[limits]`` keys of a
config file; one left at None is not checked, as everywhere in paradyn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _core
from .arrays import check_finite, grid_points, thread_count
from .errors import MotionError
from .limits import Limits, resolve_limits

MAX_POSES = 5_000_000
"""Largest workspace grid, in poses (about 180 bytes of results each)."""


@dataclass(frozen=True)
class WorkspaceMap:
    """The workspace measures on a grid of poses (:func:`workspace_map`).

    The grid has one axis per coordinate of the robot, in order; an axis of
    one value fixes that coordinate (a slice, or the orientation of a
    constant-orientation workspace). Every array has the grid's shape (then
    a leg axis where noted): index ``[i0, i1, ...]`` for the pose
    ``(axes[0][i0], axes[1][i1], ...)``. Poses the legs cannot take
    (``status != 0``) hold NaN. Each axis is also an attribute named after
    its coordinate: ``grid.z``, ``grid.alpha1`` for the paper's robot.

    Attributes
    ----------
    coordinates : tuple of str
        The robot's coordinate names.
    joint_types : tuple of str
        Each coordinate's joint, "prismatic" (m) or "revolute" (rad).
    legs : tuple of str
        The legs' names, in the order of every leg axis.
    axes : tuple of ndarray
        The grid axes, increasing (m, rad).
    slice_axis : int
        The coordinate the figures slice the map across: of the mapped ones
        (more than one value), the one whose joint axis at home is nearest
        the vertical ``z0`` (the paper's ``z``).
    slice_name : str
        What that coordinate is: "height" when it is the height of G (a
        prismatic joint along ``+z0``, G's height at home: the paper's
        ``z``), else its name.
    limits : Limits
        The limits checked (m, rad, N).
    status : ndarray of uint8
        0, or why the pose cannot be taken (``paradyn._core.describe_status``).
    reachable : ndarray of bool
        Not singular and within every limit checked.
    boundary : ndarray of bool
        Reachable with an unreachable neighbour along a mapped axis, or on
        the edge of the grid's mapped axes.
    stroke, hooke_angle, ball_angle : ndarray, (..., n)
        Strokes (m); Hooke joint angles, leg axis from its home axis (rad);
        ball joint angles, leg axis to the ball joint's axis (rad).
    platform_tilt : ndarray
        Platform normal to ``z0`` (rad).
    leg_cond : ndarray, (..., n)
        The singularity measure of each leg's Hooke-joint system (its eq. (14)
        matrix; docs/method.md).
    jacobian_det : ndarray
        ``det J``: its sign tells the side of the singular locus.
    jacobian_cond : ndarray
        The singularity measure of ``J`` (docs/method.md).
    static_force : ndarray, (..., n)
        The actuator forces that hold the robot at rest there (N); NaN
        without statics.
    payload : ndarray
        Largest downward force at ``G`` the actuators hold within
        ``force_max`` (N); NaN without statics.
    jacobian_singular : ndarray of bool
        The singular locus ``det J = 0`` passes between this node and a
        neighbour along a grid axis (``det J`` changes sign and is the
        smaller of the two here), or the measure of ``J`` is above
        ``singularity_condition``: a grid rarely lands on the locus itself.
    hooke_singular : ndarray of bool
        Some leg's measure above ``singularity_condition`` (its Hooke joint,
        or a PUS leg's slider: the name is the paper robot's), or the pose
        exactly on a Hooke joint singularity.
    """

    coordinates: tuple
    joint_types: tuple
    legs: tuple
    axes: tuple
    slice_axis: int
    slice_name: str
    limits: Limits
    status: np.ndarray
    reachable: np.ndarray
    boundary: np.ndarray
    stroke: np.ndarray
    hooke_angle: np.ndarray
    ball_angle: np.ndarray
    platform_tilt: np.ndarray
    leg_cond: np.ndarray
    jacobian_det: np.ndarray
    jacobian_cond: np.ndarray
    static_force: np.ndarray
    payload: np.ndarray
    jacobian_singular: np.ndarray
    hooke_singular: np.ndarray

    def __getattr__(self, name):
        coordinates = self.__dict__.get("coordinates", ())
        if name in coordinates:
            return self.axes[coordinates.index(name)]
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")

    @property
    def mapped(self) -> tuple:
        """The indices of the axes with more than one value, in order."""
        return tuple(a for a, axis in enumerate(self.axes) if len(axis) > 1)

    @property
    def plane(self) -> tuple:
        """The mapped axes other than :attr:`slice_axis`: the two that span
        each slice of the figures."""
        return tuple(a for a in self.mapped if a != self.slice_axis)

    @property
    def volume_unit(self) -> str:
        """The unit of :attr:`volume`: m^p rad^r for p prismatic and r
        revolute mapped coordinates, e.g. "m rad^2" (the paper's), "m^3"."""
        return volume_unit(self.joint_types, self.axes)

    @property
    def volume(self) -> float:
        """Measure of the reachable set in the mapped coordinates
        (:attr:`volume_unit`), by the trapezoidal rule on the grid; NaN when
        no axis has 2 values. A lower bound when :attr:`touches_edge`."""
        return _integral(self.reachable, self.axes, self.mapped)

    @property
    def slice_area(self) -> np.ndarray:
        """Reachable measure of each slice across :attr:`slice_axis`, over the
        :attr:`plane` coordinates, shape (n,) (the paper's: rad^2)."""
        reachable = np.moveaxis(self.reachable, self.slice_axis, 0)
        others = [a for a in range(len(self.axes)) if a != self.slice_axis]
        plane = [others.index(a) for a in self.plane]
        return np.array([_integral(r, [self.axes[a] for a in others], plane) for r in reachable])

    @property
    def slice_range(self) -> tuple[float, float]:
        """Lowest and highest reachable value of the :attr:`slice_axis`
        coordinate on the grid (the paper's: height); NaN when none is reachable."""
        others = tuple(a for a in range(len(self.axes)) if a != self.slice_axis)
        rows = np.flatnonzero(self.reachable.any(axis=others))
        axis = self.axes[self.slice_axis]
        return (float(axis[rows[0]]), float(axis[rows[-1]])) if rows.size else (math.nan, math.nan)

    @property
    def largest_jacobian_cond(self) -> float:
        """Largest :attr:`jacobian_cond` over the reachable poses: the
        singularity measure of ``J`` alone, not the legs' (:attr:`leg_cond`),
        whose larger is the singularity measure (docs/method.md)."""
        return float(self.jacobian_cond[self.reachable].max()) if self.reachable.any() else math.nan

    @property
    def payload_capacity(self) -> float:
        """Downward force at ``G`` held everywhere in the reachable set: the
        smallest :attr:`payload` there (N); NaN without statics or reachable poses."""
        return float(self.payload[self.reachable].min()) if self.reachable.any() else math.nan

    @property
    def touches_edge(self) -> bool:
        """Whether reachable poses lie on the edge of a mapped axis (the
        workspace may go on beyond it)."""
        r = self.reachable
        return any(np.take(r, [0, -1], axis=a).any() for a in self.mapped)


def _integral(reachable, axes, mapped):
    """The trapezoidal rule of the indicator `reachable` over the `mapped`
    axes (the others hold one value each); NaN when none is mapped."""
    if not mapped:
        return math.nan
    total = reachable.astype(float)
    for a in reversed(range(total.ndim)):
        weights = _trapezoid_weights(axes[a]) if a in mapped else np.ones(1)
        total = np.tensordot(total, weights, axes=([a], [0]))
    return float(total)


def _trapezoid_weights(axis: np.ndarray):
    """Trapezoidal-rule weights of a grid axis of at least 2 values."""
    step = np.diff(axis)
    weights = np.zeros(len(axis))
    weights[:-1] += step / 2
    weights[1:] += step / 2
    return weights


def _axis(name: str, value) -> np.ndarray:
    try:
        array = np.atleast_1d(np.asarray(value, dtype=np.float64))
    except (TypeError, ValueError) as error:
        raise MotionError(f"{name}: expected real numbers ({error})") from None
    if array.ndim != 1 or array.size == 0:
        raise MotionError(f"{name}: expected a non-empty 1-D array, got shape {array.shape}")
    check_finite(name, array)
    if np.any(np.diff(array) <= 0):
        raise MotionError(f"{name}: must be strictly increasing")
    return array


def _neighbour_marks(values: np.ndarray, pair, axes) -> np.ndarray:
    """Nodes where ``pair(a, b)`` holds with a neighbour along one of `axes`;
    `pair` gets the two sides of every grid edge and says which side to mark."""
    marks = np.zeros(values.shape, dtype=bool)
    for axis in axes:
        lo = [slice(None)] * values.ndim
        hi = [slice(None)] * values.ndim
        lo[axis], hi[axis] = slice(None, -1), slice(1, None)
        a, b = values[tuple(lo)], values[tuple(hi)]
        mark_a, mark_b = pair(a, b)
        marks[tuple(lo)] |= mark_a
        marks[tuple(hi)] |= mark_b
    return marks


def volume_unit(joint_types, axes) -> str:
    """The unit of a workspace volume over the `axes` (one per coordinate of
    the `joint_types`) with more than one value: m^p rad^r for p prismatic
    and r revolute ones, e.g. "m rad^2" (the paper's), "m^3"."""
    mapped = [kind for kind, axis in zip(joint_types, axes) if len(axis) > 1]
    counts = [mapped.count(kind) for kind in ("prismatic", "revolute")]
    return " ".join(unit if count == 1 else f"{unit}^{count}" for unit, count in zip(("m", "rad"), counts) if count)


def _joint_axes(robot) -> np.ndarray:
    """Each chain joint's unit axis at home, shape (k, 3)."""
    k = len(robot.coordinates)
    return robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k), check=False).chain_axis


def slice_axis(robot, mapped) -> int:
    """Of the `mapped` coordinates (indices), the one the workspace figures
    slice across: the one whose joint axis at home is nearest the vertical
    ``z0`` (the first of equals); the paper's ``z``, a Gough-Stewart
    platform's ``z`` for positions and ``yaw`` for orientations."""
    axes = _joint_axes(robot)
    return max(mapped, key=lambda a: (round(abs(axes[a][2]), 12), -a))


def _slice_name(robot, axis) -> str:
    """"height" for a coordinate that is the height of G (prismatic along
    +z0, G's height at home), else the coordinate's name."""
    height = (robot.joint_types[axis] == "prismatic" and robot.home[axis] == robot.home_height
              and np.allclose(_joint_axes(robot)[axis], [0, 0, 1], rtol=0, atol=1e-12))
    return "height" if height else robot.coordinates[axis]


def workspace_map(robot, *axes, stroke_min=None, stroke_max=None, hooke_angle_max=None, ball_angle_max=None,
                  platform_tilt_max=None, force_max=None, statics=True, threads=None,
                  slice_along=None) -> WorkspaceMap:
    """The workspace and its quality measures on a grid of poses.

    A pose is reachable when the legs can take it, it is not singular (the
    singularity measure, docs/method.md) and every limit given holds:
    strokes, Hooke joint angles, ball joint angles, platform tilt, and with
    statics the actuator forces at rest.

    Parameters
    ----------
    robot : Robot
    *axes : array_like, 1-D, increasing
        One grid axis per coordinate of the robot, in order (the paper's
        ``z`` [m], ``alpha1``, ``alpha2`` [rad]; a Gough-Stewart platform's
        ``x, y, z`` [m], ``yaw, pitch, roll`` [rad]); a scalar fixes that
        coordinate: one value of a slice, or the orientation of a
        constant-orientation workspace. At most :data:`MAX_POSES` poses in all.
    stroke_min, stroke_max, hooke_angle_max, ball_angle_max, platform_tilt_max, force_max : float, optional
        Joint limits (m, rad) and the actuator force bound (N), also that of
        the payload; None: not checked (no payload bound: ``inf``).
    statics : bool, optional
        Compute the static payload (the inverse dynamics at rest at every
        pose); without it ``payload`` is NaN and the map is faster.
    threads : int, optional
        Threads to split the poses over; default all cores.
    slice_along : str, optional
        The coordinate of :attr:`WorkspaceMap.slice_axis` (a slice's own,
        whose one value it is at); default :func:`slice_axis` of the mapped
        coordinates.

    Returns
    -------
    WorkspaceMap

    Raises
    ------
    ConfigError
        For an invalid limit, naming its ``limits.`` key.
    MotionError
        For a bad grid axis, not one per coordinate, or an unknown
        `slice_along`.
    """
    names = robot.coordinates
    if len(axes) != len(names):
        raise MotionError(f"expected {len(names)} grid axes, one per coordinate ({', '.join(names)}), "
                          f"got {len(axes)}")
    if slice_along is not None and slice_along not in names:
        raise MotionError(f"slice_along: expected one of {', '.join(names)}, got {slice_along!r}")
    axes = tuple(_axis(name, axis) for name, axis in zip(names, axes))
    shape = tuple(len(a) for a in axes)
    if math.prod(shape) > MAX_POSES:
        raise MotionError(f"grid of {math.prod(shape)} poses: at most {MAX_POSES} at once")
    limits = resolve_limits(robot, stroke_min=stroke_min, stroke_max=stroke_max, hooke_angle_max=hooke_angle_max,
                            ball_angle_max=ball_angle_max, platform_tilt_max=platform_tilt_max, force_max=force_max)
    grid = grid_points(axes)
    out = _core.measure_poses_batch(robot.model, grid, limits.core(), bool(statics), thread_count(threads))
    arrays = {key: value.reshape(shape + value.shape[1:]) for key, value in out.items()}
    mapped = tuple(a for a, n in enumerate(shape) if n > 1)
    reachable = arrays["within_limits"]
    unreachable_neighbour = _neighbour_marks(reachable, lambda a, b: (~b, ~a), mapped)
    for axis in mapped:  # beyond the grid's edge counts as unreachable
        edges = [slice(None)] * len(shape)
        edges[axis] = [0, -1]
        unreachable_neighbour[tuple(edges)] = True
    det = arrays["jacobian_det"]
    with np.errstate(invalid="ignore"):
        jacobian_singular = _neighbour_marks(
            det, lambda a, b: ((a * b < 0) & (np.abs(a) <= np.abs(b)), (a * b < 0) & (np.abs(b) < np.abs(a))),
            mapped)
    threshold = robot.model.singularity_condition
    jacobian_singular |= arrays["singular"] & (arrays["jacobian_cond"] > threshold)
    hooke_singular = arrays["singular"] & (arrays["leg_cond"] > threshold).any(axis=-1)  # NaN: False
    hooke_singular |= arrays["status"] == _core.STATUS_SINGULAR_HOOKE_JOINT  # exactly on it: no measures
    cut = names.index(slice_along) if slice_along else slice_axis(robot, mapped) if mapped else 0
    return WorkspaceMap(
        coordinates=names, joint_types=robot.joint_types, legs=robot.legs, axes=axes,
        slice_axis=cut, slice_name=_slice_name(robot, cut), limits=limits, status=arrays["status"],
        reachable=reachable, boundary=reachable & unreachable_neighbour, stroke=arrays["stroke"],
        hooke_angle=arrays["hooke_angle"], ball_angle=arrays["ball_angle"],
        platform_tilt=arrays["platform_tilt"], leg_cond=arrays["leg_cond"], jacobian_det=det,
        jacobian_cond=arrays["jacobian_cond"], static_force=arrays["static_force"], payload=arrays["payload"],
        jacobian_singular=jacobian_singular, hooke_singular=hooke_singular,
    )


PRESCAN_POINTS = 21
"""Values along each coordinate of the scan that finds a default range (:func:`grid_axes`)."""


def grid_axes(robot, fixed=None, ranges=None, *, points=(41, 61), half_angle=math.pi / 2, **limits) -> tuple:
    """The axes of a workspace grid, for :func:`workspace_map`: the default
    grid of ``paradyn workspace``.

    The coordinates not `fixed` are mapped, each over its range in `ranges`
    or else a default one: for the paper's robot ``z`` from 0 to the highest
    the legs reach with strokes up to ``stroke_max`` (not set: up to their
    closed length) and ``alpha1, alpha2`` in +- `half_angle`; for any other
    member the box around the reachable poses of a scan of
    :data:`PRESCAN_POINTS` values per mapped coordinate, over home +-
    `half_angle` for a revolute one and, for a prismatic one, home +- 2
    characteristic lengths doubled until the box holds them (up to 64), two
    scan steps wider, out to the millimetre or the degree (within home +-
    `half_angle`); the scan's box when none is reachable.

    Parameters
    ----------
    robot : Robot
    fixed : dict, optional
        ``{coordinate index: value}`` (m, rad) of the coordinates the map
        does not vary; default none.
    ranges : dict, optional
        ``{coordinate index: (low, high)}`` (m, rad) of mapped coordinates.
    points : (int, int), optional
        Values along the slice coordinate (:func:`slice_axis` of the mapped
        ones) and along each of the others.
    half_angle : float, optional
        Default half range of a revolute coordinate around home (rad).
    **limits : float or None
        The limits of :func:`workspace_map`, for the default ranges.

    Returns
    -------
    tuple of ndarray
        One axis per coordinate, increasing; a fixed coordinate's of its one
        value.

    Raises
    ------
    MotionError
        When every coordinate is fixed, or a range is of a fixed one.
    ConfigError
        For an invalid limit, naming its ``limits.`` key.
    """
    fixed, ranges = fixed or {}, dict(ranges or {})
    names = robot.coordinates
    mapped = [j for j in range(len(names)) if j not in fixed]
    if not mapped:
        raise MotionError(f"fixed: every coordinate ({', '.join(names)}) is fixed; a map varies at least one")
    for j in ranges:
        if j not in mapped:
            raise MotionError(f"ranges: {names[j]} is fixed, not mapped")
    if robot.is_paper:
        top = _paper_top_height(robot, resolve_limits(robot, **limits).stroke_max)
        for j in mapped:
            revolute = robot.joint_types[j] == "revolute"
            ranges.setdefault(j, (robot.home[j] - half_angle, robot.home[j] + half_angle) if revolute else (0.0, top))
    pending = [j for j in mapped if j not in ranges]
    cut = slice_axis(robot, mapped)
    count = {j: points[0] if j == cut else points[1] for j in mapped}
    axes = [np.array([fixed[j]]) if j in fixed else None for j in range(len(names))]
    for j, (low, high) in ranges.items():
        axes[j] = _spread(low, high, count[j])
    if pending:
        for j, (low, high) in _scanned_ranges(robot, axes, pending, half_angle, limits).items():
            axes[j] = _spread(low, high, count[j])
    return tuple(axes)


def _paper_top_height(robot, stroke_max):
    """Highest z any pose of the paper's robot can have with every stroke <=
    `stroke_max` (None: a single-stage cylinder's stroke, at most its closed
    length): |G - A1| <= l4 + L."""
    paper = robot.model.paper
    closed = float(robot.model.leg(0).parameters.closed_length)
    longest = closed + (closed if stroke_max is None else stroke_max)
    return math.sqrt(max((paper.platform_radius + longest) ** 2 - paper.base_radius ** 2, 0.0))


def _spread(low, high, n):
    """`n` values from `low` to `high`; a range symmetric about 0 (the
    paper's alpha1, alpha2) as `high` times ``linspace(-1, 1, n)``."""
    return high * np.linspace(-1.0, 1.0, n) if low == -high else np.linspace(low, high, n)


def _scanned_ranges(robot, axes, pending, half_angle, limits):
    """Default ranges of the coordinates `pending` (`axes`: the others',
    None for the pending), by the scan of :func:`grid_axes`."""
    size = robot.model.characteristic_length
    revolute = {j: robot.joint_types[j] == "revolute" for j in pending}
    half = {j: half_angle if revolute[j] else 2.0 * size for j in pending}
    while True:
        scan = [np.linspace(axis[0], axis[-1], PRESCAN_POINTS) if axis is not None and len(axis) > 1 else axis
                for axis in axes]
        for j in pending:
            scan[j] = robot.home[j] + np.linspace(-half[j], half[j], PRESCAN_POINTS)
        reachable = workspace_map(robot, *scan, statics=False, **limits).reachable
        if not reachable.any():
            return {j: (scan[j][0], scan[j][-1]) for j in pending}
        ranges, wider = {}, False
        for j in pending:
            along = np.flatnonzero(reachable.any(axis=tuple(a for a in range(len(scan)) if a != j)))
            if not revolute[j] and (along[0] == 0 or along[-1] == PRESCAN_POINTS - 1) and half[j] < 64.0 * size:
                half[j] *= 2.0
                wider = True
            step = scan[j][1] - scan[j][0]
            low, high = scan[j][along[0]] - 2.0 * step, scan[j][along[-1]] + 2.0 * step
            if revolute[j]:
                low = max(math.radians(math.floor(math.degrees(low))), scan[j][0])
                high = min(math.radians(math.ceil(math.degrees(high))), scan[j][-1])
            else:
                low, high = math.floor(1e3 * low) / 1e3, math.ceil(1e3 * high) / 1e3
            ranges[j] = (low, high)
        if not wider:
            return ranges


def default_slices(grid) -> list:
    """Four values of `grid`'s slice coordinate to draw slices at: evenly
    inside its reachable range (:attr:`WorkspaceMap.slice_range`; none
    reachable: the grid's), to the centimetre or the degree (m, rad)."""
    cut = grid.slice_axis
    low, high = grid.slice_range
    if math.isnan(low):
        low, high = grid.axes[cut][0], grid.axes[cut][-1]
    values = np.linspace(low, high, 6)[1:-1]
    if grid.joint_types[cut] == "revolute":
        return [math.radians(round(math.degrees(v))) for v in values]
    return [round(v, 2) for v in values]


def slice_maps(robot, grid, values, points=181, **limits) -> list:
    """Maps of single slices of `grid`: one at each of `values` of its slice
    coordinate, over the ranges of its :attr:`~WorkspaceMap.plane` with
    `points` values each, the other coordinates as in `grid` (with statics).

    Parameters
    ----------
    robot : Robot
        The robot `grid` maps.
    grid : WorkspaceMap
    values : sequence of float
        Values of the slice coordinate (m, rad).
    points : int, optional
        Values along each plane coordinate.
    **limits : float or None
        The limits of :func:`workspace_map`.

    Returns
    -------
    list of WorkspaceMap
    """
    fine = {j: _spread(grid.axes[j][0], grid.axes[j][-1], points) for j in grid.plane}
    name = grid.coordinates[grid.slice_axis]
    return [workspace_map(robot, *_along_slice(grid, v, fine), slice_along=name, **limits) for v in values]


def line_at_home(robot, grid, **limits):
    """The map along `grid`'s slice coordinate, 20 times finer, with its
    :attr:`~WorkspaceMap.plane` coordinates at home and without statics
    (the paper's robot: the level platform), for the slice coordinate's
    reachable range there.

    Parameters
    ----------
    robot : Robot
        The robot `grid` maps.
    grid : WorkspaceMap
    **limits : float or None
        The limits of :func:`workspace_map`.

    Returns
    -------
    WorkspaceMap
    """
    axis = grid.axes[grid.slice_axis]
    at_home = {j: np.array([robot.home[j]]) for j in grid.plane}
    line = np.linspace(axis[0], axis[-1], 20 * len(axis))
    return workspace_map(robot, *_along_slice(grid, line, at_home), statics=False, **limits)


def _along_slice(grid, values, plane):
    """`grid`'s axes with the slice coordinate at `values` and the plane
    coordinates' axes from `plane` ({index: axis})."""
    axes = list(grid.axes)
    axes[grid.slice_axis] = np.atleast_1d(values)
    for j, axis in plane.items():
        axes[j] = axis
    return axes
