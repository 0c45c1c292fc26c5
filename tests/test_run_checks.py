"""paradyn run's checks at every sample: reactions.csv, joint limits (error and
warn), the singularity threshold, chunked runs, determinism and interrupts."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest
from test_cli import assert_one_line_error, run, snapshot

import paradyn
from paradyn import runner
from paradyn.io.results_csv import COLUMNS, REACTION_COLUMNS, read_results_csv


def write_config(tmp_path, text):
    path = tmp_path / "robot.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_reactions_csv_columns_and_values(tmp_path, capsys):
    code, out, _ = run(capsys, "run", "--reactions", "--out", tmp_path)
    assert code == 0 and "peak |ball joint force|" in out
    table = read_results_csv(tmp_path / "reactions.csv")
    assert tuple(table) == REACTION_COLUMNS
    assert REACTION_COLUMNS[:4] == ("t", "ball_force_A_x", "ball_force_A_y", "ball_force_A_z")
    assert REACTION_COLUMNS[-4] == "platform_hooke_moment_z"
    assert REACTION_COLUMNS[-3:] == ("newton_euler_force_A", "newton_euler_force_B", "newton_euler_force_C")
    robot = paradyn.Robot()
    motion = paradyn.cosine_motion(np.linspace(0, 3, 301), home_height=robot.home_height)
    res = robot.run(motion, method="newton_euler")
    assert table["hooke_moment_B_y"].tobytes() == res.hooke_moment[:, 1, 1].tobytes()
    assert table["passive_prismatic_force_z"].tobytes() == res.passive_prismatic_force[:, 2].tobytes()
    assert (tmp_path / "reactions.png").stat().st_size > 0
    # A later run without --reactions leaves no stale reactions file behind.
    assert run(capsys, "run", "--out", tmp_path)[0] == 0
    assert not (tmp_path / "reactions.csv").exists()


def test_limit_error_names_time_leg_joint_value_and_limit(tmp_path, capsys):
    config = write_config(tmp_path, "[limits]\nstroke_max = 0.2\n")
    out = tmp_path / "out"
    assert_one_line_error(*run(capsys, "run", config, "--out", out),
                          "t = 0.9 s (sample 90), leg B: stroke 0.200428", "above limits.stroke_max = 0.2 m")
    assert not out.exists()


@pytest.mark.parametrize("limit, fragment", [
    ("force_max = 100.0", "|force|"),
    ("stroke_min = 0.01", "below limits.stroke_min"),
    ("hooke_angle_max = 0.1", "Hooke joint angle"),
    ("ball_angle_max = 1.0", "ball joint angle"),
    ("platform_tilt_max = 0.3", "platform tilt"),
])
def test_each_limit_is_checked(tmp_path, capsys, limit, fragment):
    config = write_config(tmp_path, f"[limits]\n{limit}\n")
    assert_one_line_error(*run(capsys, "run", config, "--out", tmp_path / "out"), fragment)


def test_warn_mode_reports_first_and_worst_and_flags_samples(tmp_path, capsys):
    config = write_config(tmp_path, "[limits]\nstroke_max = 0.2\nforce_max = 100.0\n")
    code, out, err = run(capsys, "run", config, "--on-limit", "warn", "--out", tmp_path / "out")
    assert code == 0
    warnings = err.splitlines()
    assert len(warnings) == 2  # one per violated limit and leg
    assert any("limits.stroke_max = 0.2 m exceeded by leg B" in w and "first at t = 0.9 s" in w
               and "worst at t = 1.5 s" in w for w in warnings)
    table = read_results_csv(tmp_path / "out" / "results.csv")
    assert list(table)[:len(COLUMNS)] == list(COLUMNS)
    flagged = (table["stroke_B"] > 0.2) | (np.abs(table["force_A"]) > 100.0)
    np.testing.assert_array_equal(table["limit_violated"], flagged.astype(float))
    assert flagged.any() and not flagged.all()


def test_on_limit_in_the_config(tmp_path, capsys):
    config = write_config(tmp_path, '[limits]\nstroke_max = 0.2\non_limit = "warn"\n')
    assert run(capsys, "run", config, "--out", tmp_path / "out")[0] == 0


def test_singularity_threshold_stops_the_run(tmp_path, capsys):
    # Legs nearly flat at the lowest point of the motion: the Hooke-joint systems
    # become ill-conditioned long before they are exactly singular.
    config = write_config(tmp_path, "[trajectory]\nz_amplitude = -0.374\nalpha1_amplitude = 0.0\n"
                                    "alpha2_amplitude = 0.0\n[limits]\nsingularity_condition = 50.0\n")
    assert_one_line_error(*run(capsys, "run", config, "--out", tmp_path / "out"),
                          "leg A: Hooke joint singular (leg axis along its first axis): singularity measure",
                          "above limits.singularity_condition 50")
    # the default threshold lets the same motion through, with its condition numbers
    config = write_config(tmp_path, "[trajectory]\nz_amplitude = -0.374\nalpha1_amplitude = 0.0\n"
                                    "alpha2_amplitude = 0.0\n")
    assert run(capsys, "run", config, "--out", tmp_path / "ok")[0] == 0
    cond = read_results_csv(tmp_path / "ok" / "results.csv")["jacobian_cond"]
    assert np.all(np.isfinite(cond)) and cond.max() > cond.min() >= 1.0


def test_chunked_run_equals_one_batch(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(runner, "CHUNK", 37)
    monkeypatch.setattr(runner.MotionSource.chunks, "__defaults__", (37,))
    monkeypatch.setattr(runner, "PLOT_SAMPLES", 50)
    config = write_config(tmp_path, "[trajectory]\nsamples = 1001\n")
    assert run(capsys, "run", config, "--out", tmp_path / "chunked", "--reactions")[0] == 0
    robot = paradyn.Robot()
    motion = paradyn.cosine_motion(np.linspace(0, 3, 1001), home_height=robot.home_height)
    whole = robot.run(motion, method="newton_euler")
    table = read_results_csv(tmp_path / "chunked" / "results.csv")
    assert len(table["t"]) == 1001
    assert table["t"].tobytes() == whole.t.tobytes()
    assert table["force_C"].tobytes() == whole.force[:, 2].tobytes()


def test_the_motion_of_a_papers_config_is_eq_5_bit_for_bit(tmp_path):
    """The trajectory of a config runs by coordinate names from the robot's
    home; for the paper's robot that is the paper's eq. (5), every bit."""
    config = paradyn.load_config(write_config(
        tmp_path, "[trajectory]\nz_amplitude = -0.05\nalpha2_amplitude = -0.1\nsamples = 97\n"))
    robot = paradyn.Robot()
    source = runner.MotionSource(config.trajectory, robot)
    expected = paradyn.cosine_motion(np.linspace(0, 3, 97), home_height=robot.home_height, z_amplitude=-0.05,
                                     alpha2_amplitude=-0.1)
    chunks = list(source.chunks(40))
    assert [offset for offset, _ in chunks] == [0, 40, 80]
    for name in ("t", "q", "qd", "qdd"):
        joined = np.concatenate([getattr(chunk, name) for _, chunk in chunks])
        assert joined.tobytes() == getattr(expected, name).tobytes() == getattr(source.whole(), name).tobytes()


def test_results_are_bit_identical_across_runs_and_thread_counts(tmp_path):
    robot = paradyn.Robot()
    motion = paradyn.cosine_motion(np.linspace(0, 3, 30001), home_height=robot.home_height)
    one = robot.run(motion, threads=1)
    for threads in (1, 2, 3):
        other = robot.run(motion, threads=threads)
        for key in one:
            assert one[key].tobytes() == other[key].tobytes(), (key, threads)


def test_interrupt_leaves_the_earlier_results(tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"
    assert run(capsys, "run", "--out", out)[0] == 0
    before = snapshot(out)
    monkeypatch.setattr(runner.MotionSource.chunks, "__defaults__", (50,))
    calls = []
    original = paradyn.Robot.run

    def interrupted(self, motion, **options):
        calls.append(1)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return original(self, motion, **options)

    monkeypatch.setattr(paradyn.Robot, "run", interrupted)
    code, _, err = run(capsys, "run", "--out", out, "--reactions")
    assert code == 130 and "interrupted" in err
    assert snapshot(out) == before  # no partial file, no temporary file, no reactions.csv


def test_large_run_in_bounded_memory(tmp_path):
    # 300 000 samples would hold about 1 GB of arrays at once; in chunks the
    # whole command stays far below that.
    config = write_config(tmp_path, "[trajectory]\nsamples = 300000\n")
    # VmHWM, the child's own peak: ru_maxrss would count this process's
    # memory at the spawn.
    script = ("import sys; from paradyn.cli import main; code = main(sys.argv[1:]); "
              "print(next(l.split()[1] for l in open('/proc/self/status') if l.startswith('VmHWM:'))); "
              "sys.exit(code)")
    done = subprocess.run([sys.executable, "-c", script, "run", str(config), "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, check=True)
    peak_mb = int(done.stdout.split()[-1]) / 1024
    assert peak_mb < 450, peak_mb
    with open(tmp_path / "out" / "results.csv", "rb") as file:
        assert sum(1 for _ in file) == 300001


def test_a_reaction_zero_by_construction_is_a_sentence_not_rows_of_zeros(tmp_path, capsys):
    # The Gough-Stewart's passive chain is a choice of frames with massless
    # bodies: it carries nothing, and its round-off is not printed as values.
    config = pathlib.Path(__file__).resolve().parent.parent / "examples" / "gough_stewart.toml"
    code, out, _ = run(capsys, "run", config, "--reactions", "--out", tmp_path)
    assert code == 0
    lines = out.splitlines()
    assert not any(line.startswith("peak |chain joint") for line in lines)
    assert ("zero along the motion (below 1e-09 of the peak force, round-off): chain joint force (x, y, z, yaw, "
            "pitch, roll); chain joint moment (x, y, z, yaw, pitch, roll)") in out.replace("\n  ", " ").splitlines()
    hooke = next(line for line in lines if line.startswith("peak |Hooke joint moment|")).split()[4:-2]
    robot = paradyn.Robot.from_config(config)
    peaks = np.abs(read_results_csv(tmp_path / "reactions.csv")["hooke_moment_A_x"])  # small, not zero
    assert float(hooke[0]) > 0 and peaks.max() > 0 and len(hooke) == len(robot.legs)
    assert "0.00" not in hooke
