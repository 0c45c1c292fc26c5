"""From measured poses to the robot as built: :func:`calibrate`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParadynError, PoseError
from ..robot import Robot
from .fit import Noise, Residuals, identifiable, start_poses
from .geometry import Geometry
from .measurements import PoseMeasurements

DEVIATION = 0.01
"""m: a measured stroke further than this from the nominal robot's at the
measured pose is not a calibration error but a wrong row or column."""

ROBUST_SCALE = 3.0
"""With a robust loss, residuals beyond this many standard deviations are outliers."""


@dataclass(frozen=True)
class Calibration:
    """A robot's geometry calibrated from measured poses.

    Attributes
    ----------
    geometry : Geometry
        The parameters (``geometry.names``, ``.units``, ``.nominal``).
    values : ndarray, shape (p,)
        The calibrated values; the held ones at their nominal values.
    sigma : ndarray, shape (p,)
        Their standard deviations from the measurement noise (NaN: held).
    identified : ndarray of bool, shape (p,)
        Which parameters the measurements determine; the others are
        redundant with the choice of frames or with the identified ones.
    robot : Robot
        The calibrated robot.
    q : ndarray, shape (N, k)
        The poses found.
    before, after : tuple of ndarray or None
        The residuals, measured less modelled (strokes (N, n) m,
        coordinates (N, k) m or rad, targets (N, 3) m; None for what was
        not measured): of the config's robot at the measured poses (with
        a target alone, at the poses that fit the measurements best), and
        of the calibrated robot at the poses found.
    chi2 : float
        The calibrated fit's sum of squared weighted residuals per degree of
        freedom: about 1 when the noise given is the measurements'.
    """

    geometry: Geometry
    values: np.ndarray
    sigma: np.ndarray
    identified: np.ndarray
    robot: Robot
    q: np.ndarray
    before: tuple
    after: tuple
    chi2: float

    @property
    def rms_stroke(self) -> tuple[float, float]:
        """The RMS stroke residual (m), nominal and calibrated."""
        return tuple(float(np.sqrt(np.mean(r[0] ** 2))) for r in (self.before, self.after))


def synthetic_measurements(geometry, q, coordinates=True) -> PoseMeasurements:
    """The nominal robot's exact measurements at poses `q`: the strokes, the
    coordinates (if `coordinates`) and the target (if `geometry` has one)."""
    empty = PoseMeasurements(np.zeros((len(q), len(geometry.robot.legs))), None, None, ("",) * len(q))
    residuals = Residuals(geometry, empty, Noise(), np.zeros(len(geometry.names), bool))
    strokes, _, target, _ = residuals.kinematics(geometry.nominal, q)
    return PoseMeasurements(strokes, np.array(q) if coordinates else None, target if geometry.has_target else None,
                            tuple(f"pose {i}" for i in range(len(q))))


def redundant(geometry, coordinates=True, samples=60) -> np.ndarray:
    """The parameters that no poses determine (a mask): at `samples` random
    regular poses near home, measured with the coordinates (if
    `coordinates`) and the target (if `geometry` has one)."""
    from ..identify.base import state_samples

    q = state_samples(geometry.robot, samples, seed=1, spread=2.0)[0]
    synthetic = synthetic_measurements(geometry, q, coordinates)
    residuals = Residuals(geometry, synthetic, Noise(), np.ones(len(geometry.names), dtype=bool))
    return ~identifiable(residuals, residuals.join(geometry.nominal, q))


def _check_fit(robot, measurements, strokes):
    """Refuse a row whose measured strokes the config's robot misses, at the
    measured pose (or the pose that fits the measurements best), by more
    than a geometric error explains; `strokes`: those residuals."""
    where = "at the measured pose" if measurements.q is not None else "at the pose that fits the measurements best"
    deviation = np.where(np.isfinite(strokes), np.abs(strokes), np.inf)
    bad = np.flatnonzero(~np.all(deviation <= DEVIATION, axis=1))
    if not bad.size:
        return
    i = int(bad[0])
    leg = int(np.argmax(deviation[i]))
    if not np.isfinite(strokes[i, leg]):
        raise PoseError(f"{measurements.rows[i]}: the config's robot cannot be assembled {where} "
                        f"(leg {robot.legs[leg]})")
    raise PoseError(f"{measurements.rows[i]}: stroke_{robot.legs[leg]} = {measurements.strokes[i, leg]:.6g} m is "
                    f"{deviation[i, leg] * 1e3:.4g} mm from the config's {where}, more than the "
                    f"{DEVIATION * 1e3:g} mm a geometric error explains")


def _solve(residuals, x0, loss):
    import scipy.optimize

    method = "lm" if loss == "linear" else "trf"
    scale = {} if loss == "linear" else {"f_scale": ROBUST_SCALE}
    solution = scipy.optimize.least_squares(residuals, x0, jac=residuals.jacobian, method=method, loss=loss,
                                            x_scale="jac", xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=200,
                                            **scale)
    return solution.x


def _raw(residuals, x):
    """The residual blocks of `x` in the measurements' units."""
    values, q = residuals.split(x)
    strokes, coordinates, targets = residuals.blocks(values, q)
    noise = residuals.noise
    return (strokes * noise.stroke, None if coordinates is None else coordinates * residuals.q_sigma,
            None if targets is None else targets * noise.position)


