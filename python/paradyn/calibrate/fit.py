"""Calibration by the implicit-loop method (Wampler, Hollerbach and Arai
1995): every measured pose gives the loop closures of its legs, the
measured strokes against the inverse kinematics at the pose, and the
measurement of the pose itself; the unknowns are the geometric parameters
and the true poses, found together by Levenberg-Marquardt on the residuals
weighted by the measurement noise. The poses' unknowns make it an
errors-in-variables fit: the pose measurement's noise is not taken for the
strokes'.

Which parameters the measurements determine comes from the Jacobian of
the residuals with the poses eliminated, by QR with column pivoting
(:func:`identifiable`); the others are redundant with the choice of frames
(or with each other) and held at their nominal values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError, ParadynError, PoseError
from ..forward import forward_kinematics
from .geometry import Geometry
from .measurements import PoseMeasurements

STEP = 1e-6
"""The central differences' step in the geometric parameters (m, rad)."""

RANK_TOLERANCE = 3e-8
"""A pivot of the column-scaled QR below this fraction of the first is a
redundant parameter. On the presets (measured by pose or by target) the
pivots of parameters that poses determine, however weakly, stay above 8e-7;
those of redundant ones, the central differences' noise, fall below 5e-9
(the Delta's, whose legs move with its translating plate: 4.4e-9) and
below 3e-10 for the others."""


@dataclass(frozen=True)
class Noise:
    """The measurements' standard deviations: strokes (m), positions (prismatic
    coordinates and targets, m), angles (revolute coordinates, rad)."""

    stroke: float = 1e-6
    position: float = 1e-5
    angle: float = 2e-5


class Residuals:
    """The weighted residuals of `measurements` and their Jacobian, in the
    unknowns ``x = (free geometric parameters, poses)``."""

    def __init__(self, geometry: Geometry, measurements: PoseMeasurements, noise: Noise, free):
        self.geometry, self.measurements, self.noise = geometry, measurements, noise
        self.free = np.asarray(free, dtype=bool)
        robot = geometry.robot
        self.k, self.n = len(robot.coordinates), len(robot.legs)
        revolute = np.array(robot.joint_types) == "revolute"
        self.q_sigma = np.where(revolute, noise.angle, noise.position)
        self._robots = {}

    def split(self, x):
        """``(geometric values, poses (N, k))`` of `x`."""
        values = np.array(self.geometry.nominal)
        values[self.free] = x[:self.free.sum()]
        return values, x[self.free.sum():].reshape(-1, self.k)

    def join(self, values, q):
        return np.concatenate([np.asarray(values)[self.free], np.asarray(q).ravel()])

    def _robot(self, values):
        key = np.asarray(values).tobytes()
        if key not in self._robots:
            if len(self._robots) > 8:
                self._robots.clear()
            try:
                self._robots[key] = self.geometry.robot_at(values)
            except ConfigError:
                self._robots[key] = None  # a trial step too far: no robot has that geometry
        return self._robots[key]

    def kinematics(self, values, q, qd=None):
        """The strokes, the Jacobian, the target's position and velocity at
        poses `q` (NaN for a geometry no robot has)."""
        robot = self._robot(values)
        nothing = (np.full((len(q), self.n), np.nan), np.full((len(q), self.n, self.k), np.nan),
                   np.full((len(q), 3), np.nan), np.full((len(q), 3), np.nan))
        if robot is None:
            return nothing
        zero = np.zeros_like(q)
        try:
            out = robot.evaluate(q, zero if qd is None else qd, zero, check=False,
                                 outputs=("stroke", "jacobian", "platform_position", "platform_rotation",
                                          "platform_velocity", "platform_omega"))
        except PoseError:  # a trial pose some leg cannot reach
            return nothing
        offset = np.einsum("nij,j->ni", out["platform_rotation"], self.geometry.target(values))
        target = out["platform_position"] + offset
        target_velocity = out["platform_velocity"] + np.cross(out["platform_omega"], offset)
        return out["stroke"], out["jacobian"], target, target_velocity

    def blocks(self, values, q):
        """The residual blocks at `values`, `q`: strokes (N, n), coordinates (N, k) or None, targets (N, 3) or None."""
        m = self.measurements
        strokes, _, target, _ = self.kinematics(values, q)
        return ((m.strokes - strokes) / self.noise.stroke,
                None if m.q is None else (m.q - q) / self.q_sigma,
                None if m.targets is None else (m.targets - target) / self.noise.position)

    def __call__(self, x):
        values, q = self.split(x)
        vector = np.concatenate([b.ravel() for b in self.blocks(values, q) if b is not None])
        return np.where(np.isfinite(vector), vector, 1e12)  # a trial step that a leg cannot take is refused

    def jacobian(self, x):
        """The Jacobian of the residuals in `x`'s unknowns, dense."""
        values, q = self.split(x)
        geometric, pose = self.parts(values, q, self.free)
        count, k = len(q), self.k
        poses = np.zeros((geometric.shape[0], count * k))
        rows = self.sample_rows()
        poses[rows[:, :, None], (np.arange(count)[:, None] * k + np.arange(k))[:, None, :]] = pose
        return np.hstack([geometric, poses])

    def parts(self, values, q, parameters):
        """The Jacobian's columns of the geometric `parameters` (a mask), all
        rows, by central differences; and each pose's own block, shape
        (N, rows of a pose, k), its rows :meth:`sample_rows`: the strokes'
        ``-J`` (the core's Jacobian), the coordinates' ``-1``, the target's
        ``-`` its velocity at a unit rate of each coordinate."""
        m, k = self.measurements, self.k
        _, jac, _, _ = self.kinematics(values, q)
        blocks = [-jac / self.noise.stroke]
        if m.q is not None:
            blocks.append(np.broadcast_to(-np.diag(1.0 / self.q_sigma), (len(q), k, k)))
        if m.targets is not None:
            velocity = np.empty((len(q), 3, k))
            for j in range(k):
                rate = np.zeros_like(q)
                rate[:, j] = 1.0
                velocity[:, :, j] = self.kinematics(values, q, rate)[3]
            blocks.append(-velocity / self.noise.position)
        chosen = np.flatnonzero(parameters)
        geometric = np.empty((len(q) * sum(b.shape[1] for b in blocks), chosen.size))
        for c, p in enumerate(chosen):
            columns = []
            for sign in (1.0, -1.0):
                shifted = np.array(values)
                shifted[p] += sign * STEP
                columns.append(np.concatenate([b.ravel() for b in self.blocks(shifted, q) if b is not None]))
            geometric[:, c] = (columns[0] - columns[1]) / (2.0 * STEP)
        return geometric, np.concatenate(blocks, axis=1)

    def sample_rows(self) -> np.ndarray:
        """(N, rows of one pose): each pose's rows of the residuals, which
        stack the strokes, then the coordinates, then the targets, pose by pose."""
        m, count = self.measurements, len(self.measurements)
        samples = np.arange(count)[:, None]
        rows, first = [samples * self.n + np.arange(self.n)], count * self.n
        for measured, width in ((m.q, self.k), (m.targets, 3)):
            if measured is not None:
                rows.append(first + samples * width + np.arange(width))
                first += count * width
        return np.hstack(rows)

    def eliminated(self, x, parameters):
        """The Jacobian in the geometric `parameters` (a mask) with the poses
        eliminated, each pose's rows projected off its own columns: what the
        poses cannot absorb; and the norms of its columns before."""
        values, q = self.split(x)
        geometric, pose = self.parts(values, q, parameters)
        rows = self.sample_rows()
        own = geometric[rows]  # (N, rows of a pose, p)
        out = np.empty_like(geometric)
        out[rows] = own - pose @ (np.linalg.pinv(pose) @ own)
        return out, np.linalg.norm(geometric, axis=0)


