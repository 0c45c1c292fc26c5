"""``paradyn study`` on Dask clusters: the same bits on one worker, on two
workers of a LocalCluster and on a cluster of separate processes; a design
that fails is a row with its reason; a worker killed mid-study and a study
killed mid-way lose no finished design; the Parquet rows, the progress bar
and the dashboard address."""

import fcntl
import json
import os
import pty
import re
import signal
import struct
import subprocess
import sys
import termios
import time

import numpy as np
import pyarrow.parquet as pq
import pytest

import paradyn
import paradyn.progress
from paradyn.cli import main
from paradyn.runner import MotionSource
from paradyn.study.designs import sample_designs
from paradyn.study.evaluate import evaluate_batch, plan_of
from paradyn.study.spec import load_study, with_values
from paradyn.study.store import Store, schema_of
from study_clusters import FAILING, SeparateCluster, environment, write_study

COLUMNS = ("design", "trajectory.alpha1_amplitude", "trajectory.z_amplitude", "leg.*.rod.mass",
           "limits.singularity_condition", "peak_force", "peak_power", "worst_singularity", "limit_violations",
           "feasible", "status", "reason")


def read_rows(out, study):
    """The rows of a study's output folder, by design."""
    plan = plan_of(study)
    return Store(out, study.fingerprint, schema_of(plan.columns, study.keys, study.objectives)).read()


def reference(study):
    """Every design of the study evaluated here, in this process, without Dask."""
    values = sample_designs(study)
    return evaluate_batch(plan_of(study), np.arange(len(values)), values)


def assert_same_bits(rows, expected):
    """Equal columns, floats bit for bit (NaN included)."""
    assert list(rows) == list(expected)
    for name, column in expected.items():
        got = rows[name]
        if column.dtype.kind == "f":
            assert got.dtype == np.float64 and np.array_equal(got.view(np.uint64), column.view(np.uint64)), name
        else:
            assert got.tolist() == column.tolist(), name


@pytest.fixture(scope="module")
def failing(tmp_path_factory):
    """The FAILING study and its rows evaluated in this process."""
    folder = tmp_path_factory.mktemp("failing")
    study = load_study(write_study(folder, FAILING))
    return study, reference(study)


@pytest.fixture(scope="module")
def separate(tmp_path_factory):
    """A scheduler and two workers, separate processes on loopback."""
    with SeparateCluster(tmp_path_factory.mktemp("cluster")) as cluster:
        yield cluster


def test_the_reference_has_every_kind_of_design(failing):
    study, expected = failing
    assert study.keys + study.objectives == COLUMNS[1:9]
    assert expected["status"].tolist().count("ok") == 5
    assert sorted(set(expected["status"])) == ["invalid", "ok", "singular", "unreachable"]
    assert np.count_nonzero(expected["feasible"]) == 3


@pytest.mark.parametrize("how", [["--workers", "2", "--batch", "3"], "separate"],
                         ids=["2 workers of a LocalCluster", "separate processes"])
def test_a_study_gives_the_same_bits_on_any_cluster(tmp_path, failing, how, request, capsys):
    study, expected = failing
    if how == "separate":
        how = ["--scheduler", request.getfixturevalue("separate").address, "--batch", "5"]
    out = tmp_path / "out"
    assert main(["study", str(study.label), "--out", str(out), "--quiet", *how]) == 0, capsys.readouterr().err
    assert_same_bits(read_rows(out, study), expected)
    printed = capsys.readouterr().out
    assert "16 designs, 5 measured (3 feasible), 11 failed (8 invalid, 1 unreachable, 2 singular)" in printed


def test_the_progress_bar_counts_every_design_and_the_failed_ones(tmp_path, failing, monkeypatch):
    study, _ = failing
    bars = []

    class Bar:
        def __init__(self, total, unit, enabled, done=0):
            self.n, self.total, self.unit, self.postfix = done, total, unit, ""
            bars.append(self)

        def update(self, n):
            self.n += n

        def set_postfix_str(self, text, refresh=True):
            self.postfix = text

        def close(self):
            pass

    monkeypatch.setattr(paradyn.progress, "progress_bar", Bar)
    assert main(["study", str(study.label), "--out", str(tmp_path / "out"), "--quiet", "--workers", "1",
                 "--batch", "3"]) == 0
    assert [(bar.n, bar.total, bar.unit, bar.postfix) for bar in bars] == [(16, 16, "designs", "11 failed")]


