"""Tests of the electric drives (paradyn.drive_sizing, the [drive] table,
``paradyn size`` with it): the motor's power against the legs' own powers
when nothing is lost, a screw's speed and torque by hand, the sized ratio
against a scan of ratios and against the speed limit, the config's checks
and the command's file."""

import csv
import math
import pathlib
import tomllib

import numpy as np
import pytest

import paradyn
from paradyn.cli import main
from paradyn.drive import Drive, LegDrive
from paradyn.drive_sizing import size_drives
from paradyn.io.config import config_from_document
from paradyn.io.sizing_csv import DRIVE_COLUMNS
from paradyn.runner import MotionSource

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"
MOTOR = {"rated_torque": 0.64, "peak_torque": 1.9, "max_speed": 628.0}


def preset_run(name):
    config = paradyn.load_config(EXAMPLES / f"{name}.toml")
    robot = paradyn.Robot.from_config(config)
    return robot, robot.run(MotionSource(config.trajectory, robot).whole())


def drive(**keys):
    values = {"efficiency": 0.9, "rotor_inertia": 0.0, **MOTOR, **keys}
    return Drive(**{name: values.get(name) for name in Drive.__dataclass_fields__})


def trapezoid(t, values):
    return float(np.sum((values[1:] + values[:-1]) * np.diff(t)) / 2)


def test_without_losses_the_motor_gives_what_the_legs_take():
    robot, run = preset_run("delta")
    out = size_drives(robot, drive(ratio=30.0, efficiency=1.0), [run])
    for i, leg in enumerate(out):
        power = run.power[:, i]  # the core's f * stroke_rate, leg by leg
        assert leg.peak_power == pytest.approx(max(power.max(), 0.0), rel=1e-12)
        assert leg.peak_regenerated_power == pytest.approx(max(-power.min(), 0.0), rel=1e-12)
        assert leg.regenerated_energy == pytest.approx(-trapezoid(run.t, np.minimum(power, 0.0)), rel=1e-12)
        assert leg.peak_speed == pytest.approx(30.0 * np.abs(run.stroke_rate[:, i]).max(), rel=1e-15)
        assert leg.peak_torque == pytest.approx(np.abs(run.force[:, i]).max() / 30.0, rel=1e-15)


def test_a_screw_turns_its_motor_two_pi_per_lead_and_loses_efficiency_both_ways():
    robot, run = preset_run("gough_stewart")
    lead, eta, inertia = 0.01, 0.8, 1e-4
    (leg, *_) = size_drives(robot, drive(lead=lead, efficiency=eta, rotor_inertia=inertia), [run])
    n = 2 * math.pi / lead
    f, v, a = run.force[:, 0], run.stroke_rate[:, 0], run.stroke_accel[:, 0]
    # By hand: the load's torque f L / (2 pi), over eta driving, times eta driven; the rotor's J n a.
    torque = np.where(f * v >= 0, f * lead / (2 * math.pi) / eta, f * lead / (2 * math.pi) * eta) + inertia * n * a
    assert leg.ratio == pytest.approx(n, rel=1e-15) and not leg.sized
    assert leg.peak_torque == pytest.approx(np.abs(torque).max(), rel=1e-12)
    assert leg.rms_torque == pytest.approx(math.sqrt(trapezoid(run.t, torque**2) / (run.t[-1] - run.t[0])), rel=1e-12)
    assert leg.peak_speed == pytest.approx(n * np.abs(v).max(), rel=1e-12)


def test_the_sized_ratio_has_the_least_rms_torque():
    robot, run = preset_run("delta")
    sized = size_drives(robot, drive(ratio="size", rotor_inertia=5e-5, max_speed=1e6), [run])
    for i, leg in enumerate(sized):
        assert leg.sized and leg.drive.ratio == leg.ratio
        scan = [size_drives(robot, drive(ratio=leg.ratio * k, rotor_inertia=5e-5, max_speed=1e6), [run])[i]
                for k in (0.9, 0.99, 1.01, 1.1)]
        assert all(other.rms_torque > leg.rms_torque for other in scan)


def test_a_sized_ratio_keeps_the_motor_within_its_largest_speed():
    robot, run = preset_run("delta")
    slow = size_drives(robot, drive(ratio="size", rotor_inertia=5e-5, max_speed=20.0), [run])
    for i, leg in enumerate(slow):
        assert leg.peak_speed == pytest.approx(20.0, rel=1e-12)  # the speed limit, not the inertia, sets it
        assert leg.ratio == pytest.approx(20.0 / np.abs(run.stroke_rate[:, i]).max(), rel=1e-12)
        assert leg.margins["peak_speed"] == pytest.approx(0.0, abs=1e-12)


def test_a_leg_s_own_drive_takes_the_place_of_the_table_s():
    robot, run = preset_run("delta")
    own = [LegDrive(), LegDrive(ratio=20.0), LegDrive(rated_torque=0.01)]
    a, b, c = size_drives(robot, drive(ratio=40.0), [run], own)
    assert (a.ratio, b.ratio, c.ratio) == (40.0, 20.0, 40.0)
    assert c.margins["rms_torque"] < 0 and c.problems[0].startswith("RMS torque beyond the motor's rating")
    assert not a.problems


