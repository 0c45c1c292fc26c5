"""Platform motions: the independent coordinates and their time derivatives.

The independent coordinates are ``q = (z, alpha1, alpha2)``: the height of
the platform's centre ``G`` (m) and the two angles of the passive leg's
Hooke joint (rad), eq. (5)-(8) of Zhang & Staicu. A :class:`Motion` holds
them with their first and second time derivatives at N sample times.
"""

import codecs
import csv
import math
import os
import pathlib
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import make_interp_spline

from .errors import MotionError

_COORDINATES = ("z", "alpha1", "alpha2")
_VELOCITIES = tuple(f"{name}_dot" for name in _COORDINATES)
_ACCELERATIONS = tuple(f"{name}_ddot" for name in _COORDINATES)
_SPLINE_DEGREE = 5
_SPLINE_SAMPLES = _SPLINE_DEGREE + 1  # an interpolating spline of degree k needs k + 1 points


@dataclass(frozen=True, eq=False)
class Motion:
    """Samples of the platform motion.

    Constructing a Motion checks and copies the arrays (see
    :func:`motion_from_arrays`); the stored arrays are read-only float64.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times, s, strictly increasing.
    q : ndarray, shape (N, 3)
        Coordinates ``(z, alpha1, alpha2)``: m, rad, rad.
    qd : ndarray, shape (N, 3)
        Their first time derivatives: m/s, rad/s, rad/s.
    qdd : ndarray, shape (N, 3)
        Their second time derivatives: m/s^2, rad/s^2, rad/s^2.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray

    def __post_init__(self):
        t = _checked_times(self.t)
        object.__setattr__(self, "t", t)
        for name in ("q", "qd", "qdd"):
            object.__setattr__(self, name, _checked_array(name, getattr(self, name), t.size))


def _checked_times(value):
    """Return `value` as a read-only float64 copy, shape (N,), N >= 1, strictly increasing."""
    t = _checked_array("t", value, None)
    if t.ndim != 1 or t.size == 0:
        raise MotionError(f"t: expected shape (N,) with N >= 1, got shape {t.shape}")
    not_increasing = np.flatnonzero(np.diff(t) <= 0)
    if not_increasing.size:
        i = not_increasing[0] + 1
        raise MotionError(
            f"t: times must be strictly increasing, but t[{i}] = {float(t[i])!r}"
            f" follows t[{i - 1}] = {float(t[i - 1])!r}"
        )
    return t


def _checked_array(name, value, n):
    """Return `value` as a read-only, finite float64 copy of shape (n, 3).

    With ``n = None`` any shape is accepted.
    """
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise MotionError(f"{name}: not an array of numbers ({err})") from None
    if n is not None and array.shape != (n, 3):
        raise MotionError(
            f"{name}: expected shape ({n}, 3) (N = {n} samples of t), got shape {array.shape}"
        )
    bad = np.argwhere(~np.isfinite(array))
    if bad.size:
        where = "".join(f"[{i}]" for i in bad[0])
        raise MotionError(f"{name}{where}: not finite ({float(array[tuple(bad[0])])!r})")
    array.setflags(write=False)
    return array


def motion_from_arrays(t, q, qd, qdd):
    """Make a Motion from array-likes, checking them.

    Parameters
    ----------
    t : array_like, shape (N,)
        Sample times, s, strictly increasing, N >= 1.
    q : array_like, shape (N, 3)
        Coordinates ``(z, alpha1, alpha2)``: m, rad, rad.
    qd : array_like, shape (N, 3)
        First time derivatives: m/s, rad/s, rad/s.
    qdd : array_like, shape (N, 3)
        Second time derivatives: m/s^2, rad/s^2, rad/s^2.

    Returns
    -------
    Motion
        With read-only float64 copies of the arrays.

    Raises
    ------
    MotionError
        If an array is not numeric, has the wrong shape (the message names
        the array and the shape received), holds nan or inf, or if `t` is
        not strictly increasing.
    """
    return Motion(t, q, qd, qdd)


def cosine_motion(
    t,
    *,
    home_height,
    z_amplitude=0.1,
    alpha1_amplitude=math.pi / 12,
    alpha2_amplitude=math.pi / 18,
    period=3.0,
):
    """The paper's trajectory, eq. (5), with its exact derivatives.

    ``z = home_height + z_amplitude * (1 - cos(2 pi t / period))`` and
    ``alpha_i = alpha_i_amplitude * (1 - cos(2 pi t / period))``: the
    platform starts at rest in the home pose and returns to it after one
    period.

    Parameters
    ----------
    t : array_like, shape (N,)
        Sample times, s, strictly increasing.
    home_height : float
        Height of ``G`` in the home pose, ``l1 + l6``, m.
    z_amplitude : float, optional
        ``z*``, m; the peak rise is twice this.
    alpha1_amplitude, alpha2_amplitude : float, optional
        ``alpha1*``, ``alpha2*``, rad.
    period : float, optional
        ``T``, s, positive.

    Returns
    -------
    Motion
    """
    if not period > 0 or not math.isfinite(period):
        raise MotionError(f"period: must be positive and finite, got {period!r}")
    named = {"home_height": home_height, "z_amplitude": z_amplitude,
             "alpha1_amplitude": alpha1_amplitude, "alpha2_amplitude": alpha2_amplitude}
    for name, value in named.items():
        if not math.isfinite(value):
            raise MotionError(f"{name}: must be finite, got {value!r}")
    t = _checked_times(t)
    omega = np.float64(2 * math.pi / period)  # numpy: omega**2 overflows to inf, not OverflowError
    if not math.isfinite(omega):
        raise MotionError(f"period: {period!r} s is too short (2 pi / period overflows)")
    amplitude = np.array([z_amplitude, alpha1_amplitude, alpha2_amplitude], dtype=np.float64)
    # Huge amplitudes or times overflow; report the first such sample below
    # instead of letting numpy print RuntimeWarnings.
    with np.errstate(all="ignore"):
        phase = omega * t[:, np.newaxis]
        q = amplitude * (1 - np.cos(phase))
        q[:, 0] += home_height
        qd = amplitude * omega * np.sin(phase)
        qdd = amplitude * omega**2 * np.cos(phase)
    finite = np.isfinite(q).all(axis=1) & np.isfinite(qd).all(axis=1) & np.isfinite(qdd).all(axis=1)
    if not finite.all():
        i = int(np.argmin(finite))
        raise MotionError(
            f"t = {float(t[i]):.6g} s (sample {i}): the motion of eq. (5) is not finite there"
            f" (z_amplitude = {z_amplitude!r}, alpha1_amplitude = {alpha1_amplitude!r},"
            f" alpha2_amplitude = {alpha2_amplitude!r}, period = {period!r}: too large a value or time?)"
        )
    return Motion(t, q, qd, qdd)


def read_motion_csv(path):
    """Read a motion from a CSV file.

    The first row is a header naming the columns, in any order:
    ``t, z, alpha1, alpha2`` (s, m, rad, rad), and optionally all six of
    ``z_dot, alpha1_dot, alpha2_dot`` (m/s, rad/s) and
    ``z_ddot, alpha1_ddot, alpha2_ddot`` (m/s^2, rad/s^2). Only all six
    derivative columns or none are accepted: velocities alone are refused,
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

    Returns
    -------
    Motion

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
    label, (header_line, header), data = _csv_table(path)
    columns = _columns(header, f"{label}: line {header_line}")

    values = np.empty((len(data), len(header)))
    for k, (number, row) in enumerate(data):
        if len(row) != len(header):
            raise MotionError(
                f"{label}: line {number}: expected {len(header)} values, got {len(row)}"
            )
        for name, j in columns.items():
            values[k, j] = _cell(row[j], f"{label}: line {number}, column {name}")

    t = values[:, columns["t"]]
    not_increasing = np.flatnonzero(np.diff(t) <= 0)
    if not_increasing.size:
        k = not_increasing[0] + 1
        raise MotionError(
            f"{label}: line {data[k][0]}: t = {float(t[k])!r} is not after"
            f" t = {float(t[k - 1])!r} of the previous row; times must be strictly increasing"
        )

    with_derivatives = _VELOCITIES[0] in columns
    minimum = 2 if with_derivatives else _SPLINE_SAMPLES
    if len(data) < minimum:
        reason = "" if with_derivatives else (
            " to differentiate them with a quintic spline"
            " (or give the six derivative columns)"
        )
        raise MotionError(f"{label}: need at least {minimum} samples{reason}, got {len(data)}")

    def block(names):
        return values[:, [columns[name] for name in names]]

    q = block(_COORDINATES)
    if with_derivatives:
        qd, qdd = block(_VELOCITIES), block(_ACCELERATIONS)
    else:
        # Times a few ulps apart (or huge values) overflow the spline.
        with np.errstate(all="ignore"):
            try:
                spline = make_interp_spline(t, q, k=_SPLINE_DEGREE, axis=0)
                qd, qdd = spline(t, nu=1), spline(t, nu=2)
            except (ValueError, np.linalg.LinAlgError) as err:
                reason = " ".join(str(err).split())
                raise MotionError(
                    f"{label}: cannot differentiate the positions with a quintic spline ({reason});"
                    " times too close together or values too large? (or give the six derivative columns)"
                ) from None
        finite = np.isfinite(qd).all(axis=1) & np.isfinite(qdd).all(axis=1)
        if not finite.all():
            k = int(np.argmin(finite))
            raise MotionError(
                f"{label}: line {data[k][0]}: t = {float(t[k])!r}: the quintic spline's derivatives"
                " are not finite there; times too close together or values too large?"
                " (or give the six derivative columns)"
            )
    return Motion(t, q, qd, qdd)