def identifiable(residuals: Residuals, x, candidates=None) -> np.ndarray:
    """Which of the geometric parameters `candidates` (a mask over
    ``geometry.names``; default all) the residuals determine: QR with column
    pivoting of the column-scaled Jacobian with the poses eliminated; of
    each redundant group, the parameters pivoted last are left out."""
    import scipy.linalg

    candidates = np.ones(len(residuals.geometry.names), bool) if candidates is None else np.asarray(candidates, bool)
    matrix, norms = residuals.eliminated(x, candidates)  # scaled by the norms before: a column the
    kept = norms > 0.0                                    # poses absorb is left with a small one
    scaled = matrix[:, kept] / norms[kept]
    _, r, order = scipy.linalg.qr(scaled, mode="economic", pivoting=True)
    pivots = np.abs(np.diag(r))
    rank = int(np.sum(pivots > RANK_TOLERANCE * pivots[0])) if pivots.size else 0
    mask = np.zeros_like(candidates)
    mask[np.flatnonzero(candidates)[np.flatnonzero(kept)[order[:rank]]]] = True
    return mask


CONTINUATION_STEPS = 10
"""Steps of the strokes from home to a measured pose's, for its forward kinematics."""


def start_poses(geometry: Geometry, measurements: PoseMeasurements):
    """The poses to start from: the measured coordinates, or else the
    nominal robot's forward kinematics of the measured strokes, continued
    from home along the straight line of the strokes; home where that fails
    (the config's geometry may hold no pose that takes the measured strokes
    exactly: the fit of the poses to the strokes and targets goes on from there)."""
    if measurements.q is not None:
        return np.array(measurements.q)
    robot = geometry.robot
    k = len(robot.coordinates)
    home = robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k))["stroke"]
    steps = np.linspace(0.0, 1.0, CONTINUATION_STEPS + 1)[1:, None]
    q = np.empty((len(measurements), k))
    for i, strokes in enumerate(measurements.strokes):
        try:
            q[i] = forward_kinematics(robot, home + steps * (strokes - home), robot.home, continuation=True).q[-1]
        except ParadynError:
            q[i] = robot.home
    return q
