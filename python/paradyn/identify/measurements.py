"""A measured run: read, turned into poses, filtered and differentiated.

``DATA.csv`` has ``t`` (s), either every coordinate by name or ``stroke_X``
for every leg (the poses then by forward kinematics with continuation from
home), and ``force_X`` for every leg; other columns are ignored.
Positions and forces go through the same zero-phase low-pass filter (a
4th-order Butterworth run forwards and backwards, scipy.signal.sosfiltfilt),
so that the forces keep their phase with the accelerations; rates and
accelerations are central differences of the filtered positions, and the
regressor's columns go through the filter too (parallel filtering, Gautier
1997). Identification keeps one sample every half period of the cutoff,
away from either end where the filter starts.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import MotionError, PoseError
from ..forward import forward_kinematics
from ..io.csv_table import column_values, read_csv_table
from ..io.results_csv import write_number_table

FILTER_ORDER = 4
SPACING_TOLERANCE = 0.01
"""The largest relative difference of a sample interval from their mean: the filter needs equal spacing."""
MIN_SAMPLES = 50


@dataclass(frozen=True)
class Measurements:
    """A run as identification needs it: poses, their rates and
    accelerations, the actuator forces, filtered, and the samples kept.

    Attributes
    ----------
    t : ndarray, shape (N,)
    q, qd, qdd : ndarray, shape (N, k)
        The filtered poses and their derivatives.
    force : ndarray, shape (N, n)
        The filtered forces.
    cutoff : float
        The filter's cutoff (Hz).
    kept : ndarray of int
        The samples identification uses: away from the filter's ends, one
        every half period of the cutoff (parallel decimation, Gautier 1997:
        the filtered noise is about independent from one to the next).
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    force: np.ndarray
    cutoff: float
    kept: np.ndarray

    def smooth(self, values):
        """`values` (N, ...) through the same filter as the forces: the
        regressor's columns, so that ``filtered force = filtered Y @ pi``
        holds as ``force = Y @ pi`` does, friction's steps included."""
        from scipy.signal import sosfiltfilt

        return sosfiltfilt(_filter(self.cutoff, float(self.t[1] - self.t[0])), values, axis=0)


def _filter(cutoff, dt):
    from scipy.signal import butter

    return butter(FILTER_ORDER, 2.0 * cutoff * dt, output="sos")


def read_measurements(path, robot):
    """``(t, q, force)`` of a measured run's CSV file (poses by forward
    kinematics when it has strokes).

    Raises
    ------
    MotionError
        One line naming the file: missing columns, a cell that is not a
        finite number, times not strictly increasing, too few samples.
    PoseError
        When the strokes have no pose the robot reaches continuously from home.
    """
    table = read_csv_table(path)
    label = table.label
    columns = {cell.strip() for cell in table.header}
    forces = [f"force_{leg}" for leg in robot.legs]
    strokes = [f"stroke_{leg}" for leg in robot.legs]
    coordinates = list(robot.coordinates)
    if all(name in columns for name in coordinates):
        pose_columns = coordinates
    elif all(name in columns for name in strokes):
        pose_columns = strokes
    else:
        raise MotionError(f"{label}: missing column(s): the coordinates ({', '.join(coordinates)}) or "
                          f"the strokes ({', '.join(strokes)})")
    missing = [name for name in ("t", *forces) if name not in columns]
    if missing:
        raise MotionError(f"{label}: missing column(s): {', '.join(missing)}")
    wanted = ["t", *pose_columns, *forces]
    values = column_values(table, wanted)
    if len(values) < MIN_SAMPLES:
        raise MotionError(f"{label}: need at least {MIN_SAMPLES} samples to identify, got {len(values)}")
    t = values[:, 0]
    step = np.diff(t)
    if not (step > 0).all():
        i = int(np.argmin(step > 0)) + 1
        raise MotionError(f"{label}: line {table.rows[i][0]}: t = {t[i]!r} is not after t = {t[i - 1]!r}; "
                          "times must be strictly increasing")
    k = len(pose_columns)
    pose, force = values[:, 1:1 + k], values[:, 1 + k:]
    if pose_columns is strokes:
        try:
            pose = forward_kinematics(robot, pose, robot.home, continuation=True).q
        except PoseError as error:
            raise type(error)(f"{label}: {error}") from None
    revolute = np.array(robot.joint_types) == "revolute"
    pose[:, revolute] = np.unwrap(pose[:, revolute], axis=0)
    return t, pose, force


