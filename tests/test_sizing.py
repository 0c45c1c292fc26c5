"""Tests of the hydraulic legs' sizing and natural frequencies
(paradyn.sizing, the [actuator] table, ``paradyn size``): the worked example
of docs/actuators.md by hand, one leg's oil column against the textbook
formula, a member with a diagonal mass matrix against its closed form, the
Tricept's frequencies in two parametrisations, the choice of the smallest
standard sizes, the config's checks and the command's files and errors."""

import copy
import csv
import math
import pathlib
import re
import tomllib

import numpy as np
import pytest

import paradyn
from paradyn.viz.sizing_report import SIZES_NOTE
from paradyn import schema, sizing
from paradyn.actuator import SIZE_IT, Actuator, LegActuator
from paradyn.cli import main
from paradyn.io.sizing_csv import SIZING_COLUMNS
from paradyn.runner import MotionSource
from paradyn.viz.sizing_report import sizing_section

ROOT = pathlib.Path(__file__).resolve().parent.parent
ACTUATORS_MD = (ROOT / "docs" / "actuators.md").read_text(encoding="utf-8")
TRICEPT = tomllib.loads((ROOT / "examples" / "tricept.toml").read_text(encoding="utf-8"))
HYDRAULICS = {"supply_pressure": 21e6, "dead_volume_cap": 0.1e-3, "dead_volume_rod": 0.1e-3}


def worked_example_text():
    """The worked example's config, as docs/actuators.md gives it."""
    return re.search(r"<!-- worked example -->\n```toml\n(.*?)```", ACTUATORS_MD, re.DOTALL).group(1)


def worked_example_table():
    """{quantity: value} of the worked example's results table in docs/actuators.md."""
    table = ACTUATORS_MD.split("<!-- worked example results -->", 1)[1]
    return {name.strip("`"): float(value) for name, value in re.findall(r"^\| (.+?) \| (-?\d[-\d.e+]*) \|$", table,
                                                                         re.MULTILINE)}


def sized(document):
    """(robot, config, results of its motion, Sizing) of a config document."""
    config = paradyn.config_from_document(document)
    robot = paradyn.Robot.from_config(config)
    results = robot.run(MotionSource(config.trajectory, robot).whole())
    return robot, config, results, sizing.size_legs(robot, config, [results])


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


# --- the worked example of docs/actuators.md ------------------------------------------------------


def test_the_sizing_reproduces_the_hand_calculation_of_the_docs():
    expected = worked_example_table()
    assert len(expected) == 30
    robot, config, results, s = sized(tomllib.loads(worked_example_text()))
    (leg,) = s.legs
    got = {name: get(leg) for name, (_, _, get) in SIZING_COLUMNS.items() if name in expected}
    vibration = sizing.natural_frequencies(robot, s.cylinders(), config.actuator.bulk_modulus, results["q"])
    got |= {"pump flow": s.pump_flow, "pump power": s.pump_power,
            "lowest natural frequency": vibration["frequency"][:, 0].min(),
            "motion's bandwidth": sizing.motion_bandwidth(results["t"], results["stroke_accel"])}
    assert set(got) == set(expected)
    for name, value in expected.items():
        if value == 0:
            assert abs(got[name]) < 1e-9 * leg.peak_mechanical_power, name
        else:
            assert got[name] == pytest.approx(value, rel=1e-4), name
    assert leg.sized == ("bore", "rod") and leg.problems == ()
    assert sizing.design_warnings(s, vibration["frequency"][:, 0].min(), 2.49377) == []


