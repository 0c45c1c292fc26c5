"""Identification: the base parameters by weighted least squares, and a
physically consistent robot that has them.

1. ``Y_b pi_b = f`` over every sample and leg, by least squares; then each
   leg's rows weighted by the inverse of its residual's standard deviation
   (its noise) and solved again (Gautier and Poignet 2001). The standard
   deviations of ``pi_b`` are those of the weighted problem,
   ``sqrt(diag((A^T A)^-1))`` times the weighted residual's.
2. The standard parameters: the physically consistent set whose base
   parameters are those found (within their standard deviations) and which
   is otherwise closest to the config's. "Within" is measured by the
   weighted force residual the difference costs, ``|R (pi_b - pi_b^LS)|``
   with ``R`` the triangular factor of the weighted regressor (the
   parameters' information, correlations included): base parameters are
   strongly correlated, and their standard deviations one by one would let
   a well-determined combination drift. Each rigid body's pseudo-inertia
   ``J = [[tr(I)/2 1 - I, m c], [m c^T, m]]`` is positive semi-definite
   exactly when the body is a real one (masses non-negative, inertias with
   the triangle inequality; Wensing, Kim and Slotine 2017); an axisymmetric
   body's is ``diag(I_a/2, I_a/2)`` and ``[[I_t - I_a/2, m c], [m c, m]]``;
   friction is not negative. Two convex problems with linear matrix
   inequalities: the least misfit a consistent robot reaches (plus a
   thousandth of the distance from the config's values, each parameter
   over a typical size, which settles what the data leave free), then the
   consistent robot nearest the config's whose misfit is at most one more
   (one standard deviation along any combination; and a millionth of the
   misfit, the solver's resolution, where no robot comes near the data): where the forces do not
   tell the platform's mass from its slider's, the config's split is kept.
   Both are solved exactly by cvxpy's interior-point solver (Clarabel): it
   finds the global optimum, where a Cholesky parametrisation of each ``J`` with a local
   least-squares solver makes the problem non-convex and, the unidentified
   directions weighted by the prior alone, ill-conditioned (thousands of
   iterations on a Gough-Stewart platform). Each body found is then moved
   :data:`INSIDE` its bound, where the model's checks accept it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import MotionError, ParadynError
from .base import BaseParameters, base_parameters, typical_sizes

PRIOR_WEIGHT = 1e-3
"""The weight of the distance from the config's values against the base
parameters' misfit in the first fit: it only settles what no data do."""
MISFIT_ALLOWANCE = 1.0
"""The second fit's room above the first's misfit (in squared standard
deviations): one, a standard deviation along any one combination."""
MISFIT_RESOLUTION = 1e-6
"""Of the first fit's misfit, added to that room: where no robot comes near
the data (a misfit of millions), one is below what the interior-point
solver resolves in it."""
INSIDE = 1e-9
"""Of its trace, added to each pseudo-inertia's diagonal once found: a body on
the bound of consistency (a flat one, a massless one) is moved just inside,
so that the model's checks (with their round-off tolerance) accept it."""
IDENTIFIABLE = 1e-8
"""A base parameter whose column of the regressor, times its typical size,
has a QR diagonal below this fraction of the largest is not identified by the run."""


@dataclass(frozen=True)
class Identification:
    """What a run identified.

    Attributes
    ----------
    base : BaseParameters
    base_values, base_sigma : ndarray, shape (r,)
        The base parameters found, and their standard deviations.
    base_config : ndarray, shape (r,)
        The config's values of them.
    standard_config, standard : ndarray, shape (p,)
        The config's standard parameters, and the physically consistent set found.
    leg_noise : ndarray, shape (n,)
        Each leg's residual standard deviation (N), the weights.
    t : ndarray, shape (N,)
        The samples used (s).
    force, predicted_config, predicted : ndarray, shape (N, n)
        The measured forces there (filtered), and those of the config and of
        the identified parameters (through the same filter).
    """

    base: BaseParameters
    base_values: np.ndarray
    base_sigma: np.ndarray
    base_config: np.ndarray
    standard_config: np.ndarray
    standard: np.ndarray
    leg_noise: np.ndarray
    t: np.ndarray
    force: np.ndarray
    predicted_config: np.ndarray
    predicted: np.ndarray

    @property
    def rms_config(self) -> float:
        """RMS of the config's force residual over every sample and leg (N)."""
        return float(np.sqrt(np.mean((self.force - self.predicted_config) ** 2)))

    @property
    def rms(self) -> float:
        """RMS of the identified model's force residual (N)."""
        return float(np.sqrt(np.mean((self.force - self.predicted) ** 2)))


