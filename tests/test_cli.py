"""Tests of the paradyn command: the default run, one-line errors that write
nothing, and the help texts."""

import contextlib
import errno
import io
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import paradyn
from paradyn import schema
from paradyn.cli import main
from paradyn.io.results_csv import read_results_csv
from presets import EXAMPLES, WITH_PAPER

HEADER_PREFIX = (
    "t,z,alpha1,alpha2,z_dot,alpha1_dot,alpha2_dot,z_ddot,alpha1_ddot,alpha2_ddot,lambda_D,"
    "stroke_A,stroke_rate_A,stroke_accel_A,phi10_A,phi21_A,force_A,power_A,"
    "stroke_B,stroke_rate_B,stroke_accel_B,phi10_B,phi21_B,force_B,power_B,"
    "stroke_C,stroke_rate_C,stroke_accel_C,phi10_C,phi21_C,force_C,power_C"
)
OUTPUT_FILES = ("results.csv", "power.png", "force.png", "stroke.png")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SUMMARY_HEADER = "actuator  peak |force| (N)  peak |power| (W)  stroke range (m)"


def run(capsys, *argv):
    """main(argv) in-process: (exit code, stdout, stderr)."""
    code = main([str(arg) for arg in argv])
    out, err = capsys.readouterr()
    return code, out, err


def snapshot(folder):
    """{file name: bytes} of every file in `folder`."""
    return {path.name: path.read_bytes() for path in sorted(folder.iterdir())}


def assert_one_line_error(code, out, err, *fragments):
    assert code == 2
    assert out == ""
    assert err.startswith("paradyn: error: ") and err.endswith("\n")
    assert err.count("\n") == 1, err
    assert "Traceback" not in err
    for fragment in fragments:
        assert fragment in err, (fragment, err)


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    """`paradyn run --out DIR` in-process: (exit code, stdout, DIR)."""
    out_dir = tmp_path_factory.mktemp("default") / "out"
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(["run", "--out", str(out_dir)])
    return code, stdout.getvalue(), out_dir


@pytest.fixture(scope="module")
def paper_results():
    robot = paradyn.Robot()
    t = np.linspace(0.0, 3.0, 301)
    return robot.run(paradyn.cosine_motion(t, home_height=robot.home_height))


# ---------------------------------------------------------------- the default run

def test_default_run_writes_results_csv_and_plots(default_run):
    code, _, out_dir = default_run
    assert code == 0
    assert sorted(os.listdir(out_dir)) == sorted(OUTPUT_FILES)
    lines = (out_dir / "results.csv").read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith(HEADER_PREFIX)
    assert len(lines) == 1 + 301
    for name in OUTPUT_FILES[1:]:
        data = (out_dir / name).read_bytes()
        assert data.startswith(PNG_SIGNATURE) and len(data) > 10_000, name


def test_default_run_prints_the_summary_and_the_files(default_run, paper_results):
    _, stdout, out_dir = default_run
    lines = stdout.splitlines()
    assert "the paper's example (section 4)" in lines[0] and "301 samples" in lines[0]
    table = lines[lines.index(SUMMARY_HEADER) + 1:][:3]
    for i, (line, leg) in enumerate(zip(table, "ABC")):
        name, force, power, low, dots, high = line.split()
        assert (name, dots) == (leg, "..")
        assert float(force) == round(np.max(np.abs(paper_results.force[:, i])), 2)
        assert float(power) == round(np.max(np.abs(paper_results.power[:, i])), 3)
        assert float(low) == round(paper_results.stroke[:, i].min(), 4)
        assert float(high) == round(paper_results.stroke[:, i].max(), 4)
    assert lines[-1].startswith("wrote ")
    for name in OUTPUT_FILES:
        assert str(out_dir / name) in lines[-1]


