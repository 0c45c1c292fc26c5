"""The study file (paradyn.study.spec): every problem is one line naming the
file and the key, exit 2, nothing written; the designs of a grid, a random
and a Latin-hypercube sample; the keys that name numbers of the base config;
the objectives measured as their definitions say."""

import pathlib
import re
import shutil
import tomllib

import numpy as np
import pytest
import scipy.integrate

import paradyn
from paradyn.cli import main
from paradyn.runner import MotionSource
from paradyn.study.designs import sample_designs
from paradyn.study.evaluate import evaluate_batch, plan_of
from paradyn.study.objectives import OBJECTIVES
from paradyn.study.spec import load_study, with_values

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"

GOOD = """\
base = "paper.toml"
goal = "peak_power"

[sample]
method = "grid"

[[parameter]]
key = "platform.mass"
range = [2.0, 12.0]
points = 3

[[parameter]]
key = "geometry.base_radius"
values = [1.5, 1.9]
"""


def write_study(folder, text, base="paper.toml"):
    """A study file in `folder`, beside a copy of the example config `base`."""
    shutil.copy(EXAMPLES / base, folder / base)
    path = folder / "study.toml"
    path.write_text(text, encoding="utf-8")
    return path


def replaced(old, new, text=GOOD):
    assert old in text
    return text.replace(old, new)


