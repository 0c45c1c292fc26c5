"""What a design study can measure of each design: the objectives and
constraints, one entry each in :data:`OBJECTIVES`.

Each :class:`Objective` says which motion outputs it reads (the batch asks
the core only for those), whether it needs the workspace map, whether lower
or higher is better, and how it folds one design's evaluation into one
number. A new measure is one more entry.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Evaluation:
    """What one design's measures are computed from.

    Attributes
    ----------
    robot : paradyn.Robot
    config : paradyn.Config
        The design's config: the base config with the study's values set.
    motion : paradyn.Results or None
        The design's trajectory evaluated (only the outputs the objectives
        read); None when no objective needs it.
    workspace : paradyn.workspace.WorkspaceMap or None
        The study's ``[workspace]`` grid mapped with the design's
        ``[limits]``; None when no objective needs it.
    """

    robot: object
    config: object
    motion: object
    workspace: object


@dataclass(frozen=True)
class Objective:
    """One measure of a design.

    Attributes
    ----------
    unit : str
    better : {"lower", "higher"}
        Which way is better: the study's ``goal`` and the Pareto front go
        that way.
    meaning : str
        One line, for the docs and ``--help``.
    value : callable
        ``value(evaluation) -> float``.
    outputs : tuple of str
        The motion outputs it reads (names of :data:`paradyn.OUTPUTS`, and
        ``limit_violated`` for the config's ``[limits]``); empty when it reads
        no motion.
    workspace : bool
        Whether it reads the workspace map.
    actuator_output : str or None
        The actuator output whose units it takes on a robot whose actuators
        differ (``"force"``: N, a RUS motor's N m); `unit` is the prismatic one.
    """

    unit: str
    better: str
    meaning: str
    value: Callable[[Evaluation], float]
    outputs: tuple = ()
    workspace: bool = False
    actuator_output: str | None = None


def _energy(e):
    """Trapezoidal integral over t of the sum of the actuators' |power|."""
    t, power = e.motion.t, np.abs(e.motion.power).sum(axis=1)
    return float(0.5 * np.sum((power[1:] + power[:-1]) * np.diff(t)))


def _worst_singularity(e):
    return float(max(e.motion.jacobian_cond.max(), e.motion.leg_cond.max()))


OBJECTIVES: dict[str, Objective] = {
    "peak_force": Objective(
        "N", "lower", "the largest absolute actuator force over the motion, any leg (a RUS motor's torque, N m)",
        lambda e: float(np.abs(e.motion.force).max()), outputs=("force",), actuator_output="force"),
    "peak_power": Objective(
        "W", "lower", "the largest absolute actuator power over the motion, any leg",
        lambda e: float(np.abs(e.motion.power).max()), outputs=("power",)),
    "energy": Objective(
        "J", "lower", "the work the actuators deliver over the motion: the integral over t of the sum of their "
        "absolute powers (trapezoidal rule; no actuator recovers energy)", _energy, outputs=("power",)),
    "stroke_range": Objective(
        "m", "lower", "the longest stroke travel an actuator needs: the largest max - min of a leg's stroke (a RUS "
        "crank's angle, rad)",
        lambda e: float(np.ptp(e.motion.stroke, axis=0).max()), outputs=("stroke",), actuator_output="stroke"),
    "worst_singularity": Objective(
        "-", "lower", "the largest singularity measure over the motion, of the Jacobian or of a leg "
        "(1: isotropic; docs/method.md)", _worst_singularity, outputs=("jacobian_cond", "leg_cond")),
    "limit_violations": Objective(
        "samples", "lower", "the samples of the motion past a limit of the design's [limits] (0: the limits are "
        "honoured; a limit not set is not checked)",
        lambda e: float(np.count_nonzero(e.motion.limit_violated)), outputs=("limit_violated",)),
    "workspace_volume": Objective(
        "m^p rad^r", "higher", "the volume of the poses of the [workspace] grid the design reaches within its "
        "[limits], over the grid's p prismatic and r revolute coordinates that vary (trapezoidal rule; m rad^2 for "
        "the paper's z, alpha1, alpha2, m^3 for a Gough-Stewart platform's x, y, z at one orientation)",
        lambda e: e.workspace.volume, workspace=True),
}
"""Every measure a study can record, by the name a study file uses."""


LIMIT_FLAGS = "limit_violated"
"""The output that is not the core's own but its limit check's: asking for it
evaluates the motion with the design's ``[limits]``."""
