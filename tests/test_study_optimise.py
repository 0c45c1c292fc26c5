"""``[optimise]``, the best design and the Pareto front: differential
evolution on the cluster improves on its first population under the
constraints; best.toml is a config that gives the recorded numbers; the front
is every feasible design no other beats in both objectives; an interrupted
optimisation resumes to the same designs; the plots."""

import logging
import math
import tomllib
import types

import numpy as np
import pytest
from dask.distributed import LocalCluster
from PIL import Image

import paradyn
from paradyn.cli import main
from paradyn.io.toml_writer import dumps
from paradyn.runner import MotionSource
from paradyn.study.designs import MAX_BATCH, batch_size
from paradyn.study.evaluate import plan_of
from paradyn.study.optimise import FAILED, INFEASIBLE, most_designs, optimise, score
from paradyn.study.outcome import best_row, pareto_rows
from paradyn.study.spec import load_study
from paradyn.study.store import Store, schema_of
from study_clusters import EXAMPLES, write_study

STUDY = """\
base = "paper.toml"
objectives = ["peak_power", "peak_force", "worst_singularity"]
goal = "peak_power"
pareto = ["peak_power", "worst_singularity"]

[optimise]
population = 5
generations = 6
seed = 2

[[parameter]]
key = "platform.mass"
range = [2.0, 12.0]

[[parameter]]
key = "geometry.base_radius"
range = [0.6, 2.2]

[[constraint]]
objective = "peak_force"
max = 120.0

[[constraint]]
objective = "worst_singularity"
max = 1.3
"""


@pytest.fixture(scope="module")
def scheduler():
    """A LocalCluster of two worker threads in this process."""
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None,
                      silence_logs=logging.ERROR) as local:
        yield local.scheduler_address


def rows_of(study, out):
    plan = plan_of(study)
    return Store(out, study.fingerprint, schema_of(plan.columns, study.keys, study.objectives)).read()


@pytest.fixture(scope="module")
def optimised(tmp_path_factory, scheduler):
    """The study optimised without interruption: (study, its output folder, its rows, what it printed)."""
    folder = tmp_path_factory.mktemp("optimise")
    study = load_study(write_study(folder, STUDY, base="paper.toml"))
    out = folder / "out"
    import contextlib
    import io

    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        assert main(["study", study.label, "--out", str(out), "--quiet", "--scheduler", scheduler]) == 0
    return study, out, rows_of(study, out), printed.getvalue()


def test_differential_evolution_improves_on_its_first_population_within_the_constraints(optimised):
    study, out, rows, printed = optimised
    population = 2 * 5
    assert rows["design"].tolist() == list(range(len(rows["design"])))
    assert population * 2 < len(rows["design"]) <= most_designs(study) == population * 7
    feasible = rows["feasible"]
    assert feasible.any() and not feasible.all()  # the constraints bite
    assert np.all(feasible == ((rows["peak_force"] <= 120.0) & (rows["worst_singularity"] <= 1.3)))
    best = best_row(study, rows)
    assert rows["peak_power"][best] == rows["peak_power"][feasible].min()
    first = rows["peak_power"][:population][feasible[:population]]
    assert rows["peak_power"][best] < first.min()
    assert "differential evolution:" in printed and f"best in peak_power: design {rows['design'][best]}:" in printed


def test_the_best_design_is_a_config_that_gives_its_recorded_numbers(optimised):
    study, out, rows, _ = optimised
    best = best_row(study, rows)
    config = paradyn.load_config(out / "best.toml")
    robot = paradyn.Robot.from_config(config)
    res = robot.run(MotionSource(config.trajectory, robot).whole())
    # The study's batch of actuator outputs goes in packs of samples: its
    # numbers are a run's of every output to round-off (docs/python-api.md).
    assert np.abs(res.power).max() == pytest.approx(rows["peak_power"][best], rel=1e-12)
    assert np.abs(res.force).max() == pytest.approx(rows["peak_force"][best], rel=1e-12)
    document = tomllib.loads((out / "best.toml").read_text(encoding="utf-8"))
    assert document["platform"]["mass"] == rows["platform.mass"][best]
    assert document["geometry"]["base_radius"] == rows["geometry.base_radius"][best]
    base = tomllib.loads((EXAMPLES / "paper.toml").read_text(encoding="utf-8"))
    document["platform"]["mass"] = base["platform"]["mass"]
    del document["geometry"]["base_radius"]  # commented out in the base: derived
    assert document == base
    text = (out / "best.toml").read_text(encoding="utf-8")
    assert text.startswith(f"# Design {rows['design'][best]} of the study {study.label}: the lowest peak_power")


def dominated(a, b, i):
    """Whether some design beats design i in both (at least as good in each, better in one)."""
    return bool(np.any((a <= a[i]) & (b <= b[i]) & ((a < a[i]) | (b < b[i]))))


def test_the_pareto_front_is_every_feasible_design_no_other_beats(optimised):
    study, out, rows, _ = optimised
    feasible = np.flatnonzero(rows["feasible"])
    a, b = rows["peak_power"][feasible], rows["worst_singularity"][feasible]
    expected = sorted(int(rows["design"][feasible[i]]) for i in range(len(feasible)) if not dominated(a, b, i))
    lines = (out / "pareto.csv").read_text(encoding="utf-8").splitlines()
    assert lines[0] == "design,platform.mass,geometry.base_radius,peak_power,worst_singularity"
    front = [[float(x) for x in line.split(",")] for line in lines[1:]]
    assert sorted(int(row[0]) for row in front) == expected and len(expected) >= 2
    assert [row[3] for row in front] == sorted(row[3] for row in front)
    for row in front:
        design = int(row[0])
        assert row[1:] == [rows[name][design] for name in ("platform.mass", "geometry.base_radius",
                                                              "peak_power", "worst_singularity")]


