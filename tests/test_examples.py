"""The examples of examples/ run as a user runs them, each in a subprocess in
a temporary folder, and give what they say; so do the commands, snippets and
configs that README.md and the docs show."""

import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import tomllib

import numpy as np
import pytest
from PIL import Image

import paradyn
from paradyn.io.results_csv import read_results_csv

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
SHOWN_OUTPUT = re.compile(r"<!-- output of: (paradyn [^>]*?) -->\n```text\n(.*?)```", re.DOTALL)
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
SHOWN = [(page.relative_to(ROOT).as_posix(), command, output) for page in PAGES
         for command, output in SHOWN_OUTPUT.findall(page.read_text(encoding="utf-8"))]


def run(*argv, cwd):
    """Run `python argv...` in `cwd`; return its stdout, failing on a non-zero exit."""
    done = subprocess.run([sys.executable, *map(str, argv)], cwd=cwd, capture_output=True, text=True,
                          timeout=120, env={**os.environ, "MPLBACKEND": "Agg"})
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_paper_toml_sets_every_key_and_is_the_paper_s_example(tmp_path):
    text = (EXAMPLES / "paper.toml").read_text(encoding="utf-8")
    for key in ("platform_edge", "base_radius", "inertia_transverse", "inertia_axial", "com", "inertia",
                "z_amplitude", "samples", "stroke_max", "on_limit", "singularity_condition"):
        assert re.search(rf"^#? ?{key} = ", text, re.MULTILINE), key
    run("-m", "paradyn", "run", EXAMPLES / "paper.toml", "--out", "paper", "--quiet", cwd=tmp_path)
    run("-m", "paradyn", "run", "--out", "default", "--quiet", cwd=tmp_path)
    paper, default = (tmp_path / name / "results.csv" for name in ("paper", "default"))
    assert paper.read_bytes() == default.read_bytes()


def test_csv_motion_example_follows_its_samples(tmp_path):
    out = run("-m", "paradyn", "run", EXAMPLES / "csv_motion" / "config.toml", "--out", "out", "--quiet",
              cwd=tmp_path)
    assert "61 samples" in out
    results = read_results_csv(tmp_path / "out" / "results.csv")
    t = results["t"]
    np.testing.assert_allclose(t, np.linspace(0.0, 3.0, 61), atol=1e-12)
    # The quintic spline's rate of the sampled z = 0.75 + 0.08 (1 - cos(2 pi t / 3)).
    w = 2 * np.pi / 3
    np.testing.assert_allclose(results["z_dot"], 0.08 * w * np.sin(w * t), atol=2e-4)
    assert np.all(results["force_A"] > 0)


def test_design_study_plots_peak_power(tmp_path):
    out = run(EXAMPLES / "design_study.py", "study.png", cwd=tmp_path)
    robot = paradyn.Robot()
    paper = np.abs(robot.run(paradyn.cosine_motion(np.linspace(0, 3, 301), home_height=robot.home_height))
                   .power).max()
    assert f"the paper's robot: {paper:.2f} W" in out
    with Image.open(tmp_path / "study.png") as image:
        assert image.format == "PNG" and image.size == (840, 624)


