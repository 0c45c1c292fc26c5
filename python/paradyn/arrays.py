"""Arrays and numbers checked on the way in: real numbers as float64, finite
where they must be, with one-line errors that name the array and the index,
or the key.

The lowest layer of the package: the model, the I/O readers and the command
line all check a number with :func:`real_number`, so that one rule (and one
wording) holds everywhere.
"""

import math

import numpy as np

from .errors import MotionError


def real_array(name, value):
    """`value` as a C-contiguous float64 array.

    Booleans, complex numbers (whose imaginary part a cast would drop),
    strings, dates and ragged nested lists are refused rather than converted.

    Parameters
    ----------
    name : str
        The array's name, which the message starts with.
    value : array_like

    Returns
    -------
    ndarray of float64
        `value` itself when it already is one.

    Raises
    ------
    MotionError
        ``<name>: expected an array of real numbers (<reason>)``.
    """
    try:
        array = np.asarray(value)
        if array.dtype.kind not in "fiuO":
            raise TypeError(f"dtype {array.dtype}")
        return np.ascontiguousarray(array, dtype=np.float64)
    except (TypeError, ValueError, OverflowError) as error:
        reason = " ".join(str(error).split())
        raise MotionError(f"{name}: expected an array of real numbers ({reason})") from None


def vectors(name, value, width) -> tuple[np.ndarray, bool]:
    """`value` as a C-contiguous (N, width) float64 array, and whether it was
    one (width,) vector (then N = 1).

    Raises
    ------
    MotionError
        ``<name>: expected shape (width,) or (N, width), got <shape>``, or as
        :func:`real_array`.
    """
    array = real_array(name, value)
    single = array.shape == (width,)
    if single:
        array = array.reshape(1, width)
    if array.ndim != 2 or array.shape[1] != width:
        raise MotionError(f"{name}: expected shape ({width},) or (N, {width}), got {np.shape(value)}")
    return array, single


def grid_points(axes) -> np.ndarray:
    """Every point of the grid of 1-D `axes`, shape (points, len(axes)), the
    last axis varying fastest (``np.meshgrid(..., indexing="ij")``'s order).

    Written column by column into one array: stacking meshgrid's copies took
    a quarter of a second for a million 6-D points.
    """
    shape = tuple(len(axis) for axis in axes)
    points = np.empty(shape + (len(axes),))
    for j, axis in enumerate(axes):
        points[..., j] = np.reshape(axis, [-1 if a == j else 1 for a in range(len(axes))])
    return points.reshape(-1, len(axes))


def check_finite(name, array, error=MotionError):
    """Raise `error` at the first NaN or infinity of `array`, naming its index.

    Parameters
    ----------
    name : str
        The array's name, which the message starts with.
    array : ndarray of float
    error : type of Exception
        What to raise.

    Raises
    ------
    error
        ``<name>[i][j]: not finite (nan)`` (no index for a 0-d array).
    """
    array = np.asarray(array)
    if np.isfinite(array).all():  # the common case, without argwhere's cost
        return
    bad = np.argwhere(~np.isfinite(np.atleast_1d(array)))
    if bad.size:
        index = tuple(bad[0])[: array.ndim]
        raise error(f"{name}{''.join(f'[{i}]' for i in index)}: not finite ({float(array[index])!r})")


POSITIVE, NON_NEGATIVE = "positive", "non-negative"
"""The signs :func:`real_number` may require: above 0, at least 0."""


def number_problem(value, sign=None):
    """What keeps `value` from being a real number (an int, a float or a
    numpy scalar; not a boolean, which would mean 0 or 1), finite and of
    `sign`, or None.

    Parameters
    ----------
    value : object
    sign : {None, POSITIVE, NON_NEGATIVE}
        Whether the number must be above 0 or at least 0.

    Returns
    -------
    str or None
        ``"expected a number"``, ``"expected a finite number"``, ``"expected
        a positive number"`` or ``"expected a number >= 0"``.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return "expected a number"
    try:
        number = float(value)
    except OverflowError:  # an integer beyond the doubles
        return "expected a finite number"
    if not math.isfinite(number):
        return "expected a finite number"
    if sign == POSITIVE and not number > 0:
        return "expected a positive number"
    if sign == NON_NEGATIVE and number < 0:
        return "expected a number >= 0"
    return None


def real_number(key, value, error, *, sign=None, describe=None) -> float:
    """`value` as a float, checked by :func:`number_problem`.

    Parameters
    ----------
    key : str
        What the message starts with: the config key or argument.
    value : object
    error : type of Exception
        What to raise.
    sign : {None, POSITIVE, NON_NEGATIVE}
    describe : callable, optional
        `value` as the message shows it; default a number by its repr,
        anything else by its type (``got str``).

    Raises
    ------
    error
        ``<key>: expected a finite number, got inf`` (one line).
    """
    problem = number_problem(value, sign)
    if problem:
        raise error(f"{key}: {problem}, got {(describe or _shown)(value)}")
    return float(value)


def _shown(value):
    if isinstance(value, (np.integer, np.floating)):
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return type(value).__name__
    if isinstance(value, int) and abs(value) >= 2**1024:  # beyond the doubles, and maybe too long to print
        return "an integer beyond the doubles"
    return repr(value)


def thread_count(threads) -> int:
    """`threads` for the core: a positive integer, or 0 (None) for all cores."""
    if threads is None:
        return 0
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"threads: expected a positive integer, got {threads!r}")
    return threads


ROUND_OFF = 1e-9
"""Of a run's peak actuator force: a reaction whose peak is below it is zero
by construction (a massless passive chain; a joint free about the only axis
a load could act on), its values the arithmetic's round-off."""


def negligible(peak, force_scale) -> bool:
    """Whether a reaction's `peak` (N or N m) is round-off beside the peak
    actuator force `force_scale` (N; at least 1 N counts)."""
    return float(peak) <= ROUND_OFF * max(float(force_scale), 1.0)