def identify(robot, measurements, base=None) -> Identification:
    """The parameters of `robot`'s dynamics that explain `measurements`
    (:class:`~paradyn.identify.Measurements`), module docstring.

    Raises
    ------
    MotionError
        When the run leaves base parameters unidentifiable (naming them).
    PoseError, SingularityError
        For a sample the robot cannot take.
    """
    base = base_parameters(robot) if base is None else base
    m = measurements
    y = m.smooth(robot.regressor(m.q, m.qd, m.qdd))[m.kept]
    force = m.force[m.kept]
    samples, legs = force.shape
    yb = base.regressor(y)  # (N, n, r)
    _require_identifiable(base, yb.reshape(-1, base.count) * typical_sizes(robot)[base.independent])
    values, residual = _least_squares(yb.reshape(-1, base.count), force.reshape(-1))
    noise = np.sqrt(np.mean(residual.reshape(samples, legs) ** 2, axis=0))
    noise = np.maximum(noise, 1e-12 * max(float(np.abs(force).max()), 1e-300))
    weighted = (yb / noise[None, :, None]).reshape(-1, base.count)
    values, residual = _least_squares(weighted, (force / noise).reshape(-1))
    dof = max(weighted.shape[0] - base.count, 1)
    scale = np.sqrt(residual @ residual / dof)
    information = np.linalg.qr(weighted, mode="r") / scale  # |information @ d| = the misfit of d in sigmas
    covariance = np.linalg.pinv(weighted.T @ weighted)
    sigma = scale * np.sqrt(np.clip(np.diag(covariance), 0.0, None))
    config = robot.inertial_parameters.values
    standard = consistent_parameters(robot, base, values, information, config)
    return Identification(base, values, sigma, base.combination @ config, np.array(config), standard, noise,
                          m.t[m.kept], force, y @ config, y @ standard)


def _least_squares(a, b):
    solution = np.linalg.lstsq(a, b, rcond=None)[0]
    return solution, b - a @ solution


def _require_identifiable(base, scaled):
    """Refuse a run whose base regressor, each column times its parameter's
    typical size (what it can add to the forces), has a pivoted QR diagonal
    below IDENTIFIABLE of the largest: a column the run leaves at round-off
    (unit norms would blow round-off up into a column of its own)."""
    import scipy.linalg

    if not np.abs(scaled).max() > 0.0:
        raise MotionError("the run does not move the robot: no parameter is identified")
    _, r, pivots = scipy.linalg.qr(scaled, mode="economic", pivoting=True)
    diagonal = np.abs(np.diag(r))
    lost = sorted(pivots[diagonal <= IDENTIFIABLE * diagonal[0]])
    if lost:
        names = "; ".join(base.describe(b) for b in lost)
        raise MotionError(f"the run leaves {len(lost)} base parameter(s) unidentifiable: {names} "
                          "(excite the robot more: paradyn excite)")


# Each kind of group's pseudo-inertia blocks, linear in its parameters
# (module docstring): (J of a rigid body; the two blocks of an axisymmetric
# one; the mass of a point).

def _rigid_pseudo_inertia(values):
    mass, h = values[0], values[1:4]
    xx, xy, xz, yy, yz, zz = values[4:]
    trace = (xx + yy + zz) / 2
    return [[[trace - xx, -xy, -xz, h[0]], [-xy, trace - yy, -yz, h[1]], [-xz, -yz, trace - zz, h[2]],
             [h[0], h[1], h[2], mass]]]


