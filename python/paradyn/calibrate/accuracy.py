"""What calibration buys: the pose error of forward kinematics on
validation poses, with the nominal and with the calibrated geometry."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParadynError, PoseError
from ..forward import forward_kinematics
from .calibration import Calibration
from .measurements import PoseMeasurements


@dataclass(frozen=True)
class Accuracy:
    """Forward kinematics against measured poses.

    Attributes
    ----------
    position : ndarray, shape (N, 2)
        The position error (m), nominal and calibrated: of ``G`` when the
        pose is measured in the coordinates, else of the target.
    orientation : ndarray, shape (N, 2), or None
        The platform's orientation error (rad), the angle of ``R_fk^T
        R_measured``; None when only a target is measured.
    """

    position: np.ndarray
    orientation: np.ndarray | None

    def summary(self) -> list[str]:
        """One line per kind of error: the largest and the RMS, the config's and the calibrated."""
        def line(what, values, unit, scale):
            return (f"{what}: config largest {values[:, 0].max() * scale:.4g} {unit}, RMS "
                    f"{np.sqrt(np.mean(values[:, 0] ** 2)) * scale:.4g} {unit}; calibrated largest "
                    f"{values[:, 1].max() * scale:.4g} {unit}, RMS {np.sqrt(np.mean(values[:, 1] ** 2)) * scale:.4g} {unit}")

        lines = [line("position error", self.position, "mm", 1e3)]
        if self.orientation is not None:
            lines.append(line("orientation error", self.orientation, "mrad", 1e3))
        return lines


def _pose(robot, q):
    out = robot.evaluate(q, np.zeros_like(q), np.zeros_like(q), outputs=("platform_position", "platform_rotation"),
                         check=False)
    return out["platform_position"], out["platform_rotation"]


def _solved(robot, strokes, q0, rows):
    q = np.empty_like(q0)
    for i, (s, start) in enumerate(zip(strokes, q0)):
        try:
            q[i] = forward_kinematics(robot, s, start).q
        except ParadynError as error:
            raise PoseError(f"{rows[i]}: forward kinematics: {error}") from None
    return q


def accuracy(calibration: Calibration, validation: PoseMeasurements) -> Accuracy:
    """The pose error of forward kinematics of the measured strokes of
    `validation`, Newton from the measured pose (with targets alone, from
    home), with the nominal and the calibrated robot.

    Raises
    ------
    PoseError
        Naming the row where Newton does not converge.
    ParadynError
        When `validation` measures the pose as the calibration's did not.
    """
    geometry = calibration.geometry
    if geometry.has_target and validation.targets is None:
        raise ParadynError("the validation poses have no target columns, the calibration's measurements did")
    if not geometry.has_target and validation.q is None:
        raise ParadynError("the validation poses have no coordinate columns, the calibration's measurements did")
    models = ((geometry.robot, geometry.nominal), (calibration.robot, calibration.values))
    home = np.tile(geometry.robot.home, (len(validation), 1))
    start = home if validation.q is None else validation.q
    position = np.empty((len(validation), 2))
    orientation = None if geometry.has_target else np.empty((len(validation), 2))
    for m, (robot, values) in enumerate(models):
        found_g, found_r = _pose(robot, _solved(robot, validation.strokes, start, validation.rows))
        if geometry.has_target:
            found = found_g + found_r @ geometry.target(values)
            position[:, m] = np.linalg.norm(found - validation.targets, axis=1)
            continue
        measured_g, measured_r = _pose(robot, validation.q)
        position[:, m] = np.linalg.norm(found_g - measured_g, axis=1)
        relative = np.einsum("nji,njk->nik", found_r, measured_r)
        skew = relative - relative.transpose(0, 2, 1)  # 2 sin(angle) times the unit axis, as a matrix
        sine = np.linalg.norm(skew[:, [2, 0, 1], [1, 2, 0]], axis=1) / 2.0
        orientation[:, m] = np.arctan2(sine, (np.trace(relative, axis1=1, axis2=2) - 1.0) / 2.0)
    return Accuracy(position, orientation)
