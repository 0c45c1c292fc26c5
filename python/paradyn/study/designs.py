"""The designs of a ``[sample]``: one row of parameter values per design,
in a fixed order, the same on every run of the same study file; and how
many go to a worker at once."""

import math

import numpy as np

from ..arrays import grid_points
from .spec import Study


def sample_designs(study: Study) -> np.ndarray:
    """The parameter values of every design of the study's ``[sample]``.

    ``grid``: every combination of the parameters' grids, the first parameter
    varying slowest; ``random``: uniform in each range (an equally likely
    item of a list), from numpy's default generator seeded with
    ``sample.seed``; ``lhs``: a Latin hypercube of scipy.stats.qmc with that
    seed, scaled the same way.

    Returns
    -------
    ndarray, shape (designs, parameters)
        Row i is design i, columns in the order of ``study.parameters``.
    """
    sample, parameters = study.sample, study.parameters
    if sample.method == "grid":
        axes = [parameter.grid() for parameter in parameters]
        return grid_points(axes)
    if sample.method == "random":
        unit = np.random.default_rng(sample.seed).random((sample.designs, len(parameters)))
    else:
        from scipy.stats import qmc

        unit = qmc.LatinHypercube(d=len(parameters), rng=np.random.default_rng(sample.seed)).random(sample.designs)
    return np.column_stack([parameter.scaled(unit[:, j]) for j, parameter in enumerate(parameters)])


MAX_BATCH = 1024
"""The most designs in one batch when the batch size is not given: about a
second of work on a worker for the paper's motion, and one Parquet file of a
few milliseconds' writing on the client, which then keeps up with hundreds
of workers (docs/performance.md)."""


def batch_size(designs: int, threads: int) -> int:
    """Designs per batch when not given: about four batches per worker
    thread (so that a slow batch or a lost worker balances out), at most
    :data:`MAX_BATCH`."""
    return max(1, min(MAX_BATCH, math.ceil(designs / (4 * threads))))
