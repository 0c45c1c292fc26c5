"""The base parameters: the combinations of the inertial and friction
parameters that the actuator forces determine (Gautier 1990).

``force = Y @ pi`` for every motion, but some columns of ``Y`` are zero for
every motion (a mass on a fixed point) and others are combinations of the
rest (a piston's mass moves with the platform's). QR with column pivoting of
``Y`` stacked over random states of the workspace, ``Y P = Q R``, gives the
rank ``r``: the first ``r`` pivoted columns are independent, the others
``Y_d = Y_b beta``, and ``force = Y_b pi_b`` with ``pi_b = pi_i + beta pi_d``.
Columns are scaled to unit norm first, so that the rank does not depend on
the parameters' units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..errors import ParadynError

RANK_TOLERANCE = 1e-9
"""A pivoted column whose ``|R_ii|`` is below this fraction of ``|R_00|`` is a
combination of the ones before it (columns scaled to unit norm)."""

ZERO_COLUMN = 1e-10
"""A column whose norm is below this fraction of the largest is zero: no
motion identifies its parameter."""


@dataclass(frozen=True)
class BaseParameters:
    """The identifiable combinations of a robot's parameters.

    Attributes
    ----------
    names : tuple of str
        The standard parameters (:attr:`paradyn.Robot.inertial_parameters`), p.
    independent : ndarray of int, shape (r,)
        The standard parameter each base parameter is built on: ``Y_b =
        Y[..., independent]``.
    combination : ndarray, shape (r, p)
        ``pi_b = combination @ pi``; row b is 1 at ``independent[b]``.
    unidentifiable : tuple of str
        The parameters no motion identifies (their columns of ``Y`` are zero).
    """

    names: tuple[str, ...]
    independent: np.ndarray
    combination: np.ndarray
    unidentifiable: tuple[str, ...]

    @property
    def count(self) -> int:
        """r, the number of base parameters."""
        return len(self.independent)

    def describe(self, b: int, digits: int = 6) -> str:
        """Base parameter `b` as its combination: ``"leg.A.piston.m + 0.5 platform.m"``."""
        row = self.combination[b]
        terms = [self.names[self.independent[b]]]
        for j in np.flatnonzero(row):
            if j == self.independent[b]:
                continue
            coefficient = row[j]
            sign = "-" if coefficient < 0 else "+"
            terms.append(f"{sign} {abs(coefficient):.{digits}g} {self.names[j]}")
        return " ".join(terms)

    @property
    def descriptions(self) -> tuple[str, ...]:
        """Every base parameter as its combination, in order."""
        return tuple(self.describe(b) for b in range(self.count))

    def regressor(self, y: np.ndarray) -> np.ndarray:
        """``Y_b`` of a regressor ``Y`` (..., p): ``Y @ pi = Y_b @ pi_b``."""
        return y[..., self.independent]


def typical_sizes(robot):
    """A typical size of each standard parameter (:attr:`paradyn.Robot.inertial_parameters`'s
    order): from the robot's mass M (its bodies', at least 1 kg) and size
    L (``characteristic_length``), M for a mass, M L for a first moment,
    M L^2 for an inertia, M g for a Coulomb force and M g per L/s for a
    viscous coefficient. What scales the regressor's columns into forces
    comparable with each other."""
    names, values = robot.inertial_parameters
    mass = max(float(sum(v for name, v in zip(names, values) if name.endswith(".m"))), 1.0)
    length = robot.model.characteristic_length
    force = mass * max(abs(robot.model.gravity), 1.0)
    sizes = {"m": mass, "mx": mass * length, "my": mass * length, "mz": mass * length, "mc": mass * length,
             "viscous": force / length, "coulomb": force}
    return np.array([sizes.get(name.rpartition(".")[2], mass * length * length) for name in names])


def state_samples(robot, count=300, seed=0, spread=1.0):
    """`count` random states ``(q, qd, qdd)`` near home that the robot takes
    regularly (singularity measure below 100): revolute coordinates within
    ``0.15 spread`` rad of home, prismatic ones within ``0.05 spread`` of the
    robot's size; rates and accelerations of 3 and 10 times that per second.
    """
    rng = np.random.default_rng(seed)
    k = len(robot.coordinates)
    revolute = np.array(robot.joint_types) == "revolute"
    span = spread * np.where(revolute, 0.15, 0.05 * robot.model.characteristic_length)
    states, attempts = [], 0
    while len(states) < count:
        attempts += 1
        if attempts > 20 * count:
            raise ParadynError(f"fewer than {count} regular poses found near home: the robot moves too little there")
        q = robot.home + span * rng.uniform(-1.0, 1.0, k)
        qd, qdd = 3.0 * span * rng.uniform(-1.0, 1.0, k), 10.0 * span * rng.uniform(-1.0, 1.0, k)
        try:
            sample = robot.evaluate_one(q, qd, qdd, check=False)
        except ParadynError:
            continue
        if max(float(sample["jacobian_cond"]), float(np.max(sample["leg_cond"]))) < 100.0:
            states.append((q, qd, qdd))
    return tuple(np.array(column) for column in zip(*states))


def base_parameters(robot, states=None) -> BaseParameters:
    """The base parameters of `robot`, from its regressor over `states`
    ``(q, qd, qdd)`` (default :func:`state_samples`)."""
    q, qd, qdd = state_samples(robot) if states is None else states
    names = robot.inertial_parameters.names
    y = robot.regressor(q, qd, qdd).reshape(-1, len(names))
    norms = np.linalg.norm(y, axis=0)
    moving = np.flatnonzero(norms > ZERO_COLUMN * norms.max())
    scaled = y[:, moving] / norms[moving]
    _, r, pivots = scipy.linalg.qr(scaled, mode="economic", pivoting=True)
    diagonal = np.abs(np.diag(r))
    rank = int(np.sum(diagonal > RANK_TOLERANCE * diagonal[0]))
    # Y_d = Y_b beta in the scaled columns, then in the parameters' units.
    beta = scipy.linalg.solve_triangular(r[:rank, :rank], r[:rank, rank:])
    beta[np.abs(beta) < RANK_TOLERANCE] = 0.0  # round-off, not a share
    kept, dependent = moving[pivots[:rank]], moving[pivots[rank:]]
    beta = beta / norms[kept][:, None] * norms[dependent][None, :]
    order = np.argsort(kept)  # the base parameters in the standard ones' order
    combination = np.zeros((rank, len(names)))
    combination[np.arange(rank), kept] = 1.0
    combination[:, dependent] = beta
    unidentifiable = tuple(names[j] for j in range(len(names)) if j not in set(moving))
    return BaseParameters(tuple(names), kept[order], combination[order], unidentifiable)