def test_the_worked_example_s_bore_and_rod_are_the_smallest_that_work():
    """The next smaller standard bore fails with every rod, the next smaller rod with the bore."""
    _, config, _, s = sized(tomllib.loads(worked_example_text()))
    leg, own = s.legs[0], config.actuator.for_leg()
    smaller_bore = sizing.ISO_3320_BORES[sizing.ISO_3320_BORES.index(leg.bore) - 1]
    assert all(sizing.cylinder_problems(config.actuator, own, leg.demand, smaller_bore, rod)
               for rod in sizing.ISO_3320_RODS if rod < smaller_bore)
    smaller_rod = sizing.ISO_3320_RODS[sizing.ISO_3320_RODS.index(leg.rod) - 1]
    problems = sizing.cylinder_problems(config.actuator, own, leg.demand, leg.bore, smaller_rod)
    assert len(problems) == 1 and problems[0].startswith("Euler's buckling load")


def test_paradyn_size_writes_the_worked_example(capsys, tmp_path):
    config = tmp_path / "lift.toml"
    config.write_text(worked_example_text())
    out = tmp_path / "out"
    code, text, err = run(capsys, "size", config, "--out", out, "--map-points", "9")
    assert code == 0 and err == ""
    assert sorted(p.name for p in out.iterdir()) == ["frequencies.csv", "frequency.png", "frequency_map.png",
                                                     "sizing.csv"]
    with open(out / "sizing.csv", newline="") as file:
        rows = list(csv.DictReader(file))
    assert list(rows[0]) == list(SIZING_COLUMNS) and len(rows) == 1
    expected = worked_example_table()
    assert float(rows[0]["bore"]) == expected["bore"] and float(rows[0]["rod"]) == expected["rod"]
    assert float(rows[0]["stiffness_min"]) == pytest.approx(expected["stiffness_min"], rel=1e-4)
    assert rows[0]["sized"] == "bore rod"
    with open(out / "frequencies.csv", newline="") as file:
        frequencies = list(csv.DictReader(file))
    assert len(frequencies) == 401
    assert list(frequencies[0]) == ["motion", "t", "frequency_1", "mode_1_z", "stiffness_A"]
    np.testing.assert_allclose([float(r["mode_1_z"]) for r in frequencies], 1 / math.sqrt(500.0), rtol=1e-12)
    assert min(float(r["frequency_1"]) for r in frequencies) == pytest.approx(expected["lowest natural frequency"],
                                                                              rel=1e-4)
    assert "pump: peak flow 37.9 L/min at 21 MPa" in text and SIZES_NOTE in text
    bore = next(line for line in text.splitlines() if line.startswith("bore "))
    assert bore.split()[2:] == ["32"]  # mm, the ISO 3320 size picked for its one leg
    lines = text.splitlines()
    table = lines[lines.index(bore) - 1:lines.index(SIZES_NOTE)]
    assert max(len(line) for line in table) <= 100  # a terminal's width


def test_a_bandwidth_near_the_lowest_frequency_is_a_warning(capsys, tmp_path):
    config = tmp_path / "lift.toml"
    config.write_text(worked_example_text())
    code, _, err = run(capsys, "size", config, "--out", tmp_path / "out", "--map-points", "5", "--bandwidth", 5)
    assert code == 0
    assert err.startswith("paradyn: warning: the lowest natural frequency 12.11 Hz is within a factor 3 of "
                          "the motions' bandwidth 5 Hz"), err


def test_a_given_cylinder_too_small_is_a_warning_not_a_choice():
    document = tomllib.loads(worked_example_text())
    document["actuator"] |= {"bore": 0.025, "rod": 0.012}
    _, _, _, s = sized(document)
    (leg,) = s.legs
    assert (leg.bore, leg.rod, leg.sized) == (0.025, 0.012, ())
    assert any("needs 2.256e+07 Pa on the cap side" in p for p in leg.problems), leg.problems


# --- stiffness and frequencies against closed forms ------------------------------------------------


