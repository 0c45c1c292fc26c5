"""A whole run: evaluate a motion chunk by chunk and stream the results to
files, in bounded memory, replacing the files whole or not at all.

:func:`run_to_folder` is what ``paradyn run`` does: evaluate (the model
refuses a singular sample), check the joint limits at every sample, write
``results.csv`` (and ``reactions.csv``), keep what the plots and the summary
need, and only when every sample has passed move the files into place.
"""

from __future__ import annotations

import math
import shutil
from dataclasses import dataclass, field

import numpy as np

from .errors import ParadynError
from .io.motion_csv import read_motion_csv
from .io.results_csv import reaction_keys, run_files
from .limits import LimitMonitor, Limits
from .progress import progress_bar
from .motion import Cosine, Motion, resample
from .robot import Results

CHUNK = 20_000  # samples evaluated at once: about 70 MB of arrays
PLOT_SAMPLES = 20_000  # longer runs are plotted from every k-th sample


class MotionSource:
    """The samples of a trajectory, handed out in chunks.

    A cosine trajectory (eq. 5) is generated chunk by chunk, so its length is
    bounded by time, not memory; a CSV motion is read whole first.

    Parameters
    ----------
    trajectory : paradyn.io.config.Trajectory
    robot : Robot
        Whose coordinates (:attr:`~paradyn.Robot.coordinates`) the motion
        moves, from its home pose (:attr:`~paradyn.Robot.home`).
    """

    def __init__(self, trajectory, robot):
        self._trajectory = trajectory
        names, home = robot.coordinates, robot.home
        if trajectory.kind == "csv":
            self._motion = read_motion_csv(trajectory.file, names)
            self.samples = len(self._motion.t)
            self.description = f"motion file {trajectory.file}"
        else:
            self._motion = None
            amplitudes = {f"{name}_amplitude": trajectory.amplitudes.get(name, 0.0) for name in names}
            self._cosine = Cosine(home=home, names=names, period=trajectory.period, **amplitudes)
            self.samples = trajectory.samples
            # The paper's name for the paper's robot; another member's in its own words.
            self.description = "motion of eq. (5)" if robot.is_paper else "cosine motion about home"

    def whole(self) -> Motion:
        """Every sample at once."""
        return self._motion if self._motion is not None else self._sampled(0, self.samples)

    def at(self, t) -> Motion:
        """The motion at times `t` (s) within its span: eq. (5) exactly, or a
        motion file's samples resampled (:func:`paradyn.motion.resample`)."""
        if self._motion is not None:
            return resample(self._motion, t)
        return self._cosine.at(t)

    def chunks(self, size: int = CHUNK):
        """Yield (offset, Motion) for consecutive chunks of at most `size` samples."""
        for start in range(0, self.samples, size):
            stop = min(start + size, self.samples)
            if self._motion is not None:
                yield start, self._motion.samples(start, stop)
            else:
                yield start, self._sampled(start, stop)

    def _sampled(self, start, stop):
        tr = self._trajectory
        # The same values as np.linspace(0, duration, samples)[start:stop].
        step = tr.duration / (tr.samples - 1)
        t = np.arange(start, stop, dtype=np.float64) * step
        if stop == tr.samples:
            t[-1] = tr.duration
        return self.at(t)


@dataclass
class RunSummary:
    """What a run leaves besides its files: the plotted samples, the peaks,
    the limit report and the files written."""

    samples: int = 0
    t_range: tuple = (0.0, 0.0)  # first and last sample time (s)
    plotted: dict = field(default_factory=dict)  # Results-like arrays of every k-th sample
    peaks: dict = field(default_factory=dict)  # name -> per-leg or scalar peak
    limit_report: list = field(default_factory=list)
    files: list = field(default_factory=list)


def run_to_folder(robot, source: MotionSource, out, *, limits: Limits = Limits(), reactions=False,
                  progress=False, threads=None) -> RunSummary:
    """Evaluate every sample of `source` and write ``results.csv`` (and, with
    `reactions`, ``reactions.csv`` from the Newton-Euler method) into `out`.

    Nothing is moved into place until every sample has been evaluated and
    checked: on any error (or Ctrl-C) the files of an earlier run are kept as
    they were, and a folder this call created is removed again.

    Raises
    ------
    PoseError, SingularityError, LimitError
        For the first sample the legs cannot take, that is singular, or
        (with ``on_limit = "error"``) past a joint limit.
    ParadynError
        When the folder cannot be created.
    OSError
        When a file cannot be written.
    """
    layout = (robot.coordinates, robot.legs, robot.is_paper, robot.has_friction)
    monitor = LimitMonitor(limits, robot.legs)
    checked = limits if limits.checked else None
    method = "newton_euler" if reactions else "virtual_powers"
    extra = ("jacobian_cond",) + (("limit_violated",) if limits.on_limit == "warn" else ())
    folded = reaction_keys(robot.is_paper) if reactions else ()
    stride = max(1, math.ceil(source.samples / PLOT_SAMPLES))
    summary = RunSummary(samples=source.samples)
    plotted = []
    bar = progress_bar(source.samples, "samples", progress)

    created = not out.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ParadynError(f"--out {out}: cannot create the folder: {error.strerror or error}") from None
    try:
        with run_files(out, layout, extra, reactions) as write:
            for offset, motion in source.chunks():
                res = robot.run(motion, method=method, threads=threads, limits=checked)
                flags = monitor.update(res, offset) if checked else np.zeros(len(motion.t), dtype=bool)
                write({**res, "limit_violated": flags.astype(np.float64)})
                _update_peaks(summary.peaks, res, folded)
                first = (-offset) % stride  # keep samples whose index is a multiple of stride
                plotted.append({key: value[first::stride].copy() for key, value in res.items()})  # not views: free the chunk
                bar.update(len(motion.t))
                summary.t_range = (summary.t_range[0] if offset else motion.t[0], motion.t[-1])
        summary.files = [out / "results.csv"] + ([out / "reactions.csv"] if reactions else [])
    except BaseException:
        if created:
            shutil.rmtree(out, ignore_errors=True)
        raise
    finally:
        bar.close()
    summary.plotted = Results({key: np.concatenate([chunk[key] for chunk in plotted]) for key in plotted[0]},
                              coordinates=robot.coordinates, legs=robot.legs,
                              actuator_joints=robot.actuator_joints)
    summary.limit_report = monitor.report()
    return summary


def _update_peaks(peaks, res, reactions):
    """Fold one chunk into the running peaks (per leg where the array has
    legs); `reactions`: the reaction keys to fold, and the agreement of the
    Newton-Euler forces with the virtual powers' (``newton_euler_difference``,
    the largest |difference| over the largest |force|)."""
    def fold(name, value, combine):
        peaks[name] = value if name not in peaks else combine(peaks[name], value)

    fold("force", np.abs(res["force"]).max(axis=0), np.maximum)
    fold("power", np.abs(res["power"]).max(axis=0), np.maximum)
    fold("stroke_min", res["stroke"].min(axis=0), np.minimum)
    fold("stroke_max", res["stroke"].max(axis=0), np.maximum)
    # The singularity measure that limits.singularity_condition bounds: the Jacobian's or a leg's.
    fold("singularity_measure", max(res["jacobian_cond"].max(), res["leg_cond"].max()), max)
    for key in reactions:
        fold(key, np.linalg.norm(res[key], axis=-1).max(axis=0), np.maximum)
    if reactions:
        fold("newton_euler_difference", np.abs(res["newton_euler_force"] - res["force"]).max(), max)