def _csv_table(path):
    """(label, (line number, header cells), [(line number, cells), ...]) of a
    CSV file, blank lines left out; MotionError for an unreadable or empty file."""
    label = os.fspath(path)
    lines = _read_lines(pathlib.Path(path), label)
    rows = [
        (number, row) for number, row in _csv_rows(lines, label)
        if any(cell.strip() for cell in row)
    ]
    if not rows:
        raise MotionError(f"{label}: empty file")
    return label, rows[0], rows[1:]


def _read_lines(path, label):
    """Return the lines of a UTF-8 text file (BOM dropped), or raise MotionError."""
    try:
        data = path.read_bytes()
    except OSError as err:
        raise MotionError(f"{label}: cannot read: {err.strerror or err}") from None
    if b"\0" in data:
        raise MotionError(f"{label}: binary content, not a CSV text file")
    body = data.removeprefix(codecs.BOM_UTF8)
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as err:
        offset = len(data) - len(body) + err.start
        raise MotionError(
            f"{label}: not UTF-8 text (byte 0x{data[offset]:02x} at offset {offset})"
        ) from None
    # splitlines() handles LF, CRLF and CR, and keeps line numbers exact.
    return text.splitlines()


def _csv_rows(lines, label):
    """Yield (line number, cells) for each line, numbering from 1."""
    for number, line in enumerate(lines, start=1):
        try:
            yield number, next(csv.reader([line], skipinitialspace=True), [])
        except csv.Error as err:
            raise MotionError(f"{label}: line {number}: {err}") from None


