"""bench/bench.py --quick runs, checks Pinocchio's forces against paradyn's on
the way, and ends with its JSON line: a smoke test of the benchmarks (no
timing is checked)."""

import json
import pathlib
import subprocess
import sys

KEYS = ("py_batch_ns_1e3", "py_batch_ns_1e5", "py_batch_ns_1e6", "py_batch_all_ns_1e5", "py_single_us",
        "pinocchio_ns", "ratio_vs_pinocchio", "batch_1e6_peak_mb", "batch_1e6_all_peak_mb", "threads_speedup_2")


def test_quick_benchmark_ends_with_its_json():
    script = pathlib.Path(__file__).resolve().parents[1] / "bench" / "bench.py"
    run = subprocess.run([sys.executable, str(script), "--quick"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    result = json.loads(run.stdout.splitlines()[-1])
    assert result["quick"] is True
    for key in KEYS:
        assert result[key] > 0, key
    assert result["core_build"] in ("_core_baseline", "_core_x86_64_v3", "_core_x86_64_v4")
