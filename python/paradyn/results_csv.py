"""Results as a CSV file: one row per sample, one column per scalar.

The columns, in this order (SI units; legs A, B, C):

==========================================  =================  =======================
column                                      unit               meaning
==========================================  =================  =======================
``t``                                       s                  time
``z, alpha1, alpha2``                       m, rad, rad        platform pose ``q``
``z_dot, alpha1_dot, alpha2_dot``           m/s, rad/s         its rates ``qd``
``z_ddot, alpha1_ddot, alpha2_ddot``        m/s^2, rad/s^2     its accelerations ``qdd``
``lambda_D``                                m                  passive leg's stroke
then for X in A, B, C:
``stroke_X``                                m                  actuator stroke ``lambda32``
``stroke_rate_X``                           m/s                ``v32``
``stroke_accel_X``                          m/s^2              ``gamma32``
``phi10_X, phi21_X``                        rad                base Hooke joint angles
``force_X``                                 N                  actuator force ``f32``
``power_X``                                 W                  actuator power ``p32``
==========================================  =================  =======================

Numbers are written as the shortest text that reads back to the same double
(C++ ``std::to_chars``), so a file read back holds exactly the values
computed. ``paradyn run`` adds the column ``jacobian_cond`` (the Jacobian's
condition number), ``limit_violated`` (0 or 1) with ``on_limit = "warn"``.
"""

import numpy as np

from . import _core
from ._atomic import atomic_write
from .errors import MotionError
from .motion import (
    _ACCELERATIONS,
    _COORDINATES,
    _VELOCITIES,
    _cell,
    _csv_table,
)
from .robot import LEGS

_PER_LEG = ("stroke", "stroke_rate", "stroke_accel", "phi10", "phi21", "force", "power")

# (column, key in Results, index along the axis after the sample axis or None).
_SOURCES = (
    ("t", "t", None),
    *((name, "q", j) for j, name in enumerate(_COORDINATES)),
    *((name, "qd", j) for j, name in enumerate(_VELOCITIES)),
    *((name, "qdd", j) for j, name in enumerate(_ACCELERATIONS)),
    ("lambda_D", "lambda_D", None),
    *((f"{key}_{leg}", key, i) for i, leg in enumerate(LEGS) for key in _PER_LEG),
)

COLUMNS = tuple(name for name, _, _ in _SOURCES)
"""The columns of a results file, in order."""


def results_table(results, columns=COLUMNS):
    """The named `columns` of `results` as one (N, len(columns)) float64 table.

    A column is a :data:`COLUMNS` name or the key of a per-sample scalar of
    `results` (``jacobian_cond``, ``limit_violated``...).
    """
    sources = {name: (key, index) for name, key, index in _SOURCES}
    return np.column_stack([
        np.asarray(results[key] if index is None else results[key][:, index], dtype=np.float64)
        for key, index in (sources.get(name, (name, None)) for name in columns)
    ])


def format_rows(table):
    """CSV rows of a float64 table as bytes: the shortest text of each double
    that reads back to the same bits."""
    return _core.format_csv_rows(np.ascontiguousarray(table, dtype=np.float64))


def write_results_csv(path, results, columns=COLUMNS):
    """Write the scalar results of an evaluation to a CSV file, atomically.

    The file is written to a temporary file in the same folder, then moved
    onto `path`: a reader sees the old file or the complete new one, and on
    any error `path` is left as it was and no temporary file remains.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file; its folder must exist.
    results : Results or Mapping
        As returned by :meth:`paradyn.Robot.run`: at least ``t``, ``q``,
        ``qd``, ``qdd``, ``lambda_D`` and the per-leg arrays of
        :data:`COLUMNS`, each with a leading axis of N samples.
    columns : sequence of str, optional
        :data:`COLUMNS` (the default) and any extra per-sample scalars.

    Raises
    ------
    OSError
        If the file cannot be written; ``filename`` is `path`.
    """
    # Gather every column first, so that a bad `results` fails before any file is opened.
    table = results_table(results, columns)
    with atomic_write(path, "wb") as file:
        file.write((",".join(columns) + "\n").encode())
        file.write(format_rows(table))


def read_results_csv(path):
    """Read a CSV file of results, such as one written by :func:`write_results_csv`.

    Parameters
    ----------
    path : str or os.PathLike
        A comma-separated UTF-8 file whose first row names the columns; any
        column names are accepted. Blank lines are skipped.

    Returns
    -------
    dict of str to ndarray
        One float64 array of shape (N,) per column, in the file's order.

    Raises
    ------
    MotionError
        One line naming the file and line: unreadable or empty file, a
        duplicated or empty column name, a row of the wrong length, or a
        cell that is not a finite number.
    """
    # The checks and messages of a malformed CSV file are those of a motion file.
    label, (header_line, header), rows = _csv_table(path)
    names = [cell.strip() for cell in header]
    if "" in names or len(set(names)) != len(names):
        raise MotionError(f"{label}: line {header_line}: empty or duplicated column name")
    values = np.empty((len(rows), len(names)))
    for k, (number, row) in enumerate(rows):
        if len(row) != len(names):
            raise MotionError(
                f"{label}: line {number}: expected {len(names)} values, got {len(row)}"
            )
        values[k] = [_cell(cell, f"{label}: line {number}, column {name}")
                     for name, cell in zip(names, row)]
    return {name: values[:, j].copy() for j, name in enumerate(names)}
