"""Arrays checked on the way in: real numbers as float64, finite where they
must be, with one-line errors that name the array and the index."""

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
    bad = np.argwhere(~np.isfinite(np.atleast_1d(array)))
    if bad.size:
        index = tuple(bad[0])[: array.ndim]
        raise error(f"{name}{''.join(f'[{i}]' for i in index)}: not finite ({float(array[index])!r})")


def thread_count(threads) -> int:
    """`threads` for the core: a positive integer, or 0 (None) for all cores."""
    if threads is None:
        return 0
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"threads: expected a positive integer, got {threads!r}")
    return threads
