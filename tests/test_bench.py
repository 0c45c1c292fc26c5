"""bench/bench.py --quick runs, checks Pinocchio's forces and MuJoCo's
simulation against paradyn's on the way, and ends with its JSON line: a
smoke test of the benchmarks (no timing is checked). And bench.py refuses a
C++ benchmark whose Gough–Stewart platform is not the preset's."""

import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import paradyn

BENCH = pathlib.Path(__file__).resolve().parents[1] / "bench"
KEYS = ("py_batch_ns_1e3", "py_batch_ns_1e5", "py_batch_ns_1e6", "py_batch_all_ns_1e5", "py_single_us",
        "pinocchio_ns", "ratio_vs_pinocchio", "batch_1e6_peak_mb", "batch_1e6_all_peak_mb", "threads_speedup_2",
        "py_batch_stewart_ns_1e5", "pinocchio_stewart_ns", "pinocchio_stewart_one_core_ns",
        "ratio_vs_pinocchio_stewart", "mujoco_step_ns", "mujoco_stewart_step_ns", "py_regressor_ns",
        "py_regressor_stewart_ns", "identification_paper_s", "identification_stewart_s", "import_s", "cli_help_s",
        "run_example_s", "py_single_stewart_us", "py_batch_one_us")


def test_quick_benchmark_ends_with_its_json():
    run = subprocess.run([sys.executable, str(BENCH / "bench.py"), "--quick"], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr
    result = json.loads(run.stdout.splitlines()[-1])
    assert result["quick"] is True
    for key in KEYS:
        assert result[key] > 0 and math.isfinite(result[key]), key
    assert result["core_build"] in ("_core_baseline", "_core_x86_64_v3", "_core_x86_64_v4")


@pytest.fixture(scope="module")
def bench():
    sys.path.insert(0, str(BENCH))
    import bench as module

    return module


def member_check(robot, relative_error=0.0):
    """bench_core's check of a member as its preset's own forces would give it,
    one of them off by `relative_error` of the largest."""
    k = len(robot.home)
    q = robot.home + np.array([0.03, -0.02, 0.04, 0.05, -0.04, 0.06])[:k]
    qd, qdd = np.array([0.3, -0.2, 0.1, 0.4, -0.5, 0.6])[:k], np.array([-1.0, 0.8, 1.5, -0.7, 1.2, -0.9])[:k]
    force = robot.evaluate(q[None], qd[None], qdd[None], outputs=("force",)).force[0]
    force[-1] += relative_error * np.abs(force).max()
    return {"q": q.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist(), "force": force.tolist()}


@pytest.mark.parametrize("prefix", ["stewart", "rus_stewart", "delta"])
def test_bench_core_must_time_the_preset(bench, prefix):
    robot = paradyn.Robot.from_config(bench.CPP_MEMBERS[prefix])
    bench.check_same_member({f"{prefix}_check": member_check(robot, 0.5e-12)}, prefix, "bench-native")
    for wrong in ({f"{prefix}_check": member_check(robot, 2e-12)}, {}):
        with pytest.raises(SystemExit, match=r"^bench: .*bench-native"):
            bench.check_same_member(wrong, prefix, "bench-native")