def default_cutoff(t, q):
    """A cutoff that keeps the motion and not the noise (Hz): ten times the
    frequency below which 99 % of the positions' variation lies, at most
    0.4 times the Nyquist frequency."""
    dt = float(np.mean(np.diff(t)))
    spectrum = np.abs(np.fft.rfft(q - q.mean(axis=0), axis=0)) ** 2
    energy = np.cumsum(spectrum.sum(axis=1))
    frequencies = np.fft.rfftfreq(len(t), dt)
    bandwidth = frequencies[min(int(np.searchsorted(energy, 0.99 * energy[-1])), len(frequencies) - 1)]
    nyquist = 0.5 / dt
    return float(min(max(10.0 * bandwidth, 2.0 / (t[-1] - t[0])), 0.4 * nyquist))


def filtered(t, q, force, cutoff=None) -> Measurements:
    """The run filtered and differentiated, and the samples to keep (module docstring).

    Parameters
    ----------
    t : ndarray, shape (N,)
        Equally spaced (within 1 %), strictly increasing.
    q : ndarray, shape (N, k)
        Poses, revolute coordinates unwrapped.
    force : ndarray, shape (N, n)
    cutoff : float, optional
        Hz; default :func:`default_cutoff`.

    Raises
    ------
    MotionError
        Unequal spacing, a cutoff at or above the Nyquist frequency, or too
        few samples once the filter's ends are left out and decimated.
    """
    from scipy.signal import sosfiltfilt  # imported when identifying

    t, q, force = (np.asarray(a, dtype=np.float64) for a in (t, q, force))
    step = np.diff(t)
    dt = float(step.mean())
    if np.abs(step - dt).max() > SPACING_TOLERANCE * dt:
        raise MotionError(f"t: samples not equally spaced (intervals {step.min():.6g} to {step.max():.6g} s); "
                          "the filter needs a constant rate")
    t = t[0] + dt * np.arange(len(t))
    nyquist = 0.5 / dt
    cutoff = default_cutoff(t, q) if cutoff is None else float(cutoff)
    if not 0.0 < cutoff < nyquist:
        raise MotionError(f"cutoff: must be between 0 and the Nyquist frequency {nyquist:.6g} Hz, got {cutoff!r}")
    sos = _filter(cutoff, dt)
    smooth_q = sosfiltfilt(sos, q, axis=0)
    qd = _derivative(smooth_q, dt)
    qdd = _derivative(qd, dt)
    edge = int(np.ceil(3.0 / (cutoff * dt)))  # three periods of the cutoff: the filter's start-up
    kept = np.arange(edge, len(t) - edge, max(1, int(0.5 / (cutoff * dt))))
    if len(kept) < MIN_SAMPLES:
        raise MotionError(f"need at least {MIN_SAMPLES} samples once filtered and decimated, got {len(kept)}: "
                          "a longer run, or a higher cutoff")
    return Measurements(t, smooth_q, qd, qdd, sosfiltfilt(sos, force, axis=0), cutoff, kept)


def _derivative(values, dt):
    """d/dt by central differences, fourth order inside, second at the ends."""
    out = np.gradient(values, dt, axis=0, edge_order=2)
    out[2:-2] = (values[:-4] - 8.0 * values[1:-3] + 8.0 * values[3:-1] - values[4:]) / (12.0 * dt)
    return out


def write_measurements(path, legs, t, strokes, forces):
    """Write a run as :func:`read_measurements` reads it: ``t``,
    ``stroke_X``, ``force_X`` for each of `legs` (SI units, the shortest
    text of each double), whole or not at all."""
    names = ["t", *(f"stroke_{leg}" for leg in legs), *(f"force_{leg}" for leg in legs)]
    write_number_table(path, names, np.column_stack((t, strokes, forces)))