def calibrate(robot: Robot, measurements: PoseMeasurements, noise: Noise = Noise(), target=None,
              loss="linear") -> Calibration:
    """The geometry of `robot` as built, from measured poses.

    Parameters
    ----------
    robot : Robot
        The nominal robot (its config).
    measurements : PoseMeasurements
        Strokes and measured poses (:func:`read_pose_measurements`).
    noise : Noise, optional
        The measurements' standard deviations: the residuals' weights and
        the parameters' standard deviations.
    target : array_like, shape (3,), optional
        The target's nominal position on the platform (from ``G``,
        platform axes), with measured targets; default ``G``.
    loss : {"linear", "soft_l1", "huber", "cauchy", "arctan"}
        scipy's least-squares loss: "linear" is Levenberg-Marquardt on the
        squared residuals; the others weigh residuals beyond 3 standard
        deviations less (outliers), by scipy's trust-region method.

    Raises
    ------
    PoseError
        A row whose strokes the nominal robot cannot take at its measured
        pose (or, with targets alone, near home).
    ParadynError
        Fewer equations than identifiable parameters, or measured poses that
        leave some of them undetermined, naming them.
    """
    has_target = measurements.targets is not None
    geometry = Geometry(robot, (np.zeros(3) if target is None else target) if has_target else None)
    q0 = start_poses(geometry, measurements)
    free = ~redundant(geometry, measurements.q is not None)
    residuals = Residuals(geometry, measurements, noise, free)
    equations = residuals(residuals.join(geometry.nominal, q0)).size - q0.size
    if equations < free.sum():
        raise ParadynError(f"{len(measurements)} measured poses give {equations} equations beyond their own "
                           f"coordinates, fewer than the {int(free.sum())} parameters to calibrate: measure at "
                           f"least {int(np.ceil(free.sum() * len(measurements) / max(equations, 1)))} poses")
    alone = Residuals(geometry, measurements, noise, np.zeros_like(free))  # the config's geometry
    if measurements.q is None:  # no pose measured: the config's that fit the measurements best
        q0 = alone.split(_solve(alone, q0.ravel(), loss))[1]
    before = _raw(alone, q0.ravel())
    _check_fit(robot, measurements, before[0])
    x0 = residuals.join(geometry.nominal, q0)
    determined = identifiable(residuals, x0, free)
    if not np.array_equal(determined, free):
        missing = [name for name, f, d in zip(geometry.names, free, determined) if f and not d]
        raise ParadynError(f"the measured poses leave {len(missing)} parameter(s) undetermined ({', '.join(missing)}): "
                           "measure poses spread over the workspace (paradyn calibration-poses)")
    x = _solve(residuals, x0, loss)
    values, q = residuals.split(x)
    jacobian = residuals.jacobian(x)
    covariance = np.linalg.pinv(jacobian.T @ jacobian)
    sigma = np.full(len(values), np.nan)
    sigma[free] = np.sqrt(np.diag(covariance)[:free.sum()])
    weighted = residuals(x)
    chi2 = float(weighted @ weighted / max(weighted.size - x.size, 1))
    return Calibration(geometry, values, sigma, free, geometry.robot_at(values), q, before, _raw(residuals, x), chi2)