def test_the_oil_column_of_one_leg_is_the_textbook_formula():
    """k = beta (A1^2 / V1 + A2^2 / V2) at each sample's stroke, the
    chambers' volumes from the dead volumes and the cylinder's ends."""
    robot, config, results, s = sized(tomllib.loads(worked_example_text()))
    vibration = sizing.natural_frequencies(robot, s.cylinders(), config.actuator.bulk_modulus, results["q"])
    leg, beta = s.legs[0], config.actuator.bulk_modulus
    stroke = results["stroke"][:, 0]
    v1 = leg.dead_volume_cap + leg.area_cap * (stroke - leg.demand.stroke_min)
    v2 = leg.dead_volume_rod + leg.area_rod * (leg.demand.stroke_max - stroke)
    k = beta * (leg.area_cap ** 2 / v1 + leg.area_rod ** 2 / v2)
    np.testing.assert_allclose(vibration["leg_stiffness"][:, 0], k, rtol=1e-12)
    # One coordinate along the leg (J = 1): f = sqrt(k / m) / 2 pi, m the platform's 500 kg.
    np.testing.assert_allclose(vibration["frequency"][:, 0], np.sqrt(k / 500.0) / (2 * math.pi), rtol=1e-12)


def translating_platform(mass, bores):
    """A platform on prismatic x, y, z (M = m I), held by legs along x, y, z
    at home (J = I), each with its own bore: a diagonal eigenproblem."""
    chain, legs = [], []
    for j, (name, leg) in enumerate(zip("xyz", "ABC")):
        axis = [0.0, 0.0, 0.0]
        axis[j] = 1.0
        chain.append({"name": name, "joint": "prismatic", "axis": axis, "home": 1.0 if name == "z" else 0.0})
        platform = [0.1 * a for a in axis]
        base = [p - 1.2 * a + (1.0 if i == 2 else 0.0) for i, (p, a) in enumerate(zip(platform, axis))]
        legs.append({"name": leg, "kind": "UPS", "base": base, "platform": platform,
                     "hooke_axis": axis[1:] + axis[:1], "actuator": {"bore": bores[j], "rod": bores[j] / 2}})
    return {"platform": {"origin": [0.0, 0.0, 1.0], "mass": mass, "inertia": np.eye(3).tolist()},
            "chain": chain, "leg": legs, "limits": {"stroke_min": -0.2, "stroke_max": 0.3},
            "trajectory": {"x_amplitude": 0.01, "y_amplitude": 0.02, "z_amplitude": -0.03},
            "actuator": HYDRAULICS | {"dead_volume_rod": 0.05e-3}}


def test_frequencies_of_a_diagonal_mass_matrix_are_sqrt_k_over_m():
    mass, bores = 350.0, (0.05, 0.063, 0.08)
    robot, config, _, s = sized(translating_platform(mass, bores))
    np.testing.assert_allclose(robot.mass_matrix([robot.home])[0], mass * np.eye(3), atol=1e-12 * mass)
    vibration = sizing.natural_frequencies(robot, s.cylinders(), config.actuator.bulk_modulus, [robot.home])
    beta = config.actuator.bulk_modulus
    expected = []
    for d in bores:
        a1, a2 = math.pi * d * d / 4, math.pi * (d * d - d * d / 4) / 4
        k = beta * (a1 ** 2 / (0.1e-3 + a1 * 0.2) + a2 ** 2 / (0.05e-3 + a2 * 0.3))  # stroke 0: 0.2 from each end
        expected.append(math.sqrt(k / mass) / (2 * math.pi))
    np.testing.assert_allclose(vibration["frequency"][0], sorted(expected), rtol=1e-12)
    assert [leg.bore for leg in s.legs] == list(bores) and all(leg.sized == () for leg in s.legs)


def tricept(reparametrised=False):
    """The preset with an [actuator] table; `reparametrised`: the same
    machine in other coordinates, rx and the tube about and along reversed
    axes, every home moved (q' = H - q, q' = q + H, q' = H - q) and each
    revolute joint's point moved along its axis."""
    document = copy.deepcopy(TRICEPT)
    document["actuator"] = HYDRAULICS | {"bore": 0.05, "rod": 0.028}
    if reparametrised:
        rx, ry, tube = document["chain"]
        # Each ring's centre of mass stays at O, where its point was (its default).
        rx.update(axis=[-1.0, 0.0, 0.0], point=[0.3, 0.0, 0.0], home=0.2, com=[0.0, 0.0, 0.0])
        ry.update(point=[0.0, -0.2, 0.0], home=-0.1, com=[0.0, 0.0, 0.0])
        tube.update(axis=[0.0, 0.0, 1.0], home=-1.5)
    return document