def config_with_drive(name, drive_text, extra=""):
    text = (EXAMPLES / f"{name}.toml").read_text(encoding="utf-8") + f"\n[drive]\n{drive_text}\n" + extra
    return config_from_document(tomllib.loads(text), label=f"{name}.toml")


@pytest.mark.parametrize("name, text, message", [
    ("delta", 'ratio = 30.0\nefficiency = 1.5\nrated_torque = 1.0\npeak_torque = 2.0\nmax_speed = 600.0',
     "delta.toml: drive.efficiency: must be at most 1, got 1.5"),
    ("delta", 'ratio = 30.0\nrated_torque = 1.0\npeak_torque = 2.0\nmax_speed = 600.0\nrated_speed = 700.0',
     "delta.toml: drive.rated_speed: must be at most max_speed (600.0), got 700.0"),
    ("delta", 'ratio = 30.0\nrated_torque = 1.0\nmax_speed = 600.0', "delta.toml: drive.peak_torque: required"),
    ("delta", 'ratio = -3.0\nrated_torque = 1.0\npeak_torque = 2.0\nmax_speed = 600.0',
     "delta.toml: drive.ratio: must be positive, got -3.0"),
    ("delta", 'ratio = "big"\nrated_torque = 1.0\npeak_torque = 2.0\nmax_speed = 600.0',
     'delta.toml: drive.ratio: expected a number or "size", got string "big"'),
])
def test_a_bad_drive_is_one_line_naming_the_key(name, text, message):
    with pytest.raises(paradyn.ConfigError) as error:
        config_with_drive(name, text)
    assert str(error.value) == message


def test_a_leg_s_drive_needs_the_table():
    document = tomllib.loads((EXAMPLES / "delta.toml").read_text(encoding="utf-8"))
    document["leg"][0]["drive"] = {"ratio": 20.0}
    with pytest.raises(paradyn.ConfigError, match=r"^delta.toml: leg.A.drive: set without a \[drive\] table"):
        config_from_document(document, label="delta.toml")


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_paradyn_size_writes_each_motor_s_row(capsys, tmp_path):
    config = tmp_path / "delta.toml"
    config.write_text((EXAMPLES / "delta.toml").read_text(encoding="utf-8") + '\n[drive]\nratio = "size"\n'
                      'rotor_inertia = 5e-5\nrated_torque = 0.64\npeak_torque = 1.9\nmax_speed = 628.0\n',
                      encoding="utf-8")
    code, out, err = run(capsys, "size", config, "--out", tmp_path / "out")
    assert code == 0 and err == ""
    with open(tmp_path / "out" / "sizing.csv", encoding="utf-8") as file:
        rows = list(csv.DictReader(file))
    assert list(rows[0]) == list(DRIVE_COLUMNS) and [row["leg"] for row in rows] == ["A", "B", "C"]
    assert all(row["sized"] == "ratio" and row["lead"] == "" for row in rows)
    robot, results = preset_run("delta")
    expected = size_drives(robot, drive(ratio="size", rotor_inertia=5e-5), [results])
    for row, leg in zip(rows, expected):
        assert float(row["rms_torque"]) == leg.rms_torque and float(row["ratio"]) == leg.ratio
    assert "peak torque" in out and "wrote" in out


@pytest.mark.parametrize("name, drive_text, message", [
    ("delta", "lead = 0.01\nrated_torque = 1.0\npeak_torque = 2.0\nmax_speed = 600.0",
     "drive.ratio: required for leg A, whose motor turns a gearbox (or leg.A.drive.ratio)"),
    ("gough_stewart", "ratio = 30.0\nrated_torque = 1.0\npeak_torque = 2.0\nmax_speed = 600.0",
     "drive.lead: required for leg A, whose motor turns a screw (or leg.A.drive.lead)"),
])
def test_paradyn_size_names_the_transmission_a_leg_lacks_and_writes_nothing(capsys, tmp_path, name, drive_text,
                                                                             message):
    config = tmp_path / f"{name}.toml"
    config.write_text((EXAMPLES / f"{name}.toml").read_text(encoding="utf-8") + f"\n[drive]\n{drive_text}\n",
                      encoding="utf-8")
    code, out, err = run(capsys, "size", config, "--out", tmp_path / "out")
    assert code != 0 and out == "" and err.count("\n") == 1 and err.startswith(f"paradyn: error: {config}: {message}")
    assert not (tmp_path / "out").exists()


def test_a_rus_leg_without_a_drive_is_told_to_give_one(capsys, tmp_path):
    code, out, err = run(capsys, "size", EXAMPLES / "delta.toml", "--out", tmp_path / "out")
    assert code != 0 and out == "" and "leg A: a RUS leg has no hydraulic cylinder: give a [drive] table" in err
    assert not (tmp_path / "out").exists()
