"""Read a motion from a CSV file: sample times, the coordinates by name and,
optionally, their derivatives (otherwise those of a quintic spline)."""

import numpy as np

from ..errors import MotionError
from ..motion import Motion, coordinate_names
from ..schema import COORDINATES
from .csv_table import is_number, parse_cell, read_csv_table
from .results_csv import write_number_table

_SPLINE_DEGREE = 5
_SPLINE_SAMPLES = _SPLINE_DEGREE + 1  # an interpolating spline of degree k needs k + 1 points


_COUNTS = {2: "two", 4: "four", 6: "six", 8: "eight", 10: "ten", 12: "twelve"}


def read_motion_csv(path, names=COORDINATES):
    """Read a motion from a CSV file.

    The first row is a header naming the columns, in any order: ``t`` (s)
    and the coordinates `names`, by default the paper's ``z, alpha1,
    alpha2`` (m, rad, rad); optionally all of ``NAME_dot`` (m/s or rad/s)
    and all of ``NAME_ddot`` (m/s^2 or rad/s^2), for the paper's robot
    ``z_dot, alpha1_dot, alpha2_dot, z_ddot, alpha1_ddot, alpha2_ddot``.
    Only all the derivative columns or none are accepted: velocities alone are refused,
    since accelerations differentiated from the positions would not be
    consistent with them. Other columns are errors. Blank lines are skipped;
    a UTF-8 byte-order mark and CRLF line ends are accepted.

    Without derivative columns the derivatives are those of the quintic
    interpolating spline through the samples
    (``scipy.interpolate.make_interp_spline`` with ``k=5`` and its default
    not-a-knot end conditions), which needs at least 6 samples. For eq. (5)
    sampled at 301 points over one period, the spline's velocities are
    within 1e-9 and its accelerations within 1e-7 of the exact ones,
    relative to their peak values; the error is largest at the two ends
    (tests/test_motion.py). Positions are kept as read.

    Parameters
    ----------
    path : str or os.PathLike
        UTF-8 text file, comma-separated.
    names : sequence of str, optional
        The coordinates' names (:attr:`paradyn.Robot.coordinates`), 1 to 6.

    Returns
    -------
    Motion
        With the coordinates `names`, in their order.

    Raises
    ------
    MotionError
        One line, naming the file and, where relevant, the line, column and
        time: unreadable, empty or binary file; missing, unknown or
        duplicated columns; a partial set of derivative columns; a row of
        the wrong length; a cell that is not a number or not finite; times
        not strictly increasing; fewer than 2 samples (6 without derivative
        columns).
    """
    names = coordinate_names(names)
    velocities = tuple(f"{name}_dot" for name in names)
    accelerations = tuple(f"{name}_ddot" for name in names)
    all_derivatives = f"the {_COUNTS[2 * len(names)]} derivative columns"
    table = read_csv_table(path)
    label, header, data = table.label, table.header, table.rows
    columns = _columns(header, f"{label}: line {table.header_line}", names, velocities + accelerations)

    values = np.empty((len(data), len(header)))
    for k, (number, row) in enumerate(data):
        if len(row) != len(header):
            raise MotionError(
                f"{label}: line {number}: expected {len(header)} values, got {len(row)}"
            )
        for name, j in columns.items():
            values[k, j] = parse_cell(row[j], f"{label}: line {number}, column {name}")

    t = values[:, columns["t"]]
    not_increasing = np.flatnonzero(np.diff(t) <= 0)
    if not_increasing.size:
        k = not_increasing[0] + 1
        raise MotionError(
            f"{label}: line {data[k][0]}: t = {float(t[k])!r} is not after"
            f" t = {float(t[k - 1])!r} of the previous row; times must be strictly increasing"
        )

    with_derivatives = velocities[0] in columns
    minimum = 2 if with_derivatives else _SPLINE_SAMPLES
    if len(data) < minimum:
        reason = "" if with_derivatives else (
            " to differentiate them with a quintic spline"
            f" (or give {all_derivatives})"
        )
        raise MotionError(f"{label}: need at least {minimum} samples{reason}, got {len(data)}")

    def block(columns_named):
        return values[:, [columns[name] for name in columns_named]]

    q = block(names)
    if with_derivatives:
        qd, qdd = block(velocities), block(accelerations)
    else:
        # Times a few ulps apart (or huge values) overflow the spline.
        with np.errstate(all="ignore"):
            try:
                from scipy.interpolate import make_interp_spline  # 1 s to import: only when a CSV needs it

                spline = make_interp_spline(t, q, k=_SPLINE_DEGREE, axis=0)
                qd, qdd = spline(t, nu=1), spline(t, nu=2)
            except (ValueError, np.linalg.LinAlgError) as err:
                reason = " ".join(str(err).split())
                raise MotionError(
                    f"{label}: cannot differentiate the positions with a quintic spline ({reason});"
                    f" times too close together or values too large? (or give {all_derivatives})"
                ) from None
        finite = np.isfinite(qd).all(axis=1) & np.isfinite(qdd).all(axis=1)
        if not finite.all():
            k = int(np.argmin(finite))
            raise MotionError(
                f"{label}: line {data[k][0]}: t = {float(t[k])!r}: the quintic spline's derivatives"
                " are not finite there; times too close together or values too large?"
                f" (or give {all_derivatives})"
            )
    return Motion(t, q, qd, qdd, names)


def _columns(header, where, coordinates, derivatives):
    """Map each column name of `header` to its index, checking them against
    `coordinates` and their `derivatives` (all of them or none)."""
    names = [cell.strip() for cell in header]
    if all(is_number(name) for name in names):
        raise MotionError(
            f"{where}: expected a header row naming the columns ({', '.join(('t', *coordinates))}, ...),"
            " got numbers"
        )
    if "" in names:
        raise MotionError(f"{where}: column {names.index('') + 1} has no name")
    duplicated = sorted({name for name in names if names.count(name) > 1})
    if duplicated:
        raise MotionError(f"{where}: duplicated column(s): {', '.join(duplicated)}")

    required = ("t", *coordinates)
    problems = []
    unknown = [name for name in names if name not in required + derivatives]
    if unknown:
        problems.append(f"unknown column(s): {', '.join(unknown)}")
    missing = [name for name in required if name not in names]
    if missing:
        problems.append(f"missing column(s): {', '.join(missing)}")
    given = [name for name in derivatives if name in names]
    if given and len(given) < len(derivatives):
        absent = [name for name in derivatives if name not in names]
        problems.append(
            f"derivative columns must be all {_COUNTS[len(derivatives)]} or none; missing {', '.join(absent)}"
        )
    if problems:
        raise MotionError(
            f"{where}: {'; '.join(problems)} (expected {', '.join(required)} and optionally"
            f" all of {', '.join(derivatives)})"
        )
    return {name: names.index(name) for name in names}


def write_motion_csv(path, motion):
    """Write `motion` as the CSV file :func:`read_motion_csv` reads: ``t``,
    the coordinates, ``NAME_dot`` and ``NAME_ddot`` (SI units, the shortest
    text of each double), whole or not at all."""
    names = ["t", *motion.names, *(f"{n}_dot" for n in motion.names), *(f"{n}_ddot" for n in motion.names)]
    write_number_table(path, names, np.hstack((motion.t[:, None], motion.q, motion.qd, motion.qdd)))
