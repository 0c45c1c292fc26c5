"""The builds of the C++ core (any x86-64 CPU, x86-64-v3, x86-64-v4) and the
large output buffers."""

import importlib
import json
import os
import pathlib
import subprocess
import sys

import numpy as np

from paradyn import _core, _core_baseline
from conftest import random_motion

# Run in a child process with PARADYN_CORE=baseline: the same random batches.
BATCHES = """
import json, sys
import numpy as np
sys.path.insert(0, {tests!r})
import paradyn
from conftest import random_motion, random_parameters
rng = np.random.default_rng(11)
out = {{"build": paradyn._core.build}}
for k in range(3):
    robot = paradyn.Robot(**random_parameters(rng))
    q, qd, qdd = random_motion(rng, robot.home_height, 500)
    for method in ("virtual_powers", "newton_euler"):
        res = robot.evaluate(q, qd, qdd, method=method)
        out[f"{{k}}-{{method}}"] = {{name: np.asarray(a).tolist() for name, a in res.items()}}
print(json.dumps(out))
"""


def batches(env):
    code = BATCHES.format(tests=os.path.dirname(__file__))
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def runnable_builds():
    """The builds of the extension installed here that this CPU runs, fastest first."""
    builds = []
    for name, level in (("x86_64_v4", 4), ("x86_64_v3", 3)):
        if not _core_baseline.cpu_has_x86_64_level(level):
            continue  # importing it could already use instructions this CPU lacks
        try:
            importlib.import_module(f"paradyn._core_{name}")
        except ImportError:
            continue
        builds.append(name)
    return builds + ["baseline"]


def test_the_core_in_use_is_the_fastest_build_this_cpu_runs():
    assert _core.build == "_core_" + runnable_builds()[0]


def test_every_build_gives_the_baseline_results_to_round_off():
    env = dict(os.environ)
    baseline = batches(dict(env, PARADYN_CORE="baseline"))
    assert baseline.pop("build") == "_core_baseline"
    for build in runnable_builds()[:-1]:
        results = batches(dict(env, PARADYN_CORE=build))
        assert results.pop("build") == "_core_" + build
        for key, arrays in baseline.items():
            for name, values in arrays.items():
                ours, theirs = np.array(results[key][name]), np.array(values)
                # FMA contraction rounds differently; the Jacobian's
                # condition number amplifies it.
                scale = max(1.0, np.abs(theirs).max())
                assert np.abs(ours - theirs).max() <= 1e-10 * scale, (build, key, name)


# In a child process per build: every preset's batch of the outputs that go
# through the stages in packs of samples (core/src/batch.cpp), against the
# same samples one at a time (asked with ball_joint, which packs do not give).
PACKS = """
import json
import numpy as np
import paradyn
names = ("stroke", "stroke_rate", "stroke_accel", "force", "power", "jacobian", "jacobian_cond", "leg_cond")
worst = {{}}
for path in {presets!r}:
    robot = paradyn.Robot.from_config(path)
    rng = np.random.default_rng(5)
    q = robot.home + rng.uniform(-0.02, 0.02, (203, len(robot.home)))
    qd, qdd = rng.uniform(-1.0, 1.0, q.shape), rng.uniform(-2.0, 2.0, q.shape)
    packed = robot.evaluate(q, qd, qdd, outputs=names)
    alone = robot.evaluate(q, qd, qdd, outputs=names + ("ball_joint",))
    worst[path] = max(float(np.max(np.abs(np.asarray(packed[n]) - np.asarray(alone[n])) /
                                   (1.0 + np.abs(np.asarray(alone[n]))))) for n in names)
print(json.dumps({{"build": paradyn._core.build, "worst": worst}}))
"""


def test_packs_of_samples_give_the_one_sample_results_in_every_build():
    presets = sorted(str(p) for p in (pathlib.Path(__file__).resolve().parents[1] / "examples").glob("*.toml"))
    assert len(presets) >= 7
    for build in runnable_builds():
        done = subprocess.run([sys.executable, "-c", PACKS.format(presets=presets)],
                              env=dict(os.environ, PARADYN_CORE=build), capture_output=True, text=True, check=True)
        result = json.loads(done.stdout)
        assert result["build"] == "_core_" + build
        for path, worst in result["worst"].items():
            assert worst <= 1e-11, (build, path, worst)


def test_a_build_named_in_the_environment_is_checked():
    code = "import paradyn"
    env = dict(os.environ, PARADYN_CORE="x86_64_v9")
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode != 0 and "PARADYN_CORE: expected baseline, x86_64_v3 or x86_64_v4" in done.stderr


def test_a_large_batch_in_huge_page_buffers_equals_small_batches(rng, paper_robot):
    # 200 000 samples of (leg,) arrays are 4.8 MB each: above the 2 MiB from
    # which the buffers are allocated on a 2 MiB boundary for huge pages.
    q, qd, qdd = random_motion(rng, paper_robot.home_height, 200_000)
    outputs = ("stroke", "force", "jacobian")
    whole = paper_robot.evaluate(q, qd, qdd, outputs=outputs)
    for start in (0, 123_457, 199_000):
        part = paper_robot.evaluate(q[start:start + 1000], qd[start:start + 1000], qdd[start:start + 1000],
                                    outputs=outputs)
        for name in outputs:
            np.testing.assert_array_equal(whole[name][start:start + 1000], part[name])


def test_an_empty_paradyn_core_chooses_as_when_unset():
    code = "import paradyn._core as c; print(c.build)"
    done = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, PARADYN_CORE=""),
                          capture_output=True, text=True, check=True)
    assert done.stdout.strip() == _core.build
