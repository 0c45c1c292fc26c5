"""Poses to measure for calibration: the ones that determine the geometric
parameters best.

The index maximised is D-optimality, ``det(A^T A)`` of the
noise-weighted Jacobian ``A`` of the residuals in the identifiable
parameters, the poses eliminated (:meth:`Residuals.eliminated`): the
inverse of the squared volume of the parameters' confidence ellipsoid,
Borm and Menq's (1991) first observability index to the power ``2 p``.
It is the index to choose here because the parameters mix metres and
radians: a determinant changes only by a constant factor when a
parameter's unit does, so the poses it picks do not depend on units,
where the smallest singular value (Borm and Menq's O3) or the condition
number would. The poses are picked from random candidates within the
limits, greedily and then by Fedorov's exchange (each pose swapped for the
candidate that raises the determinant most, until none does).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParadynError, PoseError
from ..identify.bounds import TILT_MAX, excess, sample_bounds
from .calibration import redundant, synthetic_measurements
from .fit import Noise, Residuals, identifiable
from .geometry import Geometry

RIDGE = 1e-9
"""Of the information's mean diagonal, added while fewer poses than parameters are picked."""


@dataclass(frozen=True)
class CalibrationPoses:
    """Poses designed for calibration.

    Attributes
    ----------
    geometry : Geometry
        The parameters.
    q : ndarray, shape (N, k)
        The poses.
    strokes : ndarray, shape (N, n)
        The nominal robot's strokes there (m): what to command.
    names, units : tuple of str
        The parameters they determine, and their units.
    sigma : ndarray, shape (p,)
        Each one's standard deviation expected from the poses' measurements
        with the noise given.
    index : float
        Borm and Menq's O1: the geometric mean of the weighted Jacobian's
        singular values over the square root of the number of poses.
    """

    geometry: Geometry
    q: np.ndarray
    strokes: np.ndarray
    names: tuple[str, ...]
    units: tuple[str, ...]
    sigma: np.ndarray
    index: float


def candidate_poses(robot, count, *, limits=None, condition_max=10.0, tilt_max=TILT_MAX, seed=0):
    """`count` random poses that keep `limits`, a singularity measure below
    `condition_max` and the Hooke joints' and platform's tilt below
    `tilt_max`: revolute coordinates within ``2 tilt_max`` of home, prismatic
    ones within the robot's characteristic length."""
    rng = np.random.default_rng(seed)
    k = len(robot.coordinates)
    revolute = np.array(robot.joint_types) == "revolute"
    span = np.where(revolute, 2.0 * tilt_max, robot.model.characteristic_length)
    bounds = sample_bounds(limits, condition_max, tilt_max)
    kept = []
    for _ in range(50):
        q = robot.home + span * rng.uniform(-1.0, 1.0, (4 * count, k))
        kept.append(q[_within(robot, q, bounds)])
        if sum(len(block) for block in kept) >= count:
            return np.vstack(kept)[:count]
        span = 0.7 * span  # most of the box is out of reach: look nearer home
    raise ParadynError(f"fewer than {count} poses found that keep the limits, a singularity measure below "
                       f"{condition_max:g} and tilts below {tilt_max:g} rad: widen them")


def _within(robot, q, bounds):
    """Which poses `q` keep `bounds` (a mask)."""
    try:
        out = robot.evaluate(q, np.zeros_like(q), np.zeros_like(q), outputs=tuple(bounds), check=False)
    except PoseError:  # a pose some leg cannot reach: the others one by one
        if len(q) == 1:
            return np.zeros(1, dtype=bool)
        return np.concatenate([_within(robot, q[i:i + 1], bounds) for i in range(len(q))])
    return sum(value.reshape(len(q), -1).sum(axis=1) for value in excess(out, bounds).values()) == 0.0