def _axial_pseudo_inertia(values):
    mass, moment, transverse, axial = values
    return [[[axial / 2]], [[transverse - axial / 2, moment], [moment, mass]]]


_PSEUDO_INERTIA = {"rigid": _rigid_pseudo_inertia, "axial": _axial_pseudo_inertia,
                   "point_mass": lambda values: [[[values[0]]]],
                   "friction": lambda values: [[[values[0]]], [[values[1]]]]}


def _inside(kind, values):
    """The group's parameters with each block made positive semi-definite
    (its negative eigenvalues, round-off, set to zero) and :data:`INSIDE` of
    its trace added to its diagonal."""
    blocks = []
    for block in _PSEUDO_INERTIA[kind](values):
        w, v = np.linalg.eigh(np.array(block, dtype=float))
        w = np.maximum(w, 0.0)
        blocks.append((v * (w + INSIDE * w.sum())) @ v.T)
    if kind == "rigid":
        j = blocks[0]
        inertia = np.trace(j[:3, :3]) * np.eye(3) - j[:3, :3]
        return np.array([j[3, 3], *j[:3, 3], inertia[0, 0], inertia[0, 1], inertia[0, 2], inertia[1, 1],
                         inertia[1, 2], inertia[2, 2]])
    if kind == "axial":
        half, other = blocks[0][0, 0], blocks[1]
        return np.array([other[1, 1], other[0, 1], other[0, 0] + half, 2.0 * half])
    return np.array([block[0, 0] for block in blocks])


def cvxpy():
    """The cvxpy module, or a ParadynError saying how to install it."""
    try:
        import cvxpy as cp
    except ImportError:
        raise ParadynError('identification needs cvxpy: pip install "paradyn[identify]"') from None
    return cp


def _solve(cp, problem):
    """Solve a cvxpy problem with Clarabel, or raise a ParadynError."""
    try:
        problem.solve(solver=cp.CLARABEL)
    except cp.error.SolverError as error:
        raise ParadynError(f"the physically consistent fit failed: {error}") from None
    if problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE):
        raise ParadynError(f"the physically consistent fit failed: the solver ended {problem.status}")


def consistent_parameters(robot, base, values, information, config):
    """The physically consistent standard parameters nearest the config's
    whose base parameters are `values`, misfits measured by `information`
    (r, r) (module docstring).

    Raises
    ------
    ParadynError
        When cvxpy is not installed, or its solver fails.
    """
    cp = cvxpy()
    scale = typical_sizes(robot)
    x = cp.Variable(len(config))  # the parameters over their scales
    pi = cp.multiply(scale, x)
    constraints = []
    for _, kind, first, count in robot.model.inertial_groups:
        own = [pi[first + i] for i in range(count)]
        for block in _PSEUDO_INERTIA[kind](own):
            if len(block) == 1:
                constraints.append(block[0][0] >= 0)
            else:
                constraints.append(cp.bmat(block) >> 0)
    misfit = cp.sum_squares(information @ base.combination @ pi - information @ values)
    distance = cp.sum_squares(x - config / scale)
    # First the best misfit a consistent robot reaches, then the consistent
    # robot nearest the config's within one more of it (module docstring).
    _solve(cp, cp.Problem(cp.Minimize(misfit + PRIOR_WEIGHT**2 * distance), constraints))
    if x.value is None:
        raise ParadynError("the physically consistent fit failed: the solver found no point")
    best, first_fit = float(misfit.value), x.value.copy()
    allowance = MISFIT_ALLOWANCE + MISFIT_RESOLUTION * best
    try:
        _solve(cp, cp.Problem(cp.Minimize(distance), [*constraints, misfit <= best + allowance]))
        found = scale * x.value
    except ParadynError:  # a feasible set too thin for the solver to resolve: the first fit stands
        found = scale * first_fit
    for _, kind, first, count in robot.model.inertial_groups:
        found[first:first + count] = _inside(kind, found[first:first + count])
    return found
