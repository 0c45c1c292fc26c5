"""Measured poses for calibration: one CSV row per pose, ``stroke_X`` for
every leg (m) and the platform's measured pose, as the coordinates by name
(a six-degree-of-freedom tracker reporting in the config's coordinates) or
as ``target_x, target_y, target_z`` (m, base frame: a target fixed on the
platform), or both. Other columns (a pose number) are left alone."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import MotionError
from ..io.csv_table import column_values, read_csv_table
from ..io.results_csv import write_number_table

TARGET_COLUMNS = ("target_x", "target_y", "target_z")


@dataclass(frozen=True)
class PoseMeasurements:
    """Poses measured on a robot.

    Attributes
    ----------
    strokes : ndarray, shape (N, n)
        The legs' measured strokes (m).
    q : ndarray, shape (N, k), or None
        The measured coordinates.
    targets : ndarray, shape (N, 3), or None
        The target's measured position, base frame (m).
    rows : tuple of str
        Where each pose is, for messages: ``"line 7"`` of its file.
    """

    strokes: np.ndarray
    q: np.ndarray | None
    targets: np.ndarray | None
    rows: tuple[str, ...]

    def __len__(self):
        return len(self.strokes)

    def subset(self, index) -> PoseMeasurements:
        """The poses at `index` (an array of row numbers)."""
        pick = (lambda a: None if a is None else a[index])
        return PoseMeasurements(self.strokes[index], pick(self.q), pick(self.targets),
                                tuple(self.rows[i] for i in index))


def read_pose_measurements(path, robot) -> PoseMeasurements:
    """The measured poses of a CSV file (module docstring).

    Raises
    ------
    MotionError
        One line naming the file and the line or column: a missing column,
        a row of the wrong length, a cell that is not a finite number.
    """
    table = read_csv_table(path)
    label = table.label
    columns = {cell.strip() for cell in table.header}
    strokes = [f"stroke_{leg}" for leg in robot.legs]
    missing = [name for name in strokes if name not in columns]
    if missing:
        raise MotionError(f"{label}: missing column(s): {', '.join(missing)}")
    has_q = all(name in columns for name in robot.coordinates)
    has_target = all(name in columns for name in TARGET_COLUMNS)
    if not (has_q or has_target):
        raise MotionError(f"{label}: missing column(s): the measured pose, as the coordinates "
                          f"({', '.join(robot.coordinates)}) or the target ({', '.join(TARGET_COLUMNS)})")
    wanted = [*strokes, *(robot.coordinates if has_q else ()), *(TARGET_COLUMNS if has_target else ())]
    values = column_values(table, wanted)
    n, k = len(strokes), len(robot.coordinates)
    q = values[:, n:n + k] if has_q else None
    targets = values[:, len(wanted) - 3:] if has_target else None
    return PoseMeasurements(values[:, :n], q, targets, tuple(f"line {number}" for number, _ in table.rows))


def write_pose_measurements(path, robot, measurements: PoseMeasurements):
    """Write `measurements` as :func:`read_pose_measurements` reads them; return `path`."""
    names = [f"stroke_{leg}" for leg in robot.legs]
    blocks = [measurements.strokes]
    if measurements.q is not None:
        names += list(robot.coordinates)
        blocks.append(measurements.q)
    if measurements.targets is not None:
        names += list(TARGET_COLUMNS)
        blocks.append(measurements.targets)
    write_number_table(path, ["pose", *names], np.column_stack([np.arange(len(measurements)), *blocks]))
    return path
