"""Run batches of designs on a Dask cluster: a ``LocalCluster`` of this
machine's cores, or an existing cluster by its scheduler's address.

Designs go out in batches (one task evaluates many designs through the C++
batch path), a bounded number at a time; each batch's rows are written to
the :class:`~paradyn.study.store.Store` as soon as it arrives, in whatever
order batches finish. A worker that dies takes no finished batch with it:
Dask runs its unfinished tasks again on the others.
"""

from __future__ import annotations

import contextlib
import importlib
import logging
import os
import socket
import warnings

import numpy as np
from dask.distributed import Client, LocalCluster, as_completed

from ..errors import ParadynError
from .evaluate import evaluate_batch

@contextlib.contextmanager
def connect(scheduler=None, workers=None, dashboard=False):
    """A Dask client: of a new LocalCluster, or of the cluster at `scheduler`.

    Parameters
    ----------
    scheduler : str, optional
        ``tcp://HOST:PORT`` of a running scheduler; None: start a LocalCluster.
    workers : int, optional
        The LocalCluster's worker processes, one thread each; default one per core.
    dashboard : bool
        Serve the LocalCluster's dashboard (``Client.dashboard_link``).

    Raises
    ------
    ParadynError
        When the scheduler cannot be reached, naming it.
    """
    if scheduler is not None:
        try:
            _probe(scheduler)
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as error:
            raise ParadynError(f"--scheduler {scheduler}: cannot connect: {error}") from None
        with client:
            yield client
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "port 8787 is already in use": it takes another
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=":8787" if dashboard else None, silence_logs=logging.ERROR)
    with cluster, Client(cluster) as client:
        client.run(importlib.import_module, evaluate_batch.__module__)  # before the clock of the first batch
        yield client


def _probe(scheduler):
    """Fail at once when nothing listens at a ``tcp://HOST:PORT`` (the client would retry until its timeout)."""
    scheme, _, location = scheduler.rpartition("://")
    if scheme == "tcp":
        host, _, port = location.rpartition(":")
        with socket.create_connection((host.strip("[]"), int(port)), timeout=10):
            pass


def threads_of(client) -> int:
    """The worker threads of the client's cluster (at least 1)."""
    return max(1, sum(client.nthreads().values()))


def run_batches(client, plan, designs, values, size, store, progress=None, keep=False):
    """Evaluate designs on the cluster in batches of `size`, writing each
    batch to `store` as it arrives.

    Parameters
    ----------
    client : dask.distributed.Client
    plan : paradyn.study.evaluate.Plan
    designs : ndarray of int, shape (N,)
    values : ndarray, shape (N, parameters)
    size : int
    store : paradyn.study.store.Store
    progress : tqdm, optional
        The bar of :func:`paradyn.progress.progress_bar`.
    keep : bool
        Return the rows evaluated (for the optimiser's population).

    Returns
    -------
    list of dict
        With `keep`, every batch's columns, in the order they arrived; else empty.
    """
    starts = iter(range(0, len(designs), size))
    window = 2 * threads_of(client) + 2
    running = as_completed()
    kept = []
    failed = 0

    def submit():
        start = next(starts, None)
        if start is not None:
            running.add(client.submit(evaluate_batch, plan, designs[start:start + size],
                                      values[start:start + size], pure=False))

    for _ in range(window):
        submit()
    try:
        for future in running:
            columns = future.result()
            future.release()
            store.append(columns)
            if keep:
                kept.append(columns)
            if progress is not None:
                failed += int(np.count_nonzero(columns["status"] != "ok"))
                progress.set_postfix_str(f"{failed} failed", refresh=False)
                progress.update(len(columns["design"]))
            submit()
    except BaseException:
        client.cancel(list(running.futures))
        raise
    return kept