BAD = [
    (replaced('base = "paper.toml"\n', ""), "study.toml: base: required"),
    (replaced("base =", "bse = 1\nbase ="), "study.toml: bse: unknown key (did you mean base?)"),
    (replaced('"paper.toml"', '"nothere.toml"'), "study.toml: base: nothere.toml: cannot read"),
    (replaced("[sample]", "goal2 = 1\n[sample]"), "study.toml: goal2: unknown key (did you mean goal?)"),
    (GOOD.split("[[parameter]]")[0], "study.toml: parameter: required"),
    (replaced('key = "platform.mass"', 'key = "platform.mas"'),
     "study.toml: parameter[0].key: platform.mas = 2.0: paper.toml: platform.mas: unknown key (did you mean "
     "platform.mass?)"),
    (replaced('key = "platform.mass"', 'key = "platform.inertia"'),
     "study.toml: parameter[0].key: platform.inertia = 2.0: paper.toml: platform.inertia: expected a 3x3 array"),
    (replaced('key = "platform.mass"', 'key = "platform.com"'),
     "study.toml: parameter[0].key: platform.com is not a number (an array: name a component, platform.com[0])"),
    (replaced('key = "platform.mass"', "key = 3"),
     "study.toml: parameter[0].key: expected a non-empty string, got integer 3"),
    (replaced('key = "platform.mass"', 'key = "platform..mass"'),
     "study.toml: parameter[0].key: expected a dotted config key"),
    (replaced('key = "geometry.base_radius"', 'key = "platform.mass"'),
     "study.toml: parameter[1].key: platform.mass is also an earlier parameter's"),
    (replaced('key = "platform.mass"', 'key = "leg.A.base[0]"'),
     "study.toml: parameter[0].key: paper.toml has no [[leg]] tables"),
    (replaced("range = [2.0, 12.0]", "range = [2.0, 12.0]\nvalues = [1.0]"),
     "study.toml: parameter[0]: expected one of range = [low, high] or values = [...]"),
    (replaced("range = [2.0, 12.0]", "range = [12.0, 2.0]"),
     "study.toml: parameter[0].range: expected [low, high] with low < high, got [12.0, 2.0]"),
    (replaced("range = [2.0, 12.0]", 'range = [2.0, "12"]'),
     'study.toml: parameter[0].range[1]: expected a number, got string "12"'),
    (replaced("points = 3\n", ""), "study.toml: parameter[0].points: required for a range in a grid"),
    (replaced("points = 3", "points = 1"), "study.toml: parameter[0].points: must be at least 2, got 1"),
    (replaced("values = [1.5, 1.9]", "values = []"),
     "study.toml: parameter[1].values: expected a non-empty array of numbers, got array of 0 items"),
    (replaced("values = [1.5, 1.9]", "values = [1.5, true]"),
     "study.toml: parameter[1].values[1]: expected a number, got boolean true"),
    (replaced('method = "grid"', 'method = "sobol"'),
     'study.toml: sample.method: expected "grid" or "random" or "lhs", got string "sobol"'),
    (replaced('method = "grid"', 'method = "lhs"'), "study.toml: sample.designs: required with method = \"lhs\""),
    (replaced('method = "grid"', 'method = "random"\ndesigns = 0'),
     "study.toml: sample.designs: must be at least 1, got 0"),
    (replaced('method = "grid"', 'method = "lhs"\ndesigns = 4'),
     'study.toml: parameter[0].points: only in a grid (sample.method = "grid")'),
    (replaced('method = "grid"', 'method = "grid"\nseed = 1'), 'study.toml: sample.seed: not with method = "grid"'),
    (replaced('[sample]\nmethod = "grid"', "[optimise]"),
     "study.toml: parameter[0].points: only in a grid"),
    (replaced('[sample]\nmethod = "grid"', "[optimise]").replace("points = 3\n", ""),
     "study.toml: parameter[1].values: [optimise] varies ranges only"),
    (replaced('goal = "peak_power"\n\n[sample]\nmethod = "grid"', "[optimise]").replace("points = 3\n", "")
     .replace("values = [1.5, 1.9]", "range = [1.5, 1.9]"), "study.toml: goal: required with [optimise]"),
    (replaced('[sample]\nmethod = "grid"', '[sample]\nmethod = "grid"\n[optimise]'),
     "study.toml: sample: not with [optimise]"),
    (replaced("[optimise]", "[optimise]\npopulation = 0",
              replaced('[sample]\nmethod = "grid"', "[optimise]").replace("points = 3\n", "")
              .replace("values = [1.5, 1.9]", "range = [1.5, 1.9]")),
     "study.toml: optimise.population: must be at least 1, got 0"),
    (replaced('goal = "peak_power"', 'goal = "peak_forse"'),
     'study.toml: goal: expected an objective (peak_force, peak_power, energy, stroke_range, worst_singularity, '
     'limit_violations, workspace_volume), got string "peak_forse" (did you mean peak_force?)'),
    (replaced('goal = "peak_power"', 'goal = "peak_power"\nobjectives = "energy"'),
     "study.toml: objectives: expected a non-empty array of objectives, got string"),
    (replaced('goal = "peak_power"', 'goal = "workspace_volume"'),
     "study.toml: objectives: workspace_volume needs a [workspace] table"),
    (replaced('goal = "peak_power"', 'goal = "peak_power"\npareto = ["energy", "energy"]'),
     "study.toml: pareto: expected two different objectives, got array of 2 items"),
    (GOOD + "[[constraint]]\nobjective = \"peak_force\"\n", "study.toml: constraint[0]: expected min, max or both"),
    (GOOD + "[[constraint]]\nobjective = \"peak_force\"\nmin = 3.0\nmax = 2.0\n",
     "study.toml: constraint[0]: min 3.0 above max 2.0"),
    (GOOD + "[[constraint]]\nmax = 2.0\n", "study.toml: constraint[0].objective: required"),
    (GOOD + "[[constraint]]\nobjective = \"peak_force\"\nbelow = 2.0\n",
     "study.toml: constraint[0].below: unknown key"),
    (GOOD + "[workspace]\nz = [0.5, 1.0, 5]\nalpha1 = [-0.5, 0.5, 5]\n",
     "study.toml: workspace.alpha2: required: [from, to, points], or one value to hold it at (the base robot's "
     "coordinates are z, alpha1, alpha2)"),
    (GOOD + "[workspace]\nz = 0.8\nalpha1 = 0.1\nalpha2 = -0.1\n",
     "study.toml: workspace: every coordinate held at one value; give at least one [from, to, points]"),
    (GOOD + "[workspace]\nz = [0.5, 1.0]\nalpha1 = 0.1\nalpha2 = -0.1\n",
     "study.toml: workspace.z: expected [from, to, points] or a number, got array of 2 items"),
    (GOOD + "[workspace]\nz = [0.5, 1.0, 5]\nalpha1 = [0.5, -0.5, 5]\nalpha2 = [-0.5, 0.5, 5]\n",
     "study.toml: workspace.alpha1: expected from < to, got 0.5 and -0.5"),
    (GOOD + "[workspace]\nx = [0.5, 1.0, 5]\n", "study.toml: workspace.x: unknown key"),
    (replaced("[[parameter]]", "[[parameter]]\nkey2 = 1", GOOD),
     "study.toml: parameter[0].key2: unknown key (did you mean parameter[0].key?)"),
    ("base = [", "study.toml: invalid TOML"),
]