def test_results_csv_holds_the_library_values_bit_for_bit(default_run, paper_results):
    read = read_results_csv(default_run[2] / "results.csv")
    expected = {"t": paper_results.t, "lambda_D": paper_results.lambda_D}
    for key, suffix in (("q", ""), ("qd", "_dot"), ("qdd", "_ddot")):
        for j, name in enumerate(("z", "alpha1", "alpha2")):
            expected[name + suffix] = paper_results[key][:, j]
    for i, leg in enumerate("ABC"):
        for key in ("stroke", "stroke_rate", "stroke_accel", "phi10", "phi21", "force", "power"):
            expected[f"{key}_{leg}"] = paper_results[key][:, i]
    expected["jacobian_cond"] = paper_results.jacobian_cond
    assert set(expected) == set(read)
    for name, values in expected.items():
        assert read[name].tobytes() == np.ascontiguousarray(values).tobytes(), name


def test_installed_command_runs_the_default_into_paradyn_out(tmp_path, default_run):
    command = shutil.which("paradyn")
    assert command, "the paradyn command is not installed (pip install .)"
    done = subprocess.run([command, "run"], cwd=tmp_path, capture_output=True, text=True,
                          check=False, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stderr == ""
    assert SUMMARY_HEADER in done.stdout
    out_dir = tmp_path / "paradyn-out"
    assert sorted(os.listdir(out_dir)) == sorted(OUTPUT_FILES)
    expected = (default_run[2] / "results.csv").read_bytes()
    assert (out_dir / "results.csv").read_bytes() == expected


def test_python_dash_m_paradyn(tmp_path):
    done = subprocess.run([sys.executable, "-m", "paradyn", "run", "--bogus"], cwd=tmp_path,
                          capture_output=True, text=True, check=False, timeout=300)
    assert done.returncode == 2
    assert done.stderr.startswith("paradyn: error: unrecognized arguments: --bogus")


def test_csv_trajectory_of_the_same_samples_gives_the_same_results(tmp_path, default_run):
    # The motion columns of results.csv, with exact derivatives, as a motion file.
    read = read_results_csv(default_run[2] / "results.csv")
    names = HEADER_PREFIX.split(",")[:10]
    rows = zip(*(read[name].tolist() for name in names))
    (tmp_path / "motion.csv").write_text(
        ",".join(names) + "\n" + "".join(",".join(map(repr, row)) + "\n" for row in rows),
        encoding="utf-8")
    (tmp_path / "robot.toml").write_text('[trajectory]\nkind = "csv"\nfile = "motion.csv"\n',
                                         encoding="utf-8")
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(["run", str(tmp_path / "robot.toml"), "--out", str(tmp_path / "out")])
    assert code == 0
    assert f"motion file {tmp_path / 'motion.csv'}" in stdout.getvalue()
    expected = (default_run[2] / "results.csv").read_bytes()
    assert (tmp_path / "out" / "results.csv").read_bytes() == expected


def test_a_new_run_replaces_results_csv_whole(tmp_path, capsys, default_run):
    out_dir = tmp_path / "out"
    shutil.copytree(default_run[2], out_dir)
    (tmp_path / "short.toml").write_text("[trajectory]\nsamples = 11\n", encoding="utf-8")
    code, _, _ = run(capsys, "run", tmp_path / "short.toml", "--out", out_dir)
    assert code == 0
    lines = (out_dir / "results.csv").read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith(HEADER_PREFIX)
    assert len(lines) == 1 + 11
    assert sorted(os.listdir(out_dir)) == sorted(OUTPUT_FILES)  # no temporary file left


# ---------------------------------------------------------------- bad input

MOTION_HEADER = "t,z,alpha1,alpha2\n"
CSV_TRAJECTORY = '[trajectory]\nkind = "csv"\nfile = "motion.csv"\n'

BAD_RUNS = {
    "unknown key": (
        {"robot.toml": "[cylinder]\nmas = 2.5\n"},
        ["robot.toml: cylinder.mas: unknown key (did you mean cylinder.mass?)"],
    ),
    "wrong type": (
        {"robot.toml": '[platform]\nmass = "heavy"\n'},
        ['robot.toml: platform.mass: expected a number, got string "heavy"'],
    ),
    "negative mass": (
        {"robot.toml": "[piston]\nmass = -1.5\n"},
        ["robot.toml: piston.mass", "positive"],
    ),
    "missing config file": ({}, ["robot.toml: cannot read: No such file or directory"]),
    "missing motion file": (
        {"robot.toml": CSV_TRAJECTORY},
        ["robot.toml: trajectory.file: no such file: ", "motion.csv"],
    ),
    "bad cell in the motion file": (
        {"robot.toml": CSV_TRAJECTORY,
         "motion.csv": MOTION_HEADER + "".join(
             f"{t},{'abc' if t == 2 else 0.75},0.0,0.0\n" for t in range(8))},
        ["motion.csv: line 4, column z: not a number: 'abc'"],
    ),
    "too many samples": (
        {"robot.toml": "[trajectory]\nsamples = 4611686018427387904\n"},
        ["robot.toml: trajectory.samples: must be at most"],
    ),
    # z = l1 + l6 + 2 z* = 0 at t = T / 3 with level angles: every leg lies
    # flat on the base, along its Hooke joint's first axis.
    "a leg horizontal": (
        {"robot.toml": "[trajectory]\nz_amplitude = -0.5\nalpha1_amplitude = 0.0\n"
                       "alpha2_amplitude = 0.0\n"},
        ["robot.toml: motion of eq. (5): t = 1 s (sample 100), leg A: Hooke joint singular"],
    ),
    "a leg horizontal in the motion file": (
        {"robot.toml": CSV_TRAJECTORY,
         "motion.csv": MOTION_HEADER + "".join(
             f"{t},{z},0.0,0.0\n" for t, z in enumerate([0.75, 0.6, 0.3, 0.0, 0.3, 0.6, 0.75]))},
        ["robot.toml: motion file ", "motion.csv: t = 3 s (sample 3), leg A: Hooke joint singular"],
    ),
}


@pytest.mark.parametrize("case", BAD_RUNS)
def test_bad_input_is_one_line_exit_2_and_writes_nothing(tmp_path, capsys, case):
    files, fragments = BAD_RUNS[case]
    for name, text in files.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "run", tmp_path / "robot.toml", "--out", out_dir)
    assert_one_line_error(code, out, err, *fragments)
    assert not out_dir.exists()