def test_a_failed_design_is_a_row_with_its_reason_as_the_model_gives_it(failing):
    study, expected = failing
    values = sample_designs(study)
    for design, point in enumerate(values):
        document = with_values(study.base_document, zip(study.parameters, point))
        try:
            config = paradyn.config_from_document(document, label=f"design {design}")
            robot = paradyn.Robot.from_config(config)
            robot.run(MotionSource(config.trajectory, robot).whole())
            status, reason = "ok", ""
        except paradyn.SingularityError as error:
            status, reason = "singular", f"design {design}: {error}"
        except paradyn.PoseError as error:
            status, reason = "unreachable", f"design {design}: {error}"
        except paradyn.ConfigError as error:
            status, reason = "invalid", str(error)
        assert (expected["status"][design], expected["reason"][design]) == (status, reason)
        measured = [expected[name][design] for name in study.objectives]
        assert np.isnan(measured).all() != (status == "ok")
    assert "leg.A.rod.mass must not be negative" in expected["reason"][2]
    assert "out of the rod's reach" in expected["reason"][12]
    assert "singularity measure" in expected["reason"][9]


def test_the_rows_are_a_parquet_dataset_of_one_file_per_batch(tmp_path, failing, separate):
    study, expected = failing
    out = tmp_path / "out"
    assert main(["study", str(study.label), "--out", str(out), "--quiet", "--scheduler", separate.address,
                 "--batch", "4"]) == 0
    table = pq.read_table(out / "designs.parquet")
    assert table.num_rows == 16 and tuple(table.column_names) == COLUMNS
    assert sorted(path.name for path in (out / "designs.parquet").iterdir()) == [
        f"part-{i:06d}.parquet" for i in range(4)]
    assert sorted(table.column("design").to_pylist()) == list(range(16))
    assert {path.name for path in out.iterdir()} == {"designs.parquet", "study.json", "best.toml",
                                                     "objective.png"}


LONG = """\
base = "paper.toml"
objectives = ["peak_power", "peak_force"]

[[parameter]]
key = "platform.mass"
range = [2.0, 12.0]
points = 40
"""
"""40 designs of the paper's robot, each a motion of 20001 samples (about 0.05 s)."""


def long_study(folder):
    path = write_study(folder, LONG, base="paper.toml")
    base = folder / "paper.toml"
    base.write_text(base.read_text(encoding="utf-8").replace("samples = 301 ", "samples = 20001"), encoding="utf-8")
    return load_study(path)


def parts_of(out):
    folder = out / "designs.parquet"
    return sorted(folder.glob("part-*.parquet")) if folder.is_dir() else []