def _columns(header, where):
    """Map each column name of `header` to its index, checking the set of names."""
    names = [cell.strip() for cell in header]
    if all(_is_number(name) for name in names):
        raise MotionError(
            f"{where}: expected a header row naming the columns (t, z, alpha1, alpha2, ...),"
            " got numbers"
        )
    if "" in names:
        raise MotionError(f"{where}: column {names.index('') + 1} has no name")
    duplicated = sorted({name for name in names if names.count(name) > 1})
    if duplicated:
        raise MotionError(f"{where}: duplicated column(s): {', '.join(duplicated)}")

    allowed = ("t", *_COORDINATES, *_VELOCITIES, *_ACCELERATIONS)
    problems = []
    unknown = [name for name in names if name not in allowed]
    if unknown:
        problems.append(f"unknown column(s): {', '.join(unknown)}")
    missing = [name for name in ("t", *_COORDINATES) if name not in names]
    if missing:
        problems.append(f"missing column(s): {', '.join(missing)}")
    derivatives = (*_VELOCITIES, *_ACCELERATIONS)
    given = [name for name in derivatives if name in names]
    if given and len(given) < len(derivatives):
        absent = [name for name in derivatives if name not in names]
        problems.append(
            f"derivative columns must be all six or none; missing {', '.join(absent)}"
        )
    if problems:
        raise MotionError(
            f"{where}: {'; '.join(problems)} (expected t, z, alpha1, alpha2 and optionally"
            " all of z_dot, alpha1_dot, alpha2_dot, z_ddot, alpha1_ddot, alpha2_ddot)"
        )
    return {name: names.index(name) for name in names}


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def _cell(text, where):
    """Return the number in a CSV cell, finite, or raise MotionError."""
    text = text.strip()
    if not text:
        raise MotionError(f"{where}: empty cell")
    try:
        value = float(text)
    except ValueError:
        raise MotionError(f"{where}: not a number: {_quoted(text)}") from None
    if not math.isfinite(value):
        raise MotionError(f"{where}: not finite: {_quoted(text)}")
    return value


def _quoted(text):
    return repr(text if len(text) <= 40 else text[:37] + "...")