def test_a_failed_run_keeps_the_earlier_results(tmp_path, capsys, default_run):
    out_dir = tmp_path / "out"
    shutil.copytree(default_run[2], out_dir)
    before = snapshot(out_dir)
    files, fragments = BAD_RUNS["a leg horizontal"]
    (tmp_path / "robot.toml").write_text(files["robot.toml"], encoding="utf-8")
    assert_one_line_error(*run(capsys, "run", tmp_path / "robot.toml", "--out", out_dir),
                          *fragments)
    assert snapshot(out_dir) == before


def test_a_failure_while_writing_keeps_the_earlier_results_csv(tmp_path, capsys, default_run,
                                                               monkeypatch):
    out_dir = tmp_path / "out"
    shutil.copytree(default_run[2], out_dir)
    before = snapshot(out_dir)

    def disk_full(fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", disk_full)
    result = run(capsys, "run", "--out", out_dir)
    monkeypatch.undo()
    assert_one_line_error(*result, f"cannot write {out_dir / 'results.csv'}: No space left")
    assert snapshot(out_dir) == before  # no partial results.csv, no temporary file


def test_out_is_an_existing_file(tmp_path, capsys):
    (tmp_path / "taken").write_text("", encoding="utf-8")
    assert_one_line_error(*run(capsys, "run", "--out", tmp_path / "taken"),
                          f"--out {tmp_path / 'taken'}: exists and is not a folder")


def test_out_below_a_file(tmp_path, capsys):
    (tmp_path / "taken").write_text("", encoding="utf-8")
    assert_one_line_error(*run(capsys, "run", "--out", tmp_path / "taken" / "out"),
                          "cannot create the folder: Not a directory")


def test_out_not_writable(unprivileged):
    out_dir = unprivileged.path / "out"

    def attempt():  # as a user whom the folder's mode binds, also when the suite runs as root
        out_dir.mkdir(mode=0o500)
        stdout, stderr = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            code = main(["run", "--out", str(out_dir)])
        return code, stdout.getvalue(), stderr.getvalue(), os.listdir(out_dir)

    code, out, err, written = unprivileged.run(attempt)
    assert_one_line_error(code, out, err, f"cannot write {out_dir / 'results.csv'}: Permission denied")
    assert written == []


@pytest.mark.parametrize("argv, fragment", [
    ([], "the following arguments are required: COMMAND (see 'paradyn --help')"),
    (["walk"], "invalid choice: 'walk'"),
    (["run", "a.toml", "b.toml"], "unrecognized arguments: b.toml"),
    (["run", "--out"], "argument --out: expected one argument (see 'paradyn run --help')"),
])
def test_bad_command_lines_are_one_line_exit_2(capsys, argv, fragment):
    assert_one_line_error(*run(capsys, *argv), fragment)


# ---------------------------------------------------------------- help

def test_help_says_what_the_tool_computes_and_writes(capsys):
    code, out, err = run(capsys, "--help")
    assert code == 0 and err == ""
    for fragment in ("usage: paradyn", "Zhang", "forces and powers", "paper's example",
                     "section 4", "eq. (5)", "results.csv", "power.png", "force.png",
                     "stroke.png", "paradyn-out", "examples:", "paradyn run robot.toml --out"):
        assert fragment in out, fragment


def test_run_help_explains_the_default_run_the_files_and_the_errors(capsys):
    code, out, err = run(capsys, "run", "--help")
    assert code == 0 and err == ""
    for fragment in ("usage: paradyn run [-h] [--out DIR] [--reactions]", "section 4", "eq. (5)",
                     "pi/12", "301 samples", "stroke_X", "force_X", "power_X", "Figs. 3-5",
                     "--out DIR", "default: paradyn-out", "paradyn: error:", "exit code 2",
                     "python -m pydoc paradyn.schema", "examples:"):
        assert fragment in out, fragment


def test_the_pydoc_command_of_the_help_lists_every_key():
    """What the run help points to for "all keys" works and lists them."""
    done = subprocess.run([sys.executable, "-m", "pydoc", "paradyn.schema"], capture_output=True, text=True,
                          timeout=60, env={**os.environ, "PAGER": "cat"})
    assert done.returncode == 0, done.stderr
    for key in schema.PAPER:
        assert f"    {key.path} (" in done.stdout, key.path


def test_version(capsys):
    code, out, _ = run(capsys, "--version")
    assert (code, out) == (0, f"paradyn {paradyn.__version__}\n")


@pytest.mark.parametrize("quiet", [False, True])
def test_the_progress_bar_counts_every_sample_once(tmp_path, monkeypatch, quiet):
    import paradyn.runner

    bars = []

    class Bar:
        def __init__(self, total, unit, enabled):
            self.n, self.total, self.unit, self.enabled, self.closed = 0, total, unit, enabled, False
            bars.append(self)

        def update(self, n):
            self.n += n

        def close(self):
            self.closed = True

    monkeypatch.setattr(paradyn.runner, "progress_bar", Bar)
    assert main(["run", "--out", str(tmp_path / "out")] + ["--quiet"] * quiet) == 0
    samples = len(read_results_csv(tmp_path / "out" / "results.csv")["t"])
    assert [(bar.n, bar.total, bar.unit, bar.enabled, bar.closed) for bar in bars] == [
        (samples, samples, "samples", not quiet, True)]


@pytest.mark.parametrize("name", WITH_PAPER)
def test_what_a_run_prints_fits_a_terminal(tmp_path, capsys, name):
    assert main(["run", str(EXAMPLES / f"{name}.toml"), "--out", str(tmp_path / "out"), "--reactions"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"paradyn: {EXAMPLES / name}.toml") and lines[-1].startswith("wrote ")
    assert max(len(line) for line in lines[1:-1]) <= 100  # the config's and the files' paths aside
