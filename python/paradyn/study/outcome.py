"""What a finished study found: the best design, ready as a config file, and
the Pareto front of two objectives. Each works on the rows of every design
(:meth:`paradyn.study.store.Store.read`), so a sweep and an optimisation
give them the same way."""

from __future__ import annotations

import csv
import os

import numpy as np

from ..io.atomic import atomic_write
from ..io.toml_writer import dumps
from .objectives import OBJECTIVES
from .spec import with_values


def _signed(name, values):
    """`values` of the objective `name`, negated when higher is better: lower is then better for both."""
    return -values if OBJECTIVES[name].better == "higher" else values


def best_row(study, rows):
    """The row of the best design: feasible, best in ``goal``; on a tie the
    lowest design number. None without a goal or a feasible design."""
    if study.goal is None:
        return None
    value = _signed(study.goal, rows[study.goal])
    candidates = np.flatnonzero(rows["feasible"] & np.isfinite(value))
    if not candidates.size:
        return None
    return int(candidates[np.lexsort((rows["design"][candidates], value[candidates]))[0]])


def pareto_rows(study, rows) -> np.ndarray:
    """The rows of the feasible designs that no other feasible design beats in
    both ``pareto`` objectives (one of equal designs: the lowest number),
    ordered by the first objective. Empty without ``pareto``."""
    if study.pareto is None:
        return np.zeros(0, dtype=np.int64)
    a, b = (_signed(name, rows[name]) for name in study.pareto)
    candidates = np.flatnonzero(rows["feasible"] & np.isfinite(a) & np.isfinite(b))
    order = candidates[np.lexsort((rows["design"][candidates], b[candidates], a[candidates]))]
    front, lowest = [], np.inf
    for row in order:
        if b[row] < lowest:
            front.append(row)
            lowest = b[row]
    return np.array(front, dtype=np.int64)


def constant_objectives(study, rows) -> list[str]:
    """One warning per objective that takes a single value over every design
    measured (two at least): it measures nothing the parameters change (a
    workspace_volume over a grid every design fills, without [limits])."""
    warnings = []
    for name in study.objectives:
        values = np.asarray(rows[name], dtype=np.float64)
        values = values[np.isfinite(values)]
        if values.size > 1 and values.max() - values.min() <= 1e-12 * max(abs(values.max()), 1.0):
            warnings.append(f"objective {name} is {values[0]:.6g} {study.unit(name)} for all {values.size} designs "
                            "measured: it does not change with the parameters studied")
    return warnings


def describe_row(study, rows, row) -> str:
    """``design 12: platform.mass = 2.5, ...; peak_power = 8.1 W, ...`` on one line."""
    values = ", ".join(f"{key} = {rows[key][row]:.6g}" for key in study.keys)
    measures = ", ".join(f"{name} = {rows[name][row]:.6g} {study.unit(name)}" for name in study.objectives)
    return f"design {rows['design'][row]}: {values}; {measures}"


def best_config_text(study, rows, row, folder) -> str:
    """The best design's config, as TOML for a file in `folder`: the base
    config's keys with the study's values set (a CSV motion's ``file``
    relative to `folder`), headed by comments saying what it is."""
    document = with_values(study.base_document, [(p, float(rows[p.key][row])) for p in study.parameters])
    motion_file = study.base_config.trajectory.file
    if motion_file is not None:
        document["trajectory"] = {**document["trajectory"], "file": os.path.relpath(motion_file, folder)}
    sense = "lowest" if OBJECTIVES[study.goal].better == "lower" else "highest"
    header = [f"Design {rows['design'][row]} of the study {study.label}: the {sense} {study.goal} of its",
              f"feasible designs. The base config {study.base_label} with",
              *(f"  {key} = {float(rows[key][row])!r}" for key in study.keys),
              "Its objectives:",
              *(f"  {name} = {rows[name][row]:.6g} {study.unit(name)}" for name in study.objectives),
              "Run it: paradyn run best.toml; its report: paradyn report best.toml"]
    return dumps(document, header=header)


def write_best_config(path, study, rows, row):
    """Write :func:`best_config_text` to `path`, whole or not at all; return `path`."""
    with atomic_write(path, encoding="utf-8") as file:
        file.write(best_config_text(study, rows, row, os.path.dirname(os.path.abspath(path))))
    return path


def write_pareto_csv(path, study, rows, front):
    """Write the Pareto front's designs to `path`, one row each: design,
    parameters, the two objectives; whole or not at all; return `path`."""
    columns = ["design", *study.keys, *study.pareto]
    with atomic_write(path, encoding="utf-8", newline="") as file:
        writer = csv.writer(file, lineterminator="\n")
        writer.writerow(columns)
        for row in front:
            writer.writerow([int(rows["design"][row]), *(repr(float(rows[name][row])) for name in columns[1:])])
    return path
