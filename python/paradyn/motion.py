"""Motions: the robot's coordinates and their time derivatives at N sample times.

A :class:`Motion` holds ``k`` named coordinates ``q`` (1 to 6) with their
first and second time derivatives. The paper's robot has three,
``q = (z, alpha1, alpha2)``: the height of the platform's centre ``G`` (m)
and the two angles of the passive leg's Hooke joint (rad), eq. (5)-(8) of
Zhang & Staicu; a member of the mechanism family has those of its
``[[chain]]`` joints (m for a prismatic joint, rad for a revolute one).
"""

import math
from dataclasses import dataclass

import numpy as np

from .arrays import POSITIVE, check_finite, number_problem, real_array, real_number
from .errors import MotionError
from .schema import COORDINATES, MAX_COORDINATES, PAPER_AMPLITUDES, PERIOD, name_problem


@dataclass(frozen=True, eq=False)
class Motion:
    """Samples of a motion of the robot's coordinates.

    Constructing a Motion checks and copies the arrays (see
    :func:`motion_from_arrays`); the stored arrays are read-only float64.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times, s, strictly increasing.
    q : ndarray, shape (N, k)
        The coordinates, in the order of `names`: m or rad (the paper's
        robot: ``(z, alpha1, alpha2)``, m, rad, rad).
    qd : ndarray, shape (N, k)
        Their first time derivatives: m/s or rad/s.
    qdd : ndarray, shape (N, k)
        Their second time derivatives: m/s^2 or rad/s^2.
    names : tuple of str, length k
        The coordinates' names, 1 to 6 distinct identifiers (not ``t``, not
        ending in ``_dot`` or ``_ddot``); default the paper's
        ``("z", "alpha1", "alpha2")``.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    names: tuple = COORDINATES

    def __post_init__(self):
        names = coordinate_names(self.names)
        object.__setattr__(self, "names", names)
        t = _checked_times(self.t)
        object.__setattr__(self, "t", t)
        for name in ("q", "qd", "qdd"):
            object.__setattr__(self, name, _checked_array(name, getattr(self, name), (t.size, len(names))))

    def samples(self, start, stop) -> "Motion":
        """The samples ``start:stop`` (read-only views, not checked again)."""
        return _checked_motion(self.t[start:stop], self.q[start:stop], self.qd[start:stop], self.qdd[start:stop],
                               self.names)


def coordinate_names(value):
    """Check the names of a motion's coordinates.

    Parameters
    ----------
    value : sequence of str
        1 to 6 distinct identifiers, none ``t`` nor ending in ``_dot`` or
        ``_ddot`` (the columns of the rates).

    Returns
    -------
    tuple of str

    Raises
    ------
    MotionError
        Naming the first bad name by its index, e.g. ``names[1]: "t" is the time column, got 't'``.
    """
    if isinstance(value, str):
        raise MotionError(f"names: expected a sequence of coordinate names, got the string {value!r}")
    names = tuple(value)
    if not 1 <= len(names) <= MAX_COORDINATES:
        raise MotionError(f"names: expected 1 to {MAX_COORDINATES} coordinate names, got {len(names)}")
    for i, name in enumerate(names):
        problem = name_problem(name)
        if problem:
            raise MotionError(f"names[{i}]: {problem}, got {name!r}")
        if name in names[:i]:
            raise MotionError(f"names[{i}]: {name!r} is also names[{names.index(name)}]")
    return names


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


def _checked_array(name, value, shape):
    """Return `value` as a read-only, finite float64 copy of `shape` (N, k).

    With ``shape = None`` any shape is accepted.
    """
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise MotionError(f"{name}: not an array of numbers ({err})") from None
    if shape is not None and array.shape != shape:
        raise MotionError(
            f"{name}: expected shape {shape} (N = {shape[0]} samples of t), got shape {array.shape}"
        )
    check_finite(name, array)
    array.setflags(write=False)
    return array


def motion_from_arrays(t, q, qd, qdd, names=COORDINATES):
    """Make a Motion from array-likes, checking them.

    Parameters
    ----------
    t : array_like, shape (N,)
        Sample times, s, strictly increasing, N >= 1.
    q : array_like, shape (N, k)
        Coordinates, in the order of `names`: m or rad.
    qd : array_like, shape (N, k)
        First time derivatives: m/s or rad/s.
    qdd : array_like, shape (N, k)
        Second time derivatives: m/s^2 or rad/s^2.
    names : sequence of str, length k, optional
        The coordinates' names (:attr:`paradyn.Robot.coordinates`); default
        the paper's ``("z", "alpha1", "alpha2")``.

    Returns
    -------
    Motion
        With read-only float64 copies of the arrays.

    Raises
    ------
    MotionError
        If an array is not numeric, has the wrong shape (the message names
        the array and the shape received), holds nan or inf, if `t` is not
        strictly increasing, or a name is not a coordinate's.
    """
    return Motion(t, q, qd, qdd, names)


def cosine_motion(t, *, home_height=None, home=None, names=COORDINATES, period=PERIOD, **amplitudes):
    """Eq. (5) of the paper, for any coordinates, with its exact derivatives.

    Each coordinate ``q_j = home_j + a_j (1 - cos(2 pi t / period))``: the
    robot starts at rest in the home pose, reaches ``home + 2 a`` at half the
    period and is back home after one period.

    Give either `home_height`, for the paper's robot and its trajectory, or
    `home` (and `names`), for any coordinates.

    Parameters
    ----------
    t : array_like, shape (N,)
        Sample times, s, strictly increasing.
    home_height : float, optional
        The paper's robot: the height of ``G`` in the home pose, ``l1 + l6``
        (m); the home pose is ``(home_height, 0, 0)`` of the coordinates
        ``z, alpha1, alpha2``, and amplitudes not given are the paper's:
        ``z_amplitude = 0.1`` m, ``alpha1_amplitude = pi/12``,
        ``alpha2_amplitude = pi/18`` rad.
    home : array_like, shape (k,), optional
        The coordinates at the home pose (:attr:`paradyn.Robot.home`), m or
        rad; amplitudes not given are 0.
    names : sequence of str, length k, optional
        The coordinates' names (:attr:`paradyn.Robot.coordinates`); default
        the paper's.
    period : float, optional
        ``T``, s, positive; default 3 s, the paper's.
    **amplitudes : float
        ``NAME_amplitude = a_j`` for a coordinate NAME of `names`: m or rad.
        For the paper's robot, ``z_amplitude`` is ``z*`` (the platform rises
        by twice this), ``alpha1_amplitude`` and ``alpha2_amplitude`` are
        ``alpha1*`` and ``alpha2*``.

    Returns
    -------
    Motion
        With the coordinates `names`.

    Raises
    ------
    MotionError
        For an amplitude of no coordinate in `names` (naming its keyword), a
        period that is not positive, a value that is not finite, or samples
        at which the motion overflows (naming the first).
    TypeError
        Unless exactly one of `home_height` and `home` is given, or for a
        keyword that is no amplitude.
    """
    return Cosine(home_height=home_height, home=home, names=names, period=period, **amplitudes).at(t)


class Cosine:
    """Eq. (5) of :func:`cosine_motion`, its parameters checked once, at any
    sample times (:meth:`at`): a long motion made chunk by chunk.

    Parameters and errors as :func:`cosine_motion`'s.
    """

    def __init__(self, *, home_height=None, home=None, names=COORDINATES, period=PERIOD, **amplitudes):
        if (home_height is None) == (home is None):
            raise TypeError("cosine_motion() takes either home_height (the paper's robot) or home")
        for keyword in amplitudes:
            if not keyword.endswith("_amplitude"):
                raise TypeError(f"cosine_motion() got an unexpected keyword argument {keyword!r}")
        names = coordinate_names(names)
        if home_height is not None:
            if names != COORDINATES:
                raise MotionError(f"home_height: only for the paper's coordinates {', '.join(COORDINATES)}; "
                                  "give home for others")
            amplitudes = {f"{name}_amplitude": value for name, value in PAPER_AMPLITUDES.items()} | amplitudes
        else:
            home = real_array("home", home)
            if home.shape != (len(names),):
                raise MotionError(f"home: expected shape ({len(names)},), one value per coordinate, got {home.shape}")
        given = {f"{name}_amplitude": amplitudes.pop(f"{name}_amplitude", 0.0) for name in names}
        for keyword in amplitudes:  # left over: no such coordinate
            raise MotionError(f"{keyword}: no coordinate {keyword.removesuffix('_amplitude')!r} "
                              f"(the coordinates are {', '.join(names)})")
        if number_problem(period, POSITIVE):
            raise MotionError(f"period: must be positive and finite, got {period!r}")
        if home_height is not None:
            home = np.array([real_number("home_height", home_height, MotionError), 0.0, 0.0])
        check_finite("home", home)
        self._given = {keyword: real_number(keyword, value, MotionError) for keyword, value in given.items()}
        self._omega = np.float64(2 * math.pi / period)  # numpy: omega**2 overflows to inf, not OverflowError
        if not math.isfinite(self._omega):
            raise MotionError(f"period: {period!r} s is too short (2 pi / period overflows)")
        self._names, self._home, self._period = names, home, period
        self._amplitude = np.array(list(self._given.values()), dtype=np.float64)

    def at(self, t) -> Motion:
        """The motion at the times `t` (s, strictly increasing).

        Raises
        ------
        MotionError
            For times not strictly increasing or not finite, or samples at
            which the motion overflows (naming the first).
        """
        t = _checked_times(t)
        omega, amplitude, home = self._omega, self._amplitude, self._home
        moved = home != 0  # adding a zero home would turn a displacement of -0.0 into +0.0
        # Huge amplitudes or times overflow; report the first such sample below
        # instead of letting numpy print RuntimeWarnings.
        with np.errstate(all="ignore"):
            phase = omega * t[:, np.newaxis]
            q = amplitude * (1 - np.cos(phase))
            q[:, moved] += home[moved]
            qd = amplitude * omega * np.sin(phase)
            qdd = amplitude * omega**2 * np.cos(phase)
        finite = np.isfinite(q).all(axis=1) & np.isfinite(qd).all(axis=1) & np.isfinite(qdd).all(axis=1)
        if not finite.all():
            i = int(np.argmin(finite))
            values = ", ".join(f"{keyword} = {value!r}" for keyword, value in self._given.items())
            raise MotionError(
                f"t = {float(t[i]):.6g} s (sample {i}): the motion of eq. (5) is not finite there"
                f" ({values}, period = {self._period!r}: too large a value or time?)"
            )
        return _checked_motion(t, q, qd, qdd, self._names)


def _checked_motion(t, q, qd, qdd, names) -> Motion:
    """A Motion of arrays already checked as :class:`Motion` checks them, this
    module's own: made read-only, neither copied nor checked again."""
    motion = object.__new__(Motion)
    for name, array in (("t", t), ("q", q), ("qd", qd), ("qdd", qdd)):
        array.setflags(write=False)
        object.__setattr__(motion, name, array)
    object.__setattr__(motion, "names", names)
    return motion