def start_study(study, out, *options):
    return subprocess.Popen([sys.executable, "-m", "paradyn", "study", str(study.label), "--out", str(out),
                             "--quiet", *options], env=environment(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def wait_for_parts(out, count, process, timeout=60):
    """Wait until `out` holds `count` part files; return their bytes by name."""
    deadline = time.monotonic() + timeout
    while len(parts_of(out)) < count:
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "no results in time"
        time.sleep(0.02)
    return {path.name: path.read_bytes() for path in parts_of(out)}


def some_rows(study, designs):
    """The rows of `designs` evaluated here."""
    values = sample_designs(study)[designs]
    return evaluate_batch(plan_of(study), designs, values)


def test_a_worker_killed_mid_study_loses_no_finished_design(tmp_path):
    study = long_study(tmp_path)
    out = tmp_path / "out"
    with SeparateCluster(tmp_path) as cluster:
        process = start_study(study, out, "--scheduler", cluster.address, "--batch", "2")
        before = wait_for_parts(out, 3, process)
        cluster.workers[0].send_signal(signal.SIGKILL)
        cluster.workers[0].wait()
        stdout, stderr = process.communicate(timeout=120)
        assert process.returncode == 0, stderr
    assert len(before) < 20, "the study was over before the worker was killed"
    for name, content in before.items():
        assert (out / "designs.parquet" / name).read_bytes() == content
    rows = read_rows(out, study)
    assert rows["design"].tolist() == list(range(40))  # every design, once
    designs = np.arange(0, 40, 8)
    assert_same_bits({name: rows[name][designs] for name in rows}, some_rows(study, designs))
    assert "40 designs, 40 measured" in stdout and "on 2 workers" in stdout


def test_a_killed_study_keeps_what_it_finished_and_resume_completes_it(tmp_path, separate):
    study = long_study(tmp_path)
    out = tmp_path / "out"
    process = start_study(study, out, "--scheduler", separate.address, "--batch", "2")
    before = wait_for_parts(out, 3, process)
    process.send_signal(signal.SIGKILL)
    process.communicate()
    finished = read_rows(out, study)  # readable after a kill
    assert 6 <= len(finished["design"]) < 40
    assert len(set(finished["design"].tolist())) == len(finished["design"])

    again = start_study(study, out, "--scheduler", separate.address)
    _, stderr = again.communicate(timeout=60)
    assert again.returncode == 2 and "holds the results of an earlier run of this study: --resume" in stderr
    resumed = start_study(study, out, "--scheduler", separate.address, "--batch", "4", "--resume")
    stdout, stderr = resumed.communicate(timeout=120)
    assert resumed.returncode == 0, stderr
    assert f"(after {len(finished['design'])} of an earlier run)" in stdout
    for name, content in before.items():
        assert (out / "designs.parquet" / name).read_bytes() == content
    rows = read_rows(out, study)
    assert rows["design"].tolist() == list(range(40))
    kept = np.isin(rows["design"], finished["design"])
    assert_same_bits({name: rows[name][kept] for name in rows}, finished)
    designs = np.arange(3, 40, 8)
    assert_same_bits({name: rows[name][designs] for name in rows}, some_rows(study, designs))


def test_another_study_in_the_folder_is_refused(tmp_path, failing, separate, capsys):
    study, _ = failing
    out = tmp_path / "out"
    assert main(["study", str(study.label), "--out", str(out), "--quiet", "--scheduler", separate.address]) == 0
    other = write_study(tmp_path / "other", FAILING.replace("max = 200", "max = 100"))
    before = sorted(path.name for path in (out / "designs.parquet").iterdir())
    capsys.readouterr()
    assert main(["study", str(other), "--out", str(out), "--quiet", "--resume", "--scheduler",
                 separate.address]) == 2
    assert "holds the results of another study" in capsys.readouterr().err
    assert sorted(path.name for path in (out / "designs.parquet").iterdir()) == before


def test_a_changed_study_overwrites_its_folder_on_request(tmp_path, failing, separate, capsys):
    study, _ = failing
    out = tmp_path / "out"
    (tmp_path / "out").mkdir()
    (out / "notes.txt").write_text("mine")  # not the study's: kept
    assert main(["study", str(study.label), "--out", str(out), "--quiet", "--scheduler", separate.address]) == 0
    changed = write_study(tmp_path / "changed", FAILING.replace("max = 200", "max = 100"))
    capsys.readouterr()
    assert main(["study", str(changed), "--out", str(out), "--quiet", "--scheduler", separate.address]) == 2
    assert "--overwrite replaces them" in capsys.readouterr().err
    assert main(["study", str(changed), "--out", str(out), "--quiet", "--overwrite", "--resume"]) == 2
    assert "--overwrite and --resume: give one of them" in capsys.readouterr().err
    assert main(["study", str(changed), "--out", str(out), "--quiet", "--overwrite", "--scheduler",
                 separate.address]) == 0
    assert json.loads((out / "study.json").read_text())["fingerprint"] == load_study(changed).fingerprint
    assert (out / "notes.txt").read_text() == "mine"
    # and the folder now holds the changed study's rows alone: a resume of it has nothing left to do
    assert main(["study", str(changed), "--out", str(out), "--quiet", "--resume", "--scheduler",
                 separate.address]) == 0
    assert "evaluated 0 designs" in capsys.readouterr().out


def test_an_unreachable_scheduler_is_one_line_and_nothing_is_written(tmp_path, failing, capsys):
    study, _ = failing
    out = tmp_path / "out"
    assert main(["study", str(study.label), "--out", str(out), "--scheduler", "tcp://127.0.0.1:9"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("paradyn: error: --scheduler tcp://127.0.0.1:9: cannot connect") and err.count("\n") == 1
    assert not out.exists()


def test_without_its_dependencies_the_command_says_what_to_install(tmp_path, failing, monkeypatch, capsys):
    study, _ = failing
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "pyarrow" else real(name, *a))
    assert main(["study", str(study.label), "--out", str(tmp_path / "out")]) == 2
    assert capsys.readouterr().err == 'paradyn: error: paradyn study needs pyarrow: pip install "paradyn[study]"\n'
    assert not (tmp_path / "out").exists()


def test_on_one_worker_the_same_bits_and_on_a_terminal_the_dashboard_and_a_progress_bar(tmp_path, failing):
    study, expected = failing
    out = tmp_path / "out"
    controller, terminal = pty.openpty()
    fcntl.ioctl(terminal, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # a terminal's 100 columns
    process = subprocess.Popen([sys.executable, "-m", "paradyn", "study", str(study.label), "--out", str(out),
                                "--workers", "1", "--batch", "1"], env=environment(), stdout=subprocess.PIPE,
                               stderr=terminal, text=True)
    os.close(terminal)
    screen = b""
    while True:
        try:
            chunk = os.read(controller, 65536)
        except OSError:  # the terminal's other end is closed: all read
            break
        if not chunk:
            break
        screen += chunk
    os.close(controller)
    stdout, _ = process.communicate(timeout=120)
    assert process.returncode == 0, screen
    assert_same_bits(read_rows(out, study), expected)
    text = screen.decode()
    assert "paradyn: Dask dashboard http://" in text
    assert re.search(r"\r.*\| \d+/16 designs", text)
    assert "16 designs, 5 measured (3 feasible)" in stdout and "on 1 worker in" in stdout