REPARAMETRISED = (lambda q: np.column_stack([0.2 - q[:, 0], q[:, 1] - 0.1, -1.5 + 1.0 - q[:, 2]]))
"""q' of the reparametrised Tricept at the preset's q."""


def test_frequencies_do_not_depend_on_the_coordinates():
    robot, config, results, s = sized(tricept())
    other = paradyn.Robot.from_config(paradyn.config_from_document(tricept(reparametrised=True)))
    cylinders, beta = s.cylinders(), config.actuator.bulk_modulus
    q = results["q"][::10]
    q_other = REPARAMETRISED(q)
    zero = np.zeros_like(q)
    same = other.run(paradyn.motion_from_arrays(np.arange(len(q)), q_other, zero, zero, other.coordinates))
    np.testing.assert_allclose(same["platform_rotation"], results["platform_rotation"][::10], atol=1e-14)
    np.testing.assert_allclose(same["stroke"], results["stroke"][::10], atol=1e-14)
    here = sizing.natural_frequencies(robot, cylinders, beta, q)
    there = sizing.natural_frequencies(other, cylinders, beta, q_other)
    # Another K and M, T^T K T and T^T M T with T = dq/dq' = diag(-1, 1, -1); the same frequencies.
    flip = np.diag([-1.0, 1.0, -1.0])
    assert np.abs(there["stiffness"] - here["stiffness"]).max() > 1e5  # N/m, N/rad: not the same matrices
    np.testing.assert_allclose(there["stiffness"], flip @ here["stiffness"] @ flip, rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(other.mass_matrix(q_other), flip @ robot.mass_matrix(q) @ flip, rtol=1e-12,
                               atol=1e-12)
    np.testing.assert_allclose(there["frequency"], here["frequency"], rtol=1e-12)
    here = here["frequency"]
    assert here.min() > 1.0


def test_the_buckling_length_is_the_extended_leg():
    """UPS: Hooke centre to ball centre at stroke_max; PUS: the rod out of its cylinder over the stroke."""
    _, _, _, ups = sized(tricept())
    assert [leg.demand.buckling_length for leg in ups.legs] == [0.75 + 0.6] * 3  # closed_length + stroke_max
    hexaglide = tomllib.loads((ROOT / "examples" / "hexaglide.toml").read_text(encoding="utf-8"))
    _, _, _, pus = sized(hexaglide | {"actuator": HYDRAULICS | {"supply_pressure": 10e6}})
    assert [leg.demand.buckling_length for leg in pus.legs] == [0.5 - -0.5] * 6
    assert all(leg.problems == () for leg in pus.legs)


def test_a_stroke_outside_its_cylinder_names_the_sample_and_the_leg():
    document = tricept()
    document["limits"] |= {"stroke_max": 0.3}
    document["limits"]["on_limit"] = "warn"  # the run goes on; the oil column cannot
    with pytest.raises(paradyn.PoseError, match=r"^sample \d+, leg [ABC]: stroke outside its cylinder's travel$"):
        sized(document)


def test_the_map_is_blank_where_a_cylinder_cannot_reach():
    robot, config, _, s = sized(tricept())
    fmap = sizing.frequency_map(robot, s.cylinders(), config.actuator.bulk_modulus,
                                {"rx": np.linspace(-1.2, 1.2, 9), "tube": np.linspace(0.8, 1.3, 7)})
    assert fmap.lowest.shape == (9, 7) and fmap.names == ("rx", "tube")
    assert np.isnan(fmap.lowest).any() and np.isfinite(fmap.lowest).any()
    at = [fmap.axes[0][4], 0.0, fmap.axes[1][3]]  # rx = 0, tube = 1.05
    alone = sizing.natural_frequencies(robot, s.cylinders(), config.actuator.bulk_modulus, [at])["frequency"]
    assert fmap.lowest[4, 3] == alone[0, 0] > 0


def test_the_bandwidth_of_a_sine_is_its_frequency():
    t = np.linspace(0.0, 2.0, 2001)[:-1]
    accel = np.column_stack([np.sin(2 * math.pi * 3.0 * t), 0.5 * np.cos(2 * math.pi * 3.0 * t)])
    assert sizing.motion_bandwidth(t, accel) == pytest.approx(3.0)
    accel[:, 1] += 0.3 * np.sin(2 * math.pi * 40.0 * t)  # 40 Hz with 7 % of the energy
    assert sizing.motion_bandwidth(t, accel) == pytest.approx(40.0)
    assert sizing.motion_bandwidth(t, 0 * accel) == 0.0


# --- the [actuator] table ----------------------------------------------------------------------


def test_the_actuator_s_fields_are_the_schema_s_keys():
    assert [f for f in Actuator.__dataclass_fields__] == list(schema.keys_in(schema.ACTUATOR, "actuator"))
    assert [f for f in LegActuator.__dataclass_fields__] == list(schema.keys_in(schema.FAMILY, "leg.actuator"))


def test_a_leg_s_own_values_override_the_table_s():
    config = paradyn.config_from_document(translating_platform(100.0, (0.04, 0.05, 0.063)))
    legs = sizing.leg_actuators(config)
    assert [leg.bore for leg in legs] == [0.04, 0.05, 0.063]
    assert {leg.dead_volume_cap for leg in legs} == {0.1e-3} and {leg.margin for leg in legs} == {0.3}
    assert config.actuator.bore == SIZE_IT and config.actuator.valve_pressure_used == 7e6


def test_the_paper_s_robot_takes_an_actuator_table():
    config = paradyn.config_from_document({"actuator": HYDRAULICS | {"return_pressure": 0.5e6}})
    robot = paradyn.Robot.from_config(config)
    results = robot.run(MotionSource(config.trajectory, robot).whole())
    s = sizing.size_legs(robot, config, [results])
    assert [leg.leg for leg in s.legs] == ["A", "B", "C"] and s.strokes_from == "motions"
    # Over 1.5 m and more, a rod that holds a 21 MPa stall push needs a 63 mm bore, whatever the 5 kg platform asks.
    assert [(leg.bore, leg.rod) for leg in s.legs] == [(0.063, 0.05), (0.063, 0.056), (0.063, 0.05)]
    assert all(leg.problems == () and leg.demand.push < 120.0 for leg in s.legs)
    assert config.actuator.valve_pressure_used == pytest.approx(20.5e6 / 3)


BAD_ACTUATORS = [
    ({"supply_pressure": None}, r"actuator\.supply_pressure: required"),
    ({"dead_volume_rod": None}, r"actuator\.dead_volume_rod: required"),
    ({"supply_pressure": -1.0}, r"actuator\.supply_pressure: must be positive, got -1\.0"),
    ({"margin": -0.1}, r"actuator\.margin: must not be negative, got -0\.1"),
    ({"buckling_safety": 0.5}, r"actuator\.buckling_safety: must be at least 1, got 0\.5"),
    ({"bandwidth_factor": 1.0}, r"actuator\.bandwidth_factor: must be above 1, got 1\.0"),
    ({"bore": "big"}, r'actuator\.bore: expected a number or "size", got string "big"'),
    ({"bore": True}, r"actuator\.bore: expected a number, got boolean true"),
    ({"bore": 0.0}, r"actuator\.bore: must be positive, got 0\.0"),
    ({"bore": 0.05, "rod": 0.05}, r"actuator\.rod: must be below the bore \(0\.05 m\), got 0\.05"),
    ({"return_pressure": 21e6}, r"actuator\.return_pressure: must be below actuator\.supply_pressure"),
    ({"valve_pressure": 30e6}, r"actuator\.valve_pressure: must be below supply_pressure - return_pressure"),
    ({"bulk_modulus": "1.4e9"}, r'actuator\.bulk_modulus: expected a number, got string "1\.4e9"'),
    ({"supply_presure": 1.0}, r"actuator\.supply_presure: unknown key \(did you mean actuator\.supply_pressure\?\)"),
]


@pytest.mark.parametrize(("change", "message"), BAD_ACTUATORS)
def test_a_bad_actuator_value_is_a_one_line_error_naming_its_key(change, message):
    table = {k: v for k, v in (HYDRAULICS | change).items() if v is not None}
    with pytest.raises(paradyn.ConfigError) as info:
        paradyn.config_from_document({"actuator": table}, label="robot.toml")
    assert "\n" not in str(info.value)
    assert re.fullmatch(rf"robot\.toml: {message}.*", str(info.value)), str(info.value)


@pytest.mark.parametrize(("change", "own", "message"), [
    ({"supply_pressure": 210.0}, {}, r"actuator\.supply_pressure = 210 Pa is below 1 bar: a pressure in bar or MPa\? "
     r"The config's unit is Pa \(210 bar is 2\.1e\+07 Pa, 210 MPa is 2\.1e\+08 Pa\)"),
    ({"bulk_modulus": 1400.0}, {}, r"actuator\.bulk_modulus = 1400 Pa is below 1 bar"),
    ({"valve_rated_drop": 35.0}, {}, r"actuator\.valve_rated_drop = 35 Pa is below 1 bar"),
    ({"bore": 63.0, "rod": 50.0}, {}, r"actuator\.bore = 63 m is larger than the leg \(\d\.\d+ m long\): a diameter "
     r"in mm\? The config's unit is m \(63 mm is 0\.063 m\)"),
    ({}, {"bore": 50.0, "rod": 40.0}, r"leg\.B\.actuator\.bore = 50 m is larger than the leg \(1\.5 m long\)"),
])
def test_a_value_far_outside_the_robot_s_scale_names_the_unit_slip(change, own, message):
    # mm typed for m, bar for Pa: the sizing would otherwise go on, with a 63 m cylinder.
    document = translating_platform(100.0, (0.04, 0.05, 0.063))
    for leg in document["leg"]:
        del leg["actuator"]
    document["actuator"] |= change
    if own:
        document["leg"][1]["actuator"] = own
    config = paradyn.config_from_document(document)
    robot = paradyn.Robot.from_config(config)
    results = robot.run(MotionSource(config.trajectory, robot).whole())
    with pytest.raises(paradyn.ConfigError, match=rf"^{message}"):
        sizing.size_legs(robot, config, [results])


@pytest.mark.parametrize(("own", "table", "message"), [
    ({"bore": 0.05, "rod": 0.06}, {}, r"leg\.B\.actuator\.rod: must be below the bore \(0\.05 m\), got 0\.06"),
    ({"bore": 0.02}, {"rod": 0.025}, r"leg\.B\.actuator\.bore: must be above the rod \(0\.025 m\), got 0\.02"),
    ({"margin": -1.0}, {}, r"leg\.B\.actuator\.margin: must not be negative, got -1\.0"),
    ({"supply_pressure": 1e6}, {}, r"leg\.B\.actuator\.supply_pressure: unknown key"),
])
def test_a_bad_leg_actuator_value_names_the_leg(own, table, message):
    document = translating_platform(100.0, (0.04, 0.05, 0.063))
    document["leg"][1]["actuator"] = own
    document["actuator"] |= table
    with pytest.raises(paradyn.ConfigError, match=rf"^document: {message}"):
        paradyn.config_from_document(document)


def test_a_leg_actuator_needs_the_actuator_table():
    document = translating_platform(100.0, (0.04, 0.05, 0.063))
    del document["actuator"]
    with pytest.raises(paradyn.ConfigError, match=r"^document: leg\.A\.actuator: set without an \[actuator\] table"):
        paradyn.config_from_document(document)


# --- the command ---------------------------------------------------------------------------------


def test_paradyn_size_without_an_actuator_table_is_one_line_and_writes_nothing(capsys, tmp_path):
    out = tmp_path / "out"
    code, text, err = run(capsys, "size", ROOT / "examples" / "tricept.toml", "--out", out)
    assert code == 2 and text == "" and err.count("\n") == 1
    assert err.startswith("paradyn: error: ") and "actuator: paradyn size needs an [actuator] table" in err
    assert not out.exists()


@pytest.mark.parametrize(("argv", "message"), [
    (("--map", "rz", "0", "1"), "--map: 'rz' is not a coordinate (one of rx, ry, tube)"),
    (("--map", "rx", "1", "0"), "--map rx: LO must be below HI, got 1 0"),
    (("--map", "rx", "0", "1", "--map", "ry", "0", "1", "--map", "tube", "0", "1"), "--map: at most two"),
])
def test_paradyn_size_refuses_a_bad_map(capsys, tmp_path, argv, message):
    config = tmp_path / "tricept.toml"
    config.write_text((ROOT / "examples" / "tricept.toml").read_text() + "\n[actuator]\nsupply_pressure = 21e6\n"
                      "dead_volume_cap = 1e-4\ndead_volume_rod = 1e-4\n")
    code, text, err = run(capsys, "size", config, "--out", tmp_path / "out", *argv)
    assert code == 2 and message in err and err.count("\n") == 1
    assert not (tmp_path / "out").exists()


def test_paradyn_size_sizes_for_every_motion(capsys, tmp_path):
    config = tmp_path / "tricept.toml"
    config.write_text((ROOT / "examples" / "tricept.toml").read_text() + "\n[actuator]\nsupply_pressure = 21e6\n"
                      "dead_volume_cap = 1e-4\ndead_volume_rod = 1e-4\n")
    robot = paradyn.Robot.from_config(config)
    t = np.linspace(0.0, 1.0, 101)
    q = robot.home + np.outer(np.sin(np.pi * t), [0.0, 0.15, 0.05])  # faster and further than the preset's
    fast = tmp_path / "fast.csv"
    fast.write_text("t,rx,ry,tube\n" + "".join(",".join(map(repr, map(float, (ti, *row)))) + "\n"
                                              for ti, row in zip(t, q)))
    code, text, err = run(capsys, "size", config, "--out", tmp_path / "one", "--map-points", "5")
    assert code == 0, err
    code, text, err = run(capsys, "size", config, "--motion", fast, "--out", tmp_path / "two", "--map-points", "5")
    assert code == 0, err
    assert "2 motions" in text.splitlines()[0]
    with open(tmp_path / "one" / "sizing.csv") as a, open(tmp_path / "two" / "sizing.csv") as b:
        one, two = list(csv.DictReader(a)), list(csv.DictReader(b))
    assert all(float(y["peak_push"]) >= float(x["peak_push"]) for x, y in zip(one, two))
    assert any(float(y["peak_speed"]) > float(x["peak_speed"]) for x, y in zip(one, two))
    with open(tmp_path / "two" / "frequencies.csv") as file:
        assert {row["motion"] for row in csv.DictReader(file)} == {"0", "1"}


def test_the_report_s_sizing_section_needs_an_actuator_table():
    config = paradyn.config_from_document({"actuator": HYDRAULICS})
    robot = paradyn.Robot.from_config(config)
    results = robot.run(MotionSource(config.trajectory, robot).whole())
    section = sizing_section(robot, config, results)
    assert section.startswith("<h2>Hydraulic legs: sizing and natural frequencies</h2>")
    assert "<th>A</th><th>B</th><th>C</th>" in section and "pump: peak flow" in section
    assert section.count("<img") == 1 and "data:image/png;base64," in section
    assert sizing_section(robot, paradyn.config_from_document({}), results) == ""
