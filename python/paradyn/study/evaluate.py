"""Evaluate a batch of designs: what a worker of the cluster runs.

Each design is the base config with the study's values set
(:func:`paradyn.config_from_document` on a copy of the base document), its
robot, its motion through the C++ batch (:meth:`paradyn.Robot.evaluate` over
every sample, one thread: the cluster's workers are the parallelism) and, when
an objective needs it, its workspace map. A design that fails (invalid
values, a pose it cannot take, a singular pose) is a row with its reason,
never an error of the batch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError, PoseError, SingularityError
from ..io.config import config_from_document
from ..limits import LIMIT_KEYS
from ..robot import Robot
from ..runner import MotionSource
from ..workspace import workspace_map
from .objectives import LIMIT_FLAGS, OBJECTIVES, Evaluation
from .spec import with_values

STATUSES = ("ok", "invalid", "unreachable", "singular")
"""A design's ``status``: measured; values the model refuses (ConfigError);
a pose of its motion the legs cannot take (PoseError); a singular pose of its
motion (SingularityError, measure above ``limits.singularity_condition``)."""


@dataclass(frozen=True)
class Plan:
    """What a worker needs to evaluate any design of a study: plain data,
    sent with every batch, so that a worker reads no file.

    Attributes
    ----------
    base_document : dict
        The base config as parsed TOML; without its ``[trajectory]`` when that
        is a CSV motion, which `motion` then holds.
    base_label : str
    parameters : tuple of paradyn.study.spec.Parameter
    objectives : tuple of str
    constraints : tuple of paradyn.study.spec.Constraint
    workspace : tuple of ndarray or None
    motion : paradyn.Motion or None
        The base config's CSV motion, read once; None: each design's
        ``[trajectory]`` (eq. 5 about its own home pose).
    """

    base_document: dict
    base_label: str
    parameters: tuple
    objectives: tuple
    constraints: tuple
    workspace: tuple | None
    motion: object = None

    @property
    def columns(self) -> tuple:
        """The columns of a batch's rows, in order."""
        return ("design", *(p.key for p in self.parameters), *self.objectives, "feasible", "status", "reason")


def plan_of(study) -> Plan:
    """The :class:`Plan` of a checked study: the CSV motion read here, once."""
    document, motion = study.base_document, None
    trajectory = study.base_config.trajectory
    if trajectory.kind == "csv":
        motion = MotionSource(trajectory, study.base_robot).whole()
        document = {key: value for key, value in document.items() if key != "trajectory"}
    return Plan(document, study.base_label, study.parameters, study.objectives, study.constraints, study.workspace,
                motion)


def evaluate_batch(plan: Plan, designs, values) -> dict:
    """Evaluate designs.

    Parameters
    ----------
    plan : Plan
    designs : array_like of int, shape (B,)
        The designs' indices.
    values : array_like, shape (B, parameters)
        Their parameter values.

    Returns
    -------
    dict
        Column name -> array of length B, in the order of :attr:`Plan.columns`:
        ``design`` (int64), the parameters and objectives (float64; NaN when
        the design failed), ``feasible`` (bool: measured and within every
        constraint), ``status`` (:data:`STATUSES`) and ``reason`` (str; empty
        when measured).
    """
    designs = np.asarray(designs, dtype=np.int64)
    values = np.asarray(values, dtype=np.float64).reshape(len(designs), len(plan.parameters))
    measures = np.full((len(designs), len(plan.objectives)), math.nan)
    statuses, reasons = [], []
    for row, (design, point) in enumerate(zip(designs, values)):
        try:
            measures[row] = _measure(plan, int(design), point)
            status, reason = "ok", ""
        except SingularityError as error:
            status, reason = "singular", f"design {design}: {error}"
        except PoseError as error:
            status, reason = "unreachable", f"design {design}: {error}"
        except ConfigError as error:  # it names the design
            status, reason = "invalid", str(error)
        statuses.append(status)
        reasons.append(reason)
    columns = {"design": designs}
    columns.update({p.key: values[:, j] for j, p in enumerate(plan.parameters)})
    columns.update({name: measures[:, j] for j, name in enumerate(plan.objectives)})
    index = {name: j for j, name in enumerate(plan.objectives)}
    feasible = np.array([status == "ok" for status in statuses])
    for constraint in plan.constraints:
        feasible &= np.array([constraint.violation(v) == 0 for v in measures[:, index[constraint.objective]]])
    columns.update(feasible=feasible, status=np.array(statuses, dtype=object), reason=np.array(reasons, dtype=object))
    return columns


def _measure(plan, design, point):
    """The objectives of one design, in the plan's order."""
    document = with_values(plan.base_document, zip(plan.parameters, point.tolist()))
    config = config_from_document(document, label=f"design {design}")
    robot = Robot.from_config(config)
    objectives = [OBJECTIVES[name] for name in plan.objectives]
    outputs = tuple(dict.fromkeys(output for o in objectives for output in o.outputs))
    results = None
    if outputs:
        motion = plan.motion if plan.motion is not None else MotionSource(config.trajectory, robot).whole()
        limits = config.limits if LIMIT_FLAGS in outputs else None
        results = robot.run(motion, threads=1, outputs=[o for o in outputs if o != LIMIT_FLAGS], limits=limits)
    workspace = None
    if any(o.workspace for o in objectives):
        bounds = {key: getattr(config.limits, key) for key in LIMIT_KEYS}
        workspace = workspace_map(robot, *plan.workspace, statics=bounds["force_max"] is not None, threads=1,
                                  **bounds)
    evaluation = Evaluation(robot, config, results, workspace)
    return [o.value(evaluation) for o in objectives]