def calibration_poses(robot, count, *, measured="pose", target=None, noise=Noise(), limits=None, condition_max=10.0,
                      tilt_max=TILT_MAX, candidates=2000, seed=0) -> CalibrationPoses:
    """`count` poses that determine the geometry of `robot` best (module docstring).

    Parameters
    ----------
    robot : Robot
    count : int
        Poses to pick; at least enough for the identifiable parameters.
    measured : {"pose", "target"}
        What will be measured with the strokes: the pose in the coordinates,
        or a target's position.
    target : array_like, shape (3,), optional
        The target's nominal position on the platform (``measured="target"``).
    noise : Noise
        The measurements' standard deviations.
    limits, condition_max, tilt_max
        What every pose keeps (:func:`candidate_poses`).
    candidates : int
        Random poses to pick from.
    seed : int

    Raises
    ------
    ParadynError
        When too few poses keep the bounds, or `count` poses cannot
        determine the parameters.
    """
    by_target = measured == "target"
    geometry = Geometry(robot, (np.zeros(3) if target is None else target) if by_target else None)
    q = candidate_poses(robot, max(candidates, count), limits=limits, condition_max=condition_max,
                        tilt_max=tilt_max, seed=seed)
    free = ~redundant(geometry, not by_target)
    measurements = synthetic_measurements(geometry, q, not by_target)
    residuals = Residuals(geometry, measurements, noise, free)
    matrix, _ = residuals.eliminated(residuals.join(geometry.nominal, q), free)
    rows = residuals.sample_rows()
    blocks = matrix[rows]  # (candidates, rows of a pose, p)
    equations = rows.shape[1] - len(robot.coordinates)
    if count * equations < free.sum():
        raise ParadynError(f"{count} poses give {count * equations} equations beyond their own coordinates, fewer "
                           f"than the {int(free.sum())} parameters to calibrate: ask for at least "
                           f"{int(np.ceil(free.sum() / equations))}")
    chosen = _d_optimal(blocks, count)
    picked = Residuals(geometry, measurements.subset(chosen), noise, free)
    if not np.array_equal(identifiable(picked, picked.join(geometry.nominal, q[chosen]), free), free):
        raise ParadynError(f"no {count} poses found that determine all {int(free.sum())} parameters: ask for more")
    information = np.einsum("irp,irq->pq", blocks[chosen], blocks[chosen])
    singular = np.linalg.svd(matrix[rows[chosen].ravel()], compute_uv=False)
    sigma = np.sqrt(np.diag(np.linalg.inv(information)))
    index = float(np.exp(np.mean(np.log(singular))) / np.sqrt(count))
    return CalibrationPoses(geometry, q[chosen], measurements.strokes[chosen],
                            tuple(name for name, f in zip(geometry.names, free) if f),
                            tuple(unit for unit, f in zip(geometry.units, free) if f), sigma, index)


def _d_optimal(blocks, count):
    """Indices of `count` candidates whose blocks' information has the
    largest determinant: greedy, then exchanges until none raises it."""
    information = np.einsum("irp,irq->ipq", blocks, blocks)
    p = blocks.shape[2]
    ridge = RIDGE * np.trace(information.sum(axis=0)) / p * np.eye(p)

    def gains(total):
        """log det(total + each candidate's) - log det(total), by the determinant lemma."""
        inverse = np.linalg.inv(total)
        small = np.eye(blocks.shape[1]) + (blocks @ inverse) @ blocks.transpose(0, 2, 1)
        return np.linalg.slogdet(small)[1]

    chosen = []
    total = ridge.copy()
    for _ in range(count):
        gain = gains(total)
        gain[chosen] = -np.inf
        best = int(np.argmax(gain))
        chosen.append(best)
        total += information[best]
    for _ in range(10):
        swapped = False
        for slot in range(count):
            without = total - information[chosen[slot]]
            gain = gains(without)
            gain[[c for s, c in enumerate(chosen) if s != slot]] = -np.inf
            best = int(np.argmax(gain))
            if best != chosen[slot] and gain[best] > gain[chosen[slot]] + 1e-9:
                chosen[slot] = best
                total = without + information[best]
                swapped = True
        if not swapped:
            break
    return np.array(chosen)