def test_an_interrupted_optimisation_resumes_to_the_same_designs(tmp_path, optimised, scheduler):
    study, _, expected, _ = optimised
    study = load_study(write_study(tmp_path, STUDY, base="paper.toml"))
    out = tmp_path / "out"
    plan = plan_of(study)

    class Interrupted(Store):
        """Ctrl-C after four batches: the first population and part of the second."""

        def append(self, columns):
            if self._next == 4:
                raise KeyboardInterrupt
            return super().append(columns)

    store = Interrupted(out, study.fingerprint, schema_of(plan.columns, study.keys, study.objectives))
    store.check(resume=False)
    store.create()
    from dask.distributed import Client

    with Client(scheduler) as client, pytest.raises(KeyboardInterrupt):
        optimise(study, client, plan, store, 4, {})
    assert len(rows_of(study, out)["design"]) == 14
    assert main(["study", study.label, "--out", str(out), "--quiet", "--scheduler", scheduler, "--resume"]) == 0
    rows = rows_of(study, out)
    for name, column in expected.items():
        assert np.array_equal(rows[name], column) if column.dtype.kind != "f" else \
            np.array_equal(rows[name].view(np.uint64), column.view(np.uint64)), name


def test_the_plots_are_images_of_the_study(optimised):
    _, out, _, _ = optimised
    for name, size in (("objective.png", (960, 444)), ("pareto.png", (768, 600))):
        with Image.open(out / name) as image:
            assert image.format == "PNG" and image.size == size, name


def test_scores_rank_feasible_then_infeasible_by_violation_then_failed():
    study = types.SimpleNamespace(goal="workspace_volume", constraints=load_constraints())
    row = {"status": "ok", "workspace_volume": 2.0, "peak_force": 50.0}
    assert score(study, row) == -2.0  # higher is better: negated
    assert score(study, {**row, "workspace_volume": 3.0}) < score(study, row)
    slightly = score(study, {**row, "peak_force": 101.0})
    assert INFEASIBLE < slightly < score(study, {**row, "peak_force": 150.0}) < FAILED
    assert score(study, {**row, "peak_force": math.nan}) < FAILED
    assert score(study, {**row, "status": "singular"}) == FAILED
    assert math.isfinite(FAILED ** 2 * 100)  # the optimiser squares the scores


def load_constraints():
    from paradyn.study.spec import Constraint

    return (Constraint("peak_force", None, 100.0),)


def test_best_and_pareto_follow_each_objective_s_better_side_and_break_ties_by_design():
    study = types.SimpleNamespace(goal="workspace_volume", pareto=("peak_power", "workspace_volume"))
    rows = {"design": np.arange(6), "feasible": np.array([True, True, True, True, False, True]),
            "peak_power": np.array([1.0, 2.0, 3.0, 2.0, 0.5, 1.0]),
            "workspace_volume": np.array([1.0, 3.0, 4.0, 2.0, 9.0, 1.0])}
    assert best_row(study, rows) == 2  # the largest volume; design 4 is not feasible
    assert pareto_rows(study, rows).tolist() == [0, 1, 2]  # 3 is beaten by 1; 5 equals 0, a later number
    assert best_row(types.SimpleNamespace(goal=None), rows) is None
    assert best_row(study, {**rows, "feasible": np.zeros(6, dtype=bool)}) is None


@pytest.mark.parametrize("path", sorted(EXAMPLES.rglob("*.toml")), ids=lambda p: p.name)
def test_a_written_document_reads_back_equal(path):
    document = tomllib.loads(path.read_text(encoding="utf-8"))
    assert tomllib.loads(dumps(document, header=["a comment"])) == document


def test_the_writer_heads_the_document_with_its_comment_and_keeps_every_float():
    document = {"odd key": "a \"quoted\"\nline", "x": [0.1, 1e-300, -0.0, 2.5e300, 3], "on": True,
                "t": {"inline": {"a": 1.0}, "list": [[1.0, 2.0], [3.0, 4.0]]}, "leg": [{"name": "A"}, {"name": "B"}]}
    text = dumps(document, header=["first line", "second line"])
    assert tomllib.loads(text) == document
    assert text.startswith("# first line\n# second line\n\n")
    assert repr(tomllib.loads(text)["x"][2]) == "-0.0"


def test_a_sweep_without_goal_draws_its_first_objective_and_writes_no_best(tmp_path, scheduler, capsys):
    text = STUDY.replace('goal = "peak_power"\n', "").replace('pareto = ["peak_power", "worst_singularity"]\n', "")
    text = text.replace("[optimise]\npopulation = 5\ngenerations = 6\nseed = 2\n", '[sample]\nmethod = "random"\n'
                        "designs = 6\n")
    study = load_study(write_study(tmp_path, text, base="paper.toml"))
    assert main(["study", study.label, "--out", str(tmp_path / "out"), "--quiet", "--scheduler", scheduler]) == 0
    assert sorted(path.name for path in (tmp_path / "out").iterdir()) == ["designs.parquet", "objective.png",
                                                                          "study.json"]
    assert "best in" not in capsys.readouterr().out


def test_the_batches_are_about_four_per_worker_thread():
    assert batch_size(80, 2) == 10
    assert batch_size(81, 2) == 11
    assert batch_size(3, 2) == 1
    assert batch_size(10**7, 100) == MAX_BATCH