def resample(motion, t):
    """`motion` at other times, between its samples by the quintic that
    matches ``q``, ``qd`` and ``qdd`` at both ends of each interval (so the
    three stay each other's derivatives, and the samples are kept exactly).

    Parameters
    ----------
    motion : Motion
    t : array_like, shape (M,)
        Times within ``motion.t[0] .. motion.t[-1]``, strictly increasing.

    Returns
    -------
    Motion

    Raises
    ------
    MotionError
        For times outside the motion's span.
    """
    from scipy.interpolate import BPoly

    t = _checked_times(t)
    if len(motion.t) < 2:
        raise MotionError("motion: at least 2 samples are needed to resample it")
    first, last = motion.t[0], motion.t[-1]
    if t[0] < first or t[-1] > last:
        raise MotionError(f"t: {t[0]:.6g} .. {t[-1]:.6g} s is outside the motion's {first:.6g} .. {last:.6g} s")
    q, qd, qdd = (np.empty((len(t), len(motion.names))) for _ in range(3))
    for j in range(len(motion.names)):
        curve = BPoly.from_derivatives(motion.t, np.column_stack([motion.q[:, j], motion.qd[:, j],
                                                                  motion.qdd[:, j]]))
        q[:, j], qd[:, j], qdd[:, j] = curve(t), curve.derivative(1)(t), curve.derivative(2)(t)
    return Motion(t, q, qd, qdd, motion.names)