def test_feed_forward_prints_the_forces_every_half_second(tmp_path):
    out = run(EXAMPLES / "feed_forward.py", cwd=tmp_path)
    rows = [line.split() for line in out.splitlines() if re.fullmatch(r"\s*[\d.]+(\s+-?[\d.]+){3}", line)]
    assert [float(row[0]) for row in rows] == [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
    robot = paradyn.Robot()
    batch = robot.run(paradyn.cosine_motion([float(row[0]) for row in rows], home_height=robot.home_height))
    np.testing.assert_allclose([[float(v) for v in row[1:]] for row in rows], batch.force, atol=1e-3)
    assert "3001 ticks" in out


def test_control_loop_tracks_and_a_wrong_payload_costs(tmp_path):
    out = run(EXAMPLES / "control_loop.py", cwd=tmp_path)
    rows = {line[:36].strip(): [float(v) for v in line[36:].split()] for line in out.splitlines()[1:]}
    exact, wrong, python = (rows[name] for name in ("computed torque", "computed torque, payload +20 %",
                                                    "feed-forward + stroke PD (Python)"))
    assert exact[0] < 1e-3 and exact[1] < 1e-4  # mm, deg: the force held over each 1 ms step
    assert wrong[0] > 100 * exact[0]
    assert python[0] < 1e-2


def test_identification_rehearsal_finds_the_machine(tmp_path):
    """The machine as built identified in MuJoCo: on the paper's motion the
    identified model's forces within 1 % RMS of the machine's, the config's
    off by more than 10 % (docs/identification.md shows the run)."""
    out = run(EXAMPLES / "identification_rehearsal.py", "rehearsal", cwd=tmp_path)
    shown = r"^\s+(config|identified)\s.*\(([\d.]+) % of the machine's RMS force\)$"
    errors = dict(re.findall(shown, out, re.MULTILINE))
    assert float(errors["identified"]) < 1.0 and float(errors["config"]) > 10.0, out
    assert (tmp_path / "rehearsal" / "identified.toml").exists()


def test_calibration_rehearsal_finds_the_machine(tmp_path):
    """The Gough-Stewart as built, calibrated: the forward kinematics within
    20 um and 50 urad of the machine's poses where the config's is off by
    more than a millimetre (docs/calibration.md shows the run)."""
    out = run(EXAMPLES / "calibration_rehearsal.py", "rehearsal", cwd=tmp_path)
    shown = r"position error: config largest ([\d.]+) mm, RMS [\d.]+ mm; calibrated largest ([\d.]+) mm"
    nominal, calibrated = map(float, re.search(shown, out).groups())
    assert nominal > 1.0 and calibrated < 0.02, out
    angles = r"orientation error: config largest [\d.]+ mrad, RMS [\d.]+ mrad; calibrated largest ([\d.]+) mrad"
    assert float(re.search(angles, out).group(1)) < 0.05, out
    assert (tmp_path / "rehearsal" / "calibrated" / "calibrated.toml").exists()


@pytest.mark.parametrize("name", ["design_study.py", "feed_forward.py", "control_loop.py",
                                  "identification_rehearsal.py", "calibration_rehearsal.py"])
def test_examples_say_how_to_run_them(name):
    assert f"python examples/{name}" in (EXAMPLES / name).read_text(encoding="utf-8")


def with_examples(folder):
    """`folder` with a copy of examples/, as the repository's root has it; returns `folder`."""
    shutil.copytree(EXAMPLES, folder / "examples")
    return folder


def test_pages_show_the_output_of_their_commands():
    pages = {page for page, _, _ in SHOWN}
    assert {"README.md", "docs/getting-started.md"} <= pages
    assert {command for _, command, _ in SHOWN} >= {"paradyn run", "paradyn run examples/gough_stewart.toml"}


@pytest.mark.parametrize("page, command, shown", SHOWN, ids=[f"{page}: {command}" for page, command, _ in SHOWN])
def test_shown_output_is_what_the_command_prints(tmp_path, page, command, shown):
    """Run from a folder that holds examples/, as from the repository's root."""
    out = run("-m", "paradyn", *shlex.split(command)[1:], cwd=with_examples(tmp_path))
    assert out == shown, f"{page}: `{command}` prints\n{out}"


@pytest.mark.parametrize("page", ["README.md", "docs/getting-started.md"])
def test_page_python_runs(tmp_path, monkeypatch, page):
    """The page's ```python blocks, in order, in one namespace, from a folder with examples/."""
    text = (ROOT / page).read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.DOTALL)
    assert blocks
    monkeypatch.chdir(with_examples(tmp_path))
    namespace = {}
    for block in blocks:
        exec(compile(block, page, "exec"), namespace)
    assert namespace["res"].force.shape[1] == len(namespace["robot"].legs)


def test_readme_config_runs():
    """README's config is a member that runs its trajectory within its limits."""
    from paradyn.runner import MotionSource

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```toml\n(.*?)```", text, re.DOTALL)
    assert blocks
    for block in blocks:
        config = paradyn.config_from_document(tomllib.loads(block), label="README.md")
        robot = paradyn.Robot.from_config(config)
        assert config.mechanism is not None and config.limits.checked
        results = robot.run(MotionSource(config.trajectory, robot).whole(), limits=config.limits)
        assert not results.limit_violated.any()


@pytest.mark.parametrize("page, made", [("docs/getting-started.md", ["heavy/results.csv", "robot.png",
                                                                     "paradyn-out/report.html"]),
                                        ("docs/mechanisms.md", ["gs/results.csv", "paradyn-out/reactions.csv"])])
def test_a_page_s_shell_blocks_run_as_pasted(tmp_path, page, made):
    """Its shell blocks, in order, in one shell, from a folder with examples/;
    but for the installs and `paradyn view`, a server that runs until Ctrl-C."""
    text = (ROOT / page).read_text(encoding="utf-8")
    blocks = re.findall(r"```(?:bash|sh)\n(.*?)```", text, re.DOTALL)
    lines = [line for block in blocks for line in block.splitlines()
             if not line.startswith(("pip install", "paradyn view"))]
    script = f'paradyn() {{ {shlex.quote(sys.executable)} -m paradyn "$@"; }}\nset -e\n' + "\n".join(lines) + "\n"
    done = subprocess.run(["bash", "-c", script], cwd=with_examples(tmp_path), capture_output=True, text=True,
                          timeout=300, env={**os.environ, "MPLBACKEND": "Agg"})
    assert done.returncode == 0, f"{page}: {done.stderr}"
    for name in made:
        assert (tmp_path / name).is_file(), name


def test_studies_md_reads_the_rows_of_its_example_study_as_pasted(tmp_path, monkeypatch):
    folder = with_examples(tmp_path)
    run("-m", "paradyn", "study", "examples/studies/paper_sweep.toml", "--quiet", cwd=folder)
    text = (ROOT / "docs" / "studies.md").read_text(encoding="utf-8")
    [block] = re.findall(r"```python\n(.*?)```", text, re.DOTALL)
    monkeypatch.chdir(folder)
    namespace = {}
    exec(compile(block, "docs/studies.md", "exec"), namespace)
    assert len(namespace["rows"]) == 300 and {"design", "status", "peak_power"} <= set(namespace["rows"][0])