@pytest.mark.parametrize("text, message", BAD, ids=[message.split(": ", 2)[1] + f"-{i}" for i, (_, message)
                                                    in enumerate(BAD)])
def test_a_bad_study_file_is_one_line_naming_file_and_key_and_nothing_is_written(tmp_path, monkeypatch, capsys,
                                                                                 text, message):
    monkeypatch.chdir(tmp_path)
    write_study(tmp_path, text)
    with pytest.raises(paradyn.ConfigError) as raised:
        load_study("study.toml")
    assert str(raised.value).startswith(message)
    assert main(["study", "study.toml", "--quiet"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith(f"paradyn: error: {message}") and captured.err.count("\n") == 1
    assert sorted(path.name for path in tmp_path.iterdir()) == ["paper.toml", "study.toml"]


def family_study(folder, key):
    """A study of the preset pus3_paper_leg.toml varying `key`, read by its name in the current `folder`."""
    write_study(folder, f'base = "pus3_paper_leg.toml"\n[[parameter]]\nkey = "{key}"\nvalues = [1.0, 2.0]\n',
                base="pus3_paper_leg.toml")
    return load_study("study.toml")


@pytest.mark.parametrize("key, message", [
    ("leg.X.rod.mass", "parameter[0].key: leg.X: no [[leg]] named X in pus3_paper_leg.toml (its leg names: A, B, C)"),
    ("leg.A.base", "parameter[0].key: leg.A.base is not a number (an array: name a component, leg.A.base[0])"),
    ("leg.A.base[3]", "parameter[0].key: leg.A.base has 3 components in pus3_paper_leg.toml, not [3]"),
    ("leg.A.rod.mass[0]", "parameter[0].key: leg.A.rod.mass is not an array in pus3_paper_leg.toml"),
    ("platform.*", "parameter[0].key: platform.*: * stands for every entry of [[chain]] or [[leg]]"),
    ("gravity.x", "parameter[0].key: gravity is not a table in pus3_paper_leg.toml"),
    ("leg", "parameter[0].key: leg is not a number"),
])
def test_a_key_names_a_number_of_the_base_config(tmp_path, monkeypatch, key, message):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(paradyn.ConfigError, match=re.escape(f"study.toml: {message}")):
        family_study(tmp_path, key)


def test_keys_set_every_entry_or_one_component_and_leave_the_base_as_it_was(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    study = family_study(tmp_path, "leg.*.rod.mass")
    base = tomllib.loads((tmp_path / "pus3_paper_leg.toml").read_text(encoding="utf-8"))
    assert study.base_document == base
    document = with_values(study.base_document, [(study.parameters[0], 7.5)])
    assert [leg["rod"]["mass"] for leg in document["leg"]] == [7.5, 7.5, 7.5]
    assert study.base_document == base  # untouched
    study = family_study(tmp_path, "leg.B.base[2]")
    document = with_values(study.base_document, [(study.parameters[0], 0.25)])
    assert [leg["base"][2] for leg in document["leg"]] == [0.0, 0.25, 0.0]
    assert document["leg"][1]["base"][:2] == base["leg"][1]["base"][:2]
    assert study.base_document == base


def test_a_grid_is_every_combination_the_first_parameter_slowest(tmp_path):
    study = load_study(write_study(tmp_path, GOOD))
    assert study.keys == ("platform.mass", "geometry.base_radius")
    np.testing.assert_array_equal(sample_designs(study), [[2.0, 1.5], [2.0, 1.9], [7.0, 1.5], [7.0, 1.9],
                                                          [12.0, 1.5], [12.0, 1.9]])


def sampled(tmp_path, method, designs, seed=5):
    text = replaced('method = "grid"', f'method = "{method}"\ndesigns = {designs}\nseed = {seed}').replace(
        "points = 3\n", "")
    return sample_designs(load_study(write_study(tmp_path, text)))


def test_a_random_sample_is_uniform_in_the_range_and_picks_from_the_list_and_repeats(tmp_path):
    values = sampled(tmp_path, "random", 400)
    assert values.shape == (400, 2)
    assert 2.0 <= values[:, 0].min() and values[:, 0].max() < 12.0
    assert set(values[:, 1]) == {1.5, 1.9}
    np.testing.assert_array_equal(values, sampled(tmp_path, "random", 400))
    assert not np.array_equal(values, sampled(tmp_path, "random", 400, seed=6))
    # Uniform: each tenth of the range holds about a tenth of the designs.
    counts = np.histogram(values[:, 0], bins=10, range=(2.0, 12.0))[0]
    assert counts.min() > 20 and counts.max() < 60, counts


def test_a_latin_hypercube_puts_one_design_in_each_stratum_of_every_range(tmp_path):
    values = sampled(tmp_path, "lhs", 20)
    strata = np.floor((values[:, 0] - 2.0) / 10.0 * 20).astype(int)
    assert sorted(strata) == list(range(20))
    assert np.count_nonzero(values[:, 1] == 1.5) == 10  # the list split in two halves of the strata
    np.testing.assert_array_equal(values, sampled(tmp_path, "lhs", 20))


def test_objectives_are_what_they_say_on_the_base_design(tmp_path):
    text = replaced('goal = "peak_power"', 'goal = "peak_power"\nobjectives = ["peak_force", "peak_power", '
                    '"energy", "stroke_range", "worst_singularity", "limit_violations", "workspace_volume"]')
    text += "[workspace]\nz = [0.5, 1.1, 7]\nalpha1 = [-0.6, 0.6, 9]\nalpha2 = [-0.6, 0.6, 9]\n"
    study = load_study(write_study(tmp_path, text))
    rows = evaluate_batch(plan_of(study), [3], [[5.0, 1.9]])
    robot = paradyn.Robot(platform_mass=5.0, base_radius=1.9)
    res = robot.run(paradyn.cosine_motion(np.linspace(0.0, 3.0, 301), home_height=robot.home_height))
    power = np.abs(res.power).sum(axis=1)
    expected = {
        "peak_force": np.abs(res.force).max(), "peak_power": np.abs(res.power).max(),
        "energy": scipy.integrate.trapezoid(power, res.t),
        "stroke_range": max(res.stroke[:, i].max() - res.stroke[:, i].min() for i in range(3)),
        "worst_singularity": max(res.jacobian_cond.max(), res.leg_cond.max()),
        "limit_violations": 0.0,
        "workspace_volume": paradyn.workspace_map(robot, np.linspace(0.5, 1.1, 7), np.linspace(-0.6, 0.6, 9),
                                                  np.linspace(-0.6, 0.6, 9), statics=False).volume,
    }
    assert rows["design"].tolist() == [3] and rows["status"].tolist() == ["ok"] and rows["reason"].tolist() == [""]
    assert rows["platform.mass"].tolist() == [5.0] and rows["geometry.base_radius"].tolist() == [1.9]
    for name, value in expected.items():
        assert rows[name][0] == pytest.approx(value, rel=1e-12), name
    assert expected["workspace_volume"] > 0 and expected["energy"] > expected["peak_power"]


def test_limit_violations_counts_the_samples_past_the_design_s_limits(tmp_path):
    text = replaced('goal = "peak_power"', 'objectives = ["limit_violations"]').replace(
        'goal = "peak_power"', "")
    text = text.replace('key = "geometry.base_radius"\nvalues = [1.5, 1.9]', 'key = "limits.stroke_max"\n'
                        "values = [0.3, 0.2]")
    study = load_study(write_study(tmp_path, text))
    rows = evaluate_batch(plan_of(study), [0, 1, 2], [[5.0, 1.0], [5.0, 0.3], [5.0, 0.2]])
    robot = paradyn.Robot(platform_mass=5.0)
    stroke = robot.run(MotionSource(paradyn.load_config(None).trajectory, robot).whole()).stroke
    assert rows["limit_violations"].tolist() == [float(np.count_nonzero((stroke > bound).any(axis=1)))
                                                 for bound in (1.0, 0.3, 0.2)]
    assert rows["limit_violations"][0] == 0 < rows["limit_violations"][1] < rows["limit_violations"][2]


@pytest.mark.parametrize("base, force, stroke", [("paper.toml", "N", "m"), ("delta.toml", "N m", "rad"),
                                                 ("gough_stewart.toml", "N", "m")])
def test_an_actuator_objective_is_in_the_actuators_own_units(tmp_path, base, force, stroke):
    # A RUS motor's force is its torque and its stroke its crank's angle.
    study = load_study(write_study(tmp_path, f'base = "{base}"\n[[parameter]]\nkey = "platform.mass"\n'
                                             'values = [1.0, 2.0]\n', base=base))
    assert (study.unit("peak_force"), study.unit("stroke_range"), study.unit("peak_power")) == (force, stroke, "W")


def test_the_docs_list_every_objective_as_the_registry_has_it():
    text = (EXAMPLES.parent / "docs" / "studies.md").read_text(encoding="utf-8")
    table = text.split("<!-- objectives:")[1].split("<!-- end objectives -->")[0]
    rows = [line for line in table.splitlines() if line.startswith("| `")]
    assert rows == [f"| `{name}` | {o.unit} | {o.better} | {o.meaning} |" for name, o in OBJECTIVES.items()]


@pytest.mark.parametrize("name, designs", [("paper_sweep.toml", 300), ("paper_optimise.toml", None)])
def test_the_example_studies_are_valid(name, designs):
    study = load_study(EXAMPLES / "studies" / name)
    # The sweep maps each design's workspace: within the limits of its base, which the paper's config has none of.
    base = "paper_with_limits.toml" if "workspace_volume" in study.objectives else "../paper.toml"
    assert study.base == EXAMPLES / "studies" / base
    assert study.goal == "peak_power" and study.pareto == ("peak_power", "worst_singularity")
    assert study.keys == ("geometry.platform_edge", "geometry.base_radius", "platform.mass")
    if designs is None:
        assert study.optimise.population == 10 and study.sample is None
    else:
        assert len(sample_designs(study)) == designs


def test_an_objective_with_one_value_over_every_design_is_a_warning():
    import types

    from paradyn.study.outcome import constant_objectives

    study = types.SimpleNamespace(objectives=("peak_power", "workspace_volume"),
                                  unit=lambda name: {"peak_power": "W", "workspace_volume": "m rad^2"}[name])
    rows = {"peak_power": np.array([8.1, 9.4, np.nan, 12.0]), "workspace_volume": np.array([3.24, 3.24, np.nan, 3.24])}
    assert constant_objectives(study, rows) == [
        "objective workspace_volume is 3.24 m rad^2 for all 3 designs measured: it does not change with the "
        "parameters studied"]
    assert constant_objectives(study, {**rows, "workspace_volume": np.array([3.24, 3.2, np.nan, 3.24])}) == []


def test_the_example_sweep_s_workspace_volume_changes_with_its_designs():
    # Its base's limits cut the workspace grid (without them every design filled it: 3.24 m rad^2 each).
    study = load_study(EXAMPLES / "studies" / "paper_sweep.toml")
    plan = plan_of(study)
    designs = sample_designs(study)[:6]
    rows = evaluate_batch(plan, list(range(len(designs))), designs)
    volume = rows["workspace_volume"][np.isfinite(rows["workspace_volume"])]
    assert volume.size >= 3 and volume.max() > 1.2 * volume.min() and volume.max() < 3.24


def test_a_csv_motion_is_read_once_for_the_workers_and_best_toml_still_finds_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "robot").mkdir()
    for name in ("config.toml", "motion.csv"):
        shutil.copy(EXAMPLES / "csv_motion" / name, tmp_path / "robot" / name)
    (tmp_path / "study.toml").write_text('base = "robot/config.toml"\ngoal = "peak_force"\n[[parameter]]\n'
                                         'key = "platform.mass"\nvalues = [4.0, 6.0]\n', encoding="utf-8")
    study = load_study("study.toml")
    plan = plan_of(study)
    assert plan.motion is not None and len(plan.motion.t) == 61 and "trajectory" not in plan.base_document
    (tmp_path / "robot" / "motion.csv").rename(tmp_path / "robot" / "gone.csv")  # a worker reads no file
    rows = evaluate_batch(plan, [0, 1], [[4.0], [6.0]])
    (tmp_path / "robot" / "gone.csv").rename(tmp_path / "robot" / "motion.csv")
    config = paradyn.load_config("robot/config.toml")
    robot = paradyn.Robot.from_config(config)
    force = np.abs(robot.run(MotionSource(config.trajectory, robot).whole()).force).max()  # its 6 kg platform
    assert rows["peak_force"][1] == force and rows["peak_force"][0] < force
    (tmp_path / "out").mkdir()
    from paradyn.study.outcome import write_best_config

    write_best_config(tmp_path / "out" / "best.toml", study, rows, 0)
    best = paradyn.load_config(tmp_path / "out" / "best.toml")
    assert best.trajectory.file.resolve() == (tmp_path / "robot" / "motion.csv").resolve()
    assert tomllib.loads((tmp_path / "out" / "best.toml").read_text())["trajectory"]["file"] == "../robot/motion.csv"


def test_a_six_coordinate_member_s_workspace_volume_is_its_constant_orientation_workspace(tmp_path):
    text = ('base = "gough_stewart.toml"\nobjectives = ["workspace_volume"]\n[sample]\nmethod = "grid"\n'
            '[[parameter]]\nkey = "platform.mass"\nvalues = [40.0]\n'
            "[workspace]\nx = [-0.3, 0.3, 7]\ny = [-0.3, 0.3, 7]\nz = [0.8, 1.3, 6]\n"
            "yaw = 0.1\npitch = 0.0\nroll = -0.05\n")
    study = load_study(write_study(tmp_path, text, base="gough_stewart.toml"))
    assert study.unit("workspace_volume") == "m^3" and study.unit("peak_force") == "N"
    rows = evaluate_batch(plan_of(study), [0], [[40.0]])
    document = tomllib.loads((EXAMPLES / "gough_stewart.toml").read_text(encoding="utf-8"))
    document["platform"]["mass"] = 40.0
    robot = paradyn.Robot.from_config(paradyn.io.config.config_from_document(document, label="gough_stewart.toml"))
    limits = {key: getattr(study.base_config.limits, key) for key in paradyn.limits.LIMIT_KEYS}
    assert limits["force_max"] is not None  # the preset's: the map's statics honour it
    ws = paradyn.workspace_map(robot, np.linspace(-0.3, 0.3, 7), np.linspace(-0.3, 0.3, 7), np.linspace(0.8, 1.3, 6),
                               0.1, 0.0, -0.05, **limits)
    assert ws.volume_unit == "m^3" and 0 < ws.reachable.mean() < 1
    assert rows["workspace_volume"][0] == pytest.approx(ws.volume, rel=1e-12)
