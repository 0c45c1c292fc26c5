"""``paradyn study``: run a design study (a sweep or an optimisation) on a
Dask cluster, write every design's row as it arrives, then the best design's
config, the Pareto front and the plots."""

import importlib.util
import sys
import textwrap
import time
from dataclasses import dataclass

import numpy as np

from ..errors import ParadynError
from ..study import outcome
from ..study.designs import MAX_BATCH
from ..study.objectives import OBJECTIVES
from ..study.spec import load_study
from .common import FORMATTER, output_folder, positive_integer, say, written

_NEEDS = ("dask", "distributed", "pyarrow")

_STUDY_DESCRIPTION = f"""\
Run the design study of STUDY.toml (docs/studies.md): vary numbers of a base
config over a grid, a random or a Latin-hypercube sample ([sample]), or let
differential evolution search their ranges ([optimise]); evaluate every
design's motion (and workspace) and record its objectives:
{textwrap.fill(", ".join(OBJECTIVES), 79, initial_indent="  ", subsequent_indent="  ")}

The designs run in batches on a Dask cluster: a LocalCluster of this
machine's cores (--workers), or the running cluster of --scheduler. Files
written into the output folder (--out DIR; default: the study file's
`output`, else STUDY-out beside STUDY.toml), each whole or not at all:
  designs.parquet/  one row per design, in files of one batch each, written as
                    the batches finish: design, the parameters, the
                    objectives, feasible, status (ok, invalid, unreachable,
                    singular) and reason
  study.json        which study the folder holds (for --resume)
  best.toml         the best feasible design in the study's goal, a config
  pareto.csv        the Pareto front of the study's two pareto objectives
  objective.png     the goal (or first objective) over each parameter
  pareto.png        the front
An interrupted study keeps every finished batch; --resume continues it, --overwrite
starts it again (as a changed study must).
Needs dask, distributed and pyarrow: pip install "paradyn[study]".
"""


def add_command(commands):
    """Add ``study`` to the sub-commands of ``paradyn``."""
    study = commands.add_parser("study", help="run a design study (sweep or optimisation) on a Dask cluster",
                                description=_STUDY_DESCRIPTION, formatter_class=FORMATTER)
    study.add_argument("study", metavar="STUDY.toml", help="the study file")
    study.add_argument("--out", metavar="DIR", help="output folder (default: the study file's output)")
    study.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="run on this running Dask cluster (default: a LocalCluster)")
    study.add_argument("--workers", type=positive_integer, metavar="N",
                       help="worker processes of the LocalCluster (default: one per core)")
    study.add_argument("--batch", type=positive_integer, metavar="N",
                       help=f"designs per task (default: about four tasks per worker, at most {MAX_BATCH})")
    study.add_argument("--resume", action="store_true",
                       help="continue the study in the output folder: evaluate only the designs not yet there")
    study.add_argument("--overwrite", action="store_true",
                       help="replace the results of an earlier run (of this study or another) in the output folder")
    study.add_argument("--quiet", action="store_true", help="no progress bar nor dashboard address")
    study.set_defaults(command=study_command)


def study_command(args):
    """``paradyn study``: check everything, run the designs, write the outcome, print a summary."""
    missing = [name for name in _NEEDS if importlib.util.find_spec(name) is None]
    if missing:
        raise ParadynError(f"paradyn study needs {', '.join(missing)}: pip install \"paradyn[study]\"")
    study = load_study(args.study)
    out = output_folder(args.out) if args.out else study.output
    if args.out is None and out.exists() and not out.is_dir():
        raise ParadynError(f"{study.label}: output {out}: exists and is not a folder")
    if args.workers is not None and args.scheduler is not None:
        raise ParadynError("--workers: only for the LocalCluster, not with --scheduler")
    if args.overwrite and args.resume:
        raise ParadynError("--overwrite and --resume: give one of them (replace the earlier results, or continue them)")

    # These need the optional dependencies, now known to be there.
    from ..study.evaluate import plan_of
    from ..study.store import Store, schema_of

    plan = plan_of(study)
    store = Store(out, study.fingerprint, schema_of(plan.columns, study.keys, study.objectives))
    store.check(args.resume, args.overwrite)
    if args.overwrite:
        store.clear(OUTCOME_FILES)
    earlier = store.read() if args.resume else {}
    run = _run(args, study, plan, store, earlier)
    rows = store.read()
    files, best, front = _write_outcome(study, rows, out, store)

    done, total = len(earlier.get("design", ())), len(rows["design"])
    evaluated = total - done
    earlier_run = f" (after {done} of an earlier run)" if done else ""
    how = "connected to" if args.scheduler else "started"
    print(f"paradyn: study {study.label}: {run.searched}; {total} designs, {_counts(rows)}")
    say(f"evaluated {evaluated} designs{earlier_run} on {run.workers} worker{'s' * (run.workers != 1)} in "
        f"{run.elapsed:.2f} s ({evaluated / max(run.elapsed, 1e-9):.0f} designs/s; {how} the cluster in "
        f"{run.connecting:.1f} s)")
    if study.goal is not None:
        say(f"best in {study.goal}: " + (outcome.describe_row(study, rows, best) if best is not None
                                         else "none: no design is feasible"))
    if study.pareto is not None:
        say(f"Pareto front of {' and '.join(study.pareto)}: {len(front)} designs")
    if best is not None:
        print(f"its report: paradyn report {out / 'best.toml'} --out {out / 'best-report'}")
    for warning in outcome.constant_objectives(study, rows):
        print(f"paradyn: warning: {warning}", file=sys.stderr)
    print(f"wrote {', '.join(str(path) for path in files)}")


