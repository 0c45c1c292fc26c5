"""Tests of ``paradyn simulate``: its files, its table, the options of the
controllers, and bad input."""

import re

import numpy as np
import pytest

import paradyn
from paradyn.cli import main
from paradyn.io.results_csv import read_results_csv

# One second of the paper's robot at 500 Hz: quick, and long enough for the
# controllers to differ.
SHORT = "[trajectory]\nduration = 1.0\nsamples = 101\n"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def short_config(tmp_path):
    path = tmp_path / "short.toml"
    path.write_text(SHORT)
    return path


def table_cell(out, quantity, run_label):
    """The printed table's value of `quantity` (its row) for the run `run_label` (its column)."""
    rows = [re.split(r"\s{2,}", line.strip()) for line in out.splitlines()]
    header = next(row for row in rows if row[0] == "tracking error")
    row = next(row for row in rows if row[0] == quantity)
    return float(row[header.index(run_label)])


def test_simulate_writes_the_runs_and_their_errors(capsys, tmp_path, short_config):
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "simulate", short_config, "--out", out_dir, "--rate", 500)
    assert code == 0 and err == "", err
    assert {p.name for p in out_dir.iterdir()} == {"simulation.csv", "tracking.png", "simulation_force.png"}
    table = read_results_csv(out_dir / "simulation.csv")
    t = table["t"]
    np.testing.assert_allclose(t, np.linspace(0.0, 1.0, 501), rtol=0, atol=1e-15)
    # The reference is eq. (5) at the simulation's times (not resampled from the 101 samples).
    motion = paradyn.cosine_motion(t, home_height=0.75)
    for j, name in enumerate(("z", "alpha1", "alpha2")):
        np.testing.assert_array_equal(table[f"{name}_ref"], motion.q[:, j])
    assert list(table)[4:] == [f"{run}_{c}" for run in ("computed_torque", "stroke_pd")
                               for c in ("z", "alpha1", "alpha2", "force_A", "force_B", "force_C")]
    ct_error = np.abs(np.column_stack([table[f"computed_torque_{c}"] for c in ("z", "alpha1", "alpha2")])
                      - motion.q).max(axis=0)
    pd_error = np.abs(np.column_stack([table[f"stroke_pd_{c}"] for c in ("z", "alpha1", "alpha2")])
                      - motion.q).max(axis=0)
    assert (ct_error < 1e-4).all() and (pd_error > 100 * ct_error).all()
    # The table prints the same largest errors, in mm and degrees.
    assert table_cell(out, "max |e_z| (mm)", "computed torque") == pytest.approx(1e3 * ct_error[0], rel=1e-2)
    assert table_cell(out, "max |e_alpha1| (deg)", "computed torque") == pytest.approx(np.degrees(ct_error[1]),
                                                                                       rel=1e-2)
    assert table_cell(out, "max |e_alpha2| (deg)", "stroke PD") == pytest.approx(np.degrees(pd_error[2]), rel=1e-2)
    assert max(len(line) for line in out.splitlines()[1:-1]) <= 100  # a terminal's width
    assert out.splitlines()[-1].startswith(f"wrote {out_dir / 'simulation.csv'}")


def test_a_wrong_payload_worsens_computed_torque(capsys, tmp_path, short_config):
    errors = []
    for payload in (1.0, 1.5):
        code, out, err = run(capsys, "simulate", short_config, "--out", tmp_path / str(payload), "--rate", 500,
                             "--controller", "computed_torque", "--payload", payload)
        assert code == 0, err
        errors.append(table_cell(out, "max |e_z| (mm)", "computed torque"))
    assert errors[1] > 100 * errors[0]
    assert "the controllers' payload x1.5" in out


def test_open_loop_and_the_unforced_run(capsys, tmp_path, short_config):
    code, out, err = run(capsys, "simulate", short_config, "--out", tmp_path / "o", "--rate", 500,
                         "--controller", "open_loop", "--controller", "unforced")
    assert code == 0, err
    drift = next(line for line in out.splitlines() if line.startswith("unforced run: energy drift"))
    assert abs(float(drift.split()[4])) < 1e-8
    table = read_results_csv(tmp_path / "o" / "simulation.csv")
    np.testing.assert_array_equal(table["unforced_force_A"], 0.0)


def test_a_run_that_stops_fails_or_warns(capsys, tmp_path):
    config = tmp_path / "limited.toml"
    config.write_text(SHORT + "[limits]\nstroke_min = -0.05\n")
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "simulate", config, "--out", out_dir, "--rate", 500, "--controller", "unforced")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "unforced: simulation stopped: t = " in err and "limits.stroke_min = -0.05" in err
    assert not out_dir.exists()
    code, out, err = run(capsys, "simulate", config, "--out", out_dir, "--rate", 500, "--controller", "unforced",
                         "--controller", "computed_torque", "--on-stop", "warn")
    assert code == 0 and err.startswith("paradyn: warning: unforced: simulation stopped")
    lines = (out_dir / "simulation.csv").read_text().splitlines()
    assert lines[0].split(",")[4:7] == ["unforced_z", "unforced_alpha1", "unforced_alpha2"]
    assert lines[-1].split(",")[4:10] == [""] * 6 and "" not in lines[-1].split(",")[10:]


@pytest.mark.parametrize("argv, fragment", [
    (("--rate", "0"), "--rate: expected a positive number"),
    (("--payload", "-1"), "--payload: expected a positive number"),
    (("--delay", "-0.1"), "--delay: expected a number >= 0"),
    (("--controller", "lqr"), "--controller: invalid choice: 'lqr'"),
    (("--bandwidth", "nan"), "--bandwidth: expected a finite number"),
])
def test_bad_options_are_one_line(capsys, tmp_path, argv, fragment):
    code, out, err = run(capsys, "simulate", "--out", tmp_path / "out", *argv)
    assert code == 2 and out == "" and err.startswith("paradyn: error: ") and err.count("\n") == 1
    assert fragment in err, err
    assert not (tmp_path / "out").exists()


def test_a_symmetric_log_axis_has_no_ticks_crowding_its_linear_band():
    from matplotlib.figure import Figure

    from paradyn.viz.simulation_plots import _decade_ticks

    ax = Figure().subplots()
    ax.plot([0, 1, 2], [3e-4, -6.2, 1.0])
    ax.set_yscale("symlog", linthresh=3e-4)
    _decade_ticks(ax, 3e-4, 6.2)
    ticks = ax.get_yticks()
    assert 0.0 in ticks and not any(0 < abs(t) < 3e-3 for t in ticks)  # 10x the band's half-width at least
    assert max(ticks) >= 1.0 and min(ticks) <= -1.0
