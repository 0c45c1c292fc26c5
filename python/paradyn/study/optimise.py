"""``[optimise]``: scipy's differential evolution over the parameters'
ranges, each generation's population evaluated on the cluster.

The optimiser hands its population to a ``workers=`` map, which sends it to
the cluster in batches (:func:`paradyn.study.cluster.run_batches`) and
writes every design as a row, like a sweep's; the designs are numbered in
the order the optimiser asks for them. Its seed fixes every population, so a
run with ``--resume`` asks for the same designs and takes those already
written instead of evaluating them again.

The optimiser minimises a score: the goal (negated when higher is better)
for a design that meets every constraint; above any of those, by how far it
breaks them (:meth:`paradyn.study.spec.Constraint.violation`), one that
does not; above all, one that failed.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParadynError
from .cluster import run_batches, threads_of
from .designs import batch_size
from .objectives import OBJECTIVES

INFEASIBLE = 1e100
"""The score of a design that breaks its constraints by a relative amount v
is INFEASIBLE * (1 + min(v, 1e20)). Squares of the scores stay finite: the
optimiser takes their standard deviation."""
FAILED = 1e150
"""The score of a design that failed."""


def score(study, row) -> float:
    """The optimiser's score of one design's row (column name -> value); lower is better."""
    if row["status"] != "ok":
        return FAILED
    violation = sum(c.violation(float(row[c.objective])) for c in study.constraints)
    if violation > 0:
        return INFEASIBLE * (1 + min(violation, 1e20))
    value = float(row[study.goal])
    if math.isnan(value):
        return INFEASIBLE
    return -value if OBJECTIVES[study.goal].better == "higher" else value


def most_designs(study) -> int:
    """The most designs the optimiser evaluates: its population (scipy's
    ``max(5, popsize * parameters)``) times its generations plus one."""
    optimise = study.optimise
    return max(5, optimise.population * len(study.parameters)) * (optimise.generations + 1)


def optimise(study, client, plan, store, batch, earlier, progress=None):
    """Run differential evolution to its end.

    Parameters
    ----------
    study : paradyn.study.spec.Study
    client : dask.distributed.Client
    plan : paradyn.study.evaluate.Plan
    store : paradyn.study.store.Store
    batch : int or None
        Designs per batch; None: a population in about four batches per worker thread.
    earlier : dict
        The rows a killed run wrote (:meth:`~paradyn.study.store.Store.read`):
        taken instead of evaluating them again.
    progress : tqdm, optional

    Returns
    -------
    scipy.optimize.OptimizeResult
        ``message`` says why it stopped, ``nit`` the generations.

    Raises
    ------
    ParadynError
        When an earlier run asked for other designs (a different scipy).
    """
    from scipy.optimize import differential_evolution

    keys = study.keys
    done = {int(d): i for i, d in enumerate(earlier.get("design", ()))}
    scores = {}  # the bytes of a design's values -> its score
    counter = [0]

    def population(func, points):
        points = np.array(list(points), dtype=np.float64).reshape(-1, len(keys))
        designs = np.arange(counter[0], counter[0] + len(points), dtype=np.int64)
        counter[0] += len(points)
        fresh = []
        for design, point in zip(designs, points):
            row = done.get(int(design))
            if row is None:
                fresh.append(int(design))
                continue
            recorded = np.array([earlier[key][row] for key in keys])
            if not np.array_equal(recorded, point):
                raise ParadynError(f"{store.folder}: design {design} of the earlier run has other values than "
                                   "this run's optimiser asks for (another scipy?): remove the folder")
            scores[point.tobytes()] = score(study, {name: values[row] for name, values in earlier.items()})
        if fresh:
            chosen = np.isin(designs, fresh)
            size = batch or batch_size(len(fresh), threads_of(client))
            for columns in run_batches(client, plan, designs[chosen], points[chosen], size, store, progress,
                                       keep=True):
                for i in range(len(columns["design"])):
                    row = {name: values[i] for name, values in columns.items()}
                    scores[np.array([row[key] for key in keys]).tobytes()] = score(study, row)
        return [func(point) for point in points]

    def lookup(x):
        return scores[np.asarray(x, dtype=np.float64).tobytes()]

    settings = study.optimise
    return differential_evolution(
        lookup, [(p.low, p.high) for p in study.parameters], popsize=settings.population,
        maxiter=settings.generations, tol=settings.tolerance, rng=np.random.default_rng(settings.seed),
        workers=population, updating="deferred", polish=False, init="latinhypercube")