@dataclass
class _Run:
    searched: str  # what picked the designs, for the summary
    workers: int  # when the run began
    connecting: float  # s, to start or reach the cluster
    elapsed: float  # s, evaluating


def _run(args, study, plan, store, earlier):
    """Evaluate the designs not in `earlier` on the cluster, writing each batch to `store`."""
    from ..study import cluster
    from ..study.designs import batch_size, sample_designs
    from ..progress import progress_bar
    from ..study.optimise import most_designs, optimise

    interactive = not args.quiet and sys.stderr.isatty()
    started = time.perf_counter()
    with cluster.connect(args.scheduler, args.workers, dashboard=interactive) as client:
        connected, workers = time.perf_counter(), len(client.nthreads())
        if interactive and client.dashboard_link:
            print(f"paradyn: Dask dashboard {client.dashboard_link}", file=sys.stderr)
        written(store.create)
        if study.optimise is not None:
            progress = progress_bar(most_designs(study), "designs", interactive, done=len(earlier.get("design", ())))
            try:
                result = written(lambda: optimise(study, client, plan, store, args.batch, earlier, progress))
            finally:
                progress.close()
            searched = f"differential evolution: {result.message.rstrip('.')} after {result.nit} generations"
        else:
            values = sample_designs(study)
            designs = _left(values, earlier)
            progress = progress_bar(len(values), "designs", interactive, done=len(values) - len(designs))
            size = args.batch or batch_size(len(designs), cluster.threads_of(client))
            try:
                written(lambda: cluster.run_batches(client, plan, designs, values[designs], size, store, progress))
            finally:
                progress.close()
            searched = f"{study.sample.method} sample of {len(values)} designs"
        return _Run(searched, workers, connected - started, time.perf_counter() - connected)


OUTCOME_FILES = ("best.toml", "pareto.csv", "objective.png", "pareto.png")
"""What a study writes beside its rows (and --overwrite removes)."""


def _write_outcome(study, rows, out, store):
    """Write best.toml, pareto.csv and the plots; return the files, the best row and the front's rows."""
    from ..viz.study_plots import save_study_plots

    best = outcome.best_row(study, rows)
    front = outcome.pareto_rows(study, rows)
    files = [store.parts]
    if best is not None:
        files.append(written(lambda: outcome.write_best_config(out / "best.toml", study, rows, best)))
    if study.pareto is not None:
        files.append(written(lambda: outcome.write_pareto_csv(out / "pareto.csv", study, rows, front)))
    shown = study.goal or study.objectives[0]
    pareto = None if study.pareto is None else tuple((name, study.unit(name)) for name in study.pareto)
    files += written(lambda: save_study_plots(rows, study.keys, (shown, study.unit(shown)), out, best=best,
                                              pareto=pareto, front=front, title=study.label))
    return files, best, front


def _left(values, earlier):
    """The designs (row numbers of `values`) that the earlier run did not finish."""
    finished = np.zeros(len(values), dtype=bool)
    finished[earlier.get("design", np.zeros(0, dtype=np.int64))] = True
    return np.flatnonzero(~finished)


def _counts(rows):
    """``180 measured (150 feasible), 20 failed (15 unreachable, 5 singular)``."""
    status = rows["status"]
    failed = {name: int(np.count_nonzero(status == name)) for name in ("invalid", "unreachable", "singular")}
    text = f"{int(np.count_nonzero(status == 'ok'))} measured ({int(np.count_nonzero(rows['feasible']))} feasible)"
    if sum(failed.values()):
        text += f", {sum(failed.values())} failed ({', '.join(f'{n} {name}' for name, n in failed.items() if n)})"
    return text
