"""Tests of the ``paradyn fk`` and ``paradyn workspace`` commands."""

import contextlib
import io
import pathlib
import tomllib

import numpy as np
import pytest

import paradyn
from paradyn.cli import main
from paradyn.io.results_csv import read_results_csv
from paradyn.io.workspace_csv import WORKSPACE_COLUMNS, workspace_columns

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"
SMALL_GRID = ("--points", "11", "13", "--slice-points", "21", "--heights", "0.75", "1.1")


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def assert_one_line_error(code, out, err, fragment):
    assert code == 2 and out == ""
    assert err.startswith("paradyn: error: ") and err.count("\n") == 1, err
    assert fragment in err, err


# A design's limits: strokes within +-50 % of l3 + l5, Hooke angles up to 45
# deg, ball angles up to 90 deg, 1000 N.
DESIGN_LIMITS = ("[limits]\nstroke_min = -0.75\nstroke_max = 0.75\nhooke_angle_max = 0.7853981633974483\n"
                 "ball_angle_max = 1.5707963267948966\nforce_max = 1000.0\n")


def test_fk_lists_every_assembly_mode(capsys, tmp_path):
    code, out, err = run(capsys, "fk", 0.05, 0, -0.02)
    assert code == 0 and err == ""
    assert "8 reachable within the joint limits" in out.splitlines()[2]  # none set: none checked
    config = tmp_path / "robot.toml"
    config.write_text(DESIGN_LIMITS)
    code, out, err = run(capsys, "fk", 0.05, 0, -0.02, config)
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0] == f"paradyn fk: {config}: strokes A, B, C = 0.05, 0, -0.02 m"
    assert max(len(line) for line in lines[1:]) <= 100  # a terminal's width
    assert lines[1].startswith("8 assembly modes (complete: every solution, each proven unique")
    assert "1 reachable within the joint limits" in lines[2]
    assert lines[3].split() == ["mode", "z", "(m)", "alpha1", "(rad)", "alpha2", "(rad)", "alpha1", "(deg)",
                                "alpha2", "(deg)", "reachable", "proven", "measure"]
    first = lines[4].split()
    assert first[:4] == ["1", "0.762199", "0.064678", "-0.171094"] and first[6:8] == ["yes", "yes"]
    assert_each_unreachable_mode_says_why(lines[4:12], lines[12:], paradyn.Robot(), DESIGN_LIMITS)


def assert_each_unreachable_mode_says_why(table, reasons, robot, limits_text):
    """After the table, each unreachable mode and the limits it breaks, checked
    against the model's own values at the mode's pose."""
    limits = paradyn.Limits(**tomllib.loads(limits_text)["limits"])
    unreachable = [row.split()[0] for row in table if row.split()[-3] == "no"]
    assert unreachable and [line.split()[1] for line in reasons if line.startswith("mode")] == unreachable
    k = len(robot.coordinates)
    reasons = "\n".join(reasons).replace("\n    ", " ").splitlines()  # a wrapped reason on one line
    for line in reasons:
        if line.startswith("mode"):
            mode = int(line.split()[1])
            q = np.array([float(x) for x in table[mode - 1].split()[1:1 + k]])
            one = robot.evaluate_one(q, np.zeros(k), np.zeros(k))
            continue
        limit, _, rest = line.strip().partition(" = ")
        key = limit.removeprefix("limits.")
        assert key in ("stroke_max", "stroke_min", "hooke_angle_max", "ball_angle_max", "platform_tilt_max"), line
        measured = {"stroke_max": one.stroke, "stroke_min": -one.stroke, "hooke_angle_max": one.hooke_angle,
                    "ball_angle_max": one.ball_angle, "platform_tilt_max": one.platform_tilt}[key]
        bound = getattr(limits, key) * (-1 if key == "stroke_min" else 1)
        assert np.max(measured) > bound  # the limit named is broken there (to the table's 6 digits)


def test_fk_from_a_start_pose_is_newton(capsys):
    code, out, _ = run(capsys, "fk", 0.05, 0, -0.02, "--from", 0.75, 0, 0)
    assert code == 0
    assert "Newton from (0.75, 0, 0): converged in 4 iterations" in out
    assert out.splitlines()[-2].split()[0] == "solution"
    assert out.splitlines()[-1].split()[:4] == ["1", "0.762199", "0.064678", "-0.171094"]


def test_fk_with_config_limits(capsys, tmp_path):
    config = tmp_path / "robot.toml"
    config.write_text("[limits]\nhooke_angle_max = 0.01\n")
    code, out, _ = run(capsys, "fk", 0.05, 0, -0.02, config)
    assert code == 0 and "0 reachable within the joint limits" in out


def test_fk_unreachable_strokes(capsys):
    code, out, _ = run(capsys, "fk", 5, 0, 0)
    assert code == 0 and "no assembly mode" in out


@pytest.mark.parametrize("argv, fragment", [
    (("fk", "abc", 0, 0), "STROKE 1: expected a number, got 'abc'"),
    (("fk", "inf", 0, 0), "expected a finite number"),
    (("fk", -2, 0, 0), "strokes (-2, 0, 0) m: stroke_A = -2 m shortens the leg to -0.5 m, its closed_length 1.5 m "
                       "plus the stroke"),
    (("fk", 0, 0, -1.6), "strokes (0, 0, -1.6) m: stroke_C = -1.6 m shortens the leg to -0.1 m"),
    (("fk", 5, 0, 0, "--from", 0.75, 0, 0), "forward kinematics did not converge"),
    (("fk", 0, 0, 0, "missing.toml"), "missing.toml"),
    (("fk", 0, 0), "STROKE: expected 3 strokes, one per leg A, B, C; got 2"),
    (("fk", 0, 0, 0, "--from", 0.75, 0), "--from: expected 3 values (z, alpha1, alpha2), got 2"),
])
def test_fk_errors_are_one_line(capsys, argv, fragment):
    assert_one_line_error(*run(capsys, *argv), fragment)


def test_fk_proves_the_modes_of_any_member_with_three_coordinates(capsys):
    code, out, err = run(capsys, "fk", 0.3, 0.25, 0.28, EXAMPLES / "tricept.toml")
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert f"{lines[1]} {lines[2].strip()}" == (
        "8 assembly modes (complete: every solution, each proven unique; "
        "tube real, rx, ry in (-180, 180] deg), 1 reachable within the joint limits:")
    assert lines[3].split() == ["mode", "rx", "(rad)", "ry", "(rad)", "tube", "(m)", "rx", "(deg)", "ry", "(deg)",
                                "reachable", "proven", "measure"]
    assert lines[4].split()[:4] == ["1", "0.035571", "0.048183", "0.995864"] and lines[4].split()[6:8] == ["yes", "yes"]
    assert all(line.startswith(("mode ", "  limits.", "    ", "  singular")) for line in lines[12:])


def test_fk_searches_the_modes_of_a_six_coordinate_member(capsys):
    config = EXAMPLES / "gough_stewart.toml"
    code, out, err = run(capsys, "fk", *[0.2] * 6, config, "--starts", 500)
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0] == f"paradyn fk: {config}: strokes A, B, C, D, E, F = 0.2, 0.2, 0.2, 0.2, 0.2, 0.2 m"
    assert max(len(line) for line in lines[1:]) <= 100  # a terminal's width
    header = next(i for i, line in enumerate(lines) if line.startswith("mode "))
    sentence = " ".join(line.strip() for line in lines[1:header])
    assert sentence.startswith("8 assembly modes (found by Newton from 500 starts, ")
    assert "a search: more modes may exist; x, y, z real, yaw, pitch, roll in (-180, 180] deg)" in sentence
    assert sentence.endswith("1 reachable within the joint limits:")
    assert lines[header].split() == ["mode", "x", "(m)", "y", "(m)", "z", "(m)", "yaw", "(deg)", "pitch", "(deg)",
                                     "roll", "(deg)", "reachable", "hits", "measure"]  # degrees only: 100 columns
    first = lines[header + 1].split()
    assert first[3] == "0.999647" and first[7] == "yes" and int(first[8]) > 0
    code, out, _ = run(capsys, "fk", *[0.2] * 6, config, "--from", 0, 0, 1, 0, 0, 0)
    assert code == 0 and "Newton from (0, 0, 1, 0, 0, 0): converged" in out


@pytest.mark.parametrize("argv, fragment", [
    (("fk", 0, 0, 0, EXAMPLES / "gough_stewart.toml"), "STROKE: expected 6 strokes, one per leg A, B, C, D, E, F; "
                                                       "got 3"),
    (("fk", *[0.2] * 6, EXAMPLES / "gough_stewart.toml", "--starts", 0), "--starts: expected a positive integer"),
    (("fk", *[0.2] * 6, EXAMPLES / "gough_stewart.toml", "--from", 0, 0, 1),
     "--from: expected 6 values (x, y, z, yaw, pitch, roll), got 3"),
    (("fk", 0, 0, "nan", EXAMPLES / "tricept.toml"), "STROKE 3: expected a finite number"),
])
def test_fk_errors_of_family_members_are_one_line(capsys, argv, fragment):
    assert_one_line_error(*run(capsys, *argv), fragment)


@pytest.fixture(scope="module")
def workspace_run(tmp_path_factory):
    """``paradyn workspace`` on a small grid: (exit code, stdout, out folder)."""
    folder = tmp_path_factory.mktemp("ws")
    out_dir = folder / "out"
    config = folder / "robot.toml"
    config.write_text(DESIGN_LIMITS)
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(["workspace", str(config), "--out", str(out_dir), *SMALL_GRID])
    return code, stdout.getvalue(), out_dir


def test_workspace_writes_the_csv_and_plots(workspace_run):
    code, out, out_dir = workspace_run
    assert code == 0
    names = sorted(p.name for p in out_dir.iterdir())
    assert names == ["determinant.png", "height_range.png", "payload.png", "workspace.csv", "workspace.png"]
    for name in names:
        if name.endswith(".png"):
            assert (out_dir / name).read_bytes().startswith(PNG_SIGNATURE)
    table = read_results_csv(out_dir / "workspace.csv")
    assert tuple(table) == WORKSPACE_COLUMNS
    reachable = int(out.split("reachable: ")[1].split()[0])
    assert len(table["z"]) == reachable > 0
    assert set(np.unique(table["boundary"])) <= {0.0, 1.0}
    assert np.all(np.abs(table["stroke_A"]) <= 0.75)
    assert np.all(table["hooke_angle_B"] <= np.pi / 4)


def test_workspace_prints_the_summary(workspace_run):
    _, out, out_dir = workspace_run
    assert max(len(line) for line in out.splitlines()[1:-1]) <= 100  # a terminal's width
    lines = out.replace("\n  ", " ").splitlines()  # each wrapped sentence on one line
    assert lines[0].startswith("paradyn workspace: ") and lines[0].endswith("robot.toml")
    assert lines[1].startswith("grid: z 0 .. 2.049 m (11 values), alpha1, alpha2 -90 .. 90 deg (13 values each)")
    assert lines[2] == ("limits: stroke -0.75 .. 0.75 m, Hooke angle <= 45 deg, ball angle <= 90 deg, "
                        "platform tilt none, force_max 1000 N")
    for prefix in ("reachable:", "volume:", "height range:", "largest singularity measure of J:",
                   "payload capacity at G"):
        assert any(line.startswith(prefix) for line in lines), prefix
    assert " m rad^2 " in next(line for line in lines if line.startswith("volume:"))
    assert "kg at home" in out
    assert lines[-1].startswith(f"wrote {out_dir / 'workspace.csv'}")


def test_workspace_with_config_limits(capsys, tmp_path):
    config = tmp_path / "robot.toml"
    config.write_text("[limits]\nhooke_angle_max = 0.2\nforce_max = 500.0\n")
    code, out, _ = run(capsys, "workspace", config, "--out", tmp_path / "out", *SMALL_GRID)
    assert code == 0
    assert "Hooke angle <= 11.4592 deg" in out and "force_max 500 N" in out


@pytest.mark.parametrize("extra, fragment", [
    (("--z-range", 1.0, 0.5), "--z-range: ZMIN must be below ZMAX"),
    (("--points", 1, 5), "--points and --slice-points: at least 2"),
    (("--alpha-max", -3), "--alpha-max: must be positive"),
    (("--points", 300, 300), "at most 5000000"),
])
def test_workspace_errors_write_nothing(capsys, tmp_path, extra, fragment):
    out_dir = tmp_path / "out"
    assert_one_line_error(*run(capsys, "workspace", "--out", out_dir, *extra), fragment)
    assert not out_dir.exists()


def test_workspace_out_must_be_a_folder(capsys, tmp_path):
    target = tmp_path / "file"
    target.write_text("keep")
    assert_one_line_error(*run(capsys, "workspace", "--out", target, *SMALL_GRID),
                          "exists and is not a folder")
    assert target.read_text() == "keep"


FAMILY_GRID = ("--points", "7", "9", "--slice-points", "11")


def test_workspace_of_a_gough_stewart_platform_is_its_constant_orientation_workspace(capsys, tmp_path):
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "workspace", EXAMPLES / "gough_stewart.toml", "--out", out_dir, *FAMILY_GRID)
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[1] == "constant-orientation workspace at yaw 0 deg, pitch 0 deg, roll 0 deg"
    assert lines[2].startswith("grid: z 0.52 .. 1.36 m (7 values), x, y -0.48 .. 0.48 m (9 values each): 567 poses")
    assert next(line for line in lines if line.startswith("volume:")).split()[2] == "m^3"
    assert any(line.startswith("height range: ") and "over all x, y; x, y at home: " in line for line in lines)
    assert sorted(p.name for p in out_dir.iterdir()) == ["determinant.png", "height_range.png", "payload.png",
                                                         "workspace.csv", "workspace.png"]
    table = read_results_csv(out_dir / "workspace.csv")
    assert tuple(table) == workspace_columns(("x", "y", "z", "yaw", "pitch", "roll"), "ABCDEF")
    assert len(table["x"]) == int(out.split("reachable: ")[1].split()[0]) > 0
    assert np.all(table["yaw"] == 0.0) and np.all(table["stroke_F"] <= 0.4)


def test_workspace_orientation_at_a_position(capsys, tmp_path):
    out_dir = tmp_path / "out"
    code, out, _ = run(capsys, "workspace", EXAMPLES / "gough_stewart.toml", "--out", out_dir, "--position",
                       "z=1.05", "--range", "pitch=-30:30,roll=-30:30,yaw=-20:20", *FAMILY_GRID)
    assert code == 0
    lines = out.splitlines()
    assert lines[1] == "orientation workspace at x 0 m, y 0 m, z 1.05 m"
    assert lines[2].startswith("grid: yaw -20 .. 20 deg (7 values), pitch, roll -30 .. 30 deg (9 values each)")
    assert next(line for line in lines if line.startswith("volume:")).split()[2] == "rad^3"
    assert any(line.startswith("yaw range: ") for line in lines)
    assert (out_dir / "yaw_range.png").read_bytes().startswith(PNG_SIGNATURE)
    table = read_results_csv(out_dir / "workspace.csv")
    assert np.all(table["z"] == 1.05) and np.all(np.abs(table["pitch"]) <= np.radians(30) + 1e-15)


@pytest.mark.parametrize("preset, slice_line, figure", [
    ("tricept.toml", "grid: tube ", "tube_range.png"),
    ("pus3_paper_leg.toml", "grid: z ", "height_range.png"),
])
def test_workspace_of_the_three_coordinate_presets(capsys, tmp_path, preset, slice_line, figure):
    out_dir = tmp_path / "out"
    code, out, _ = run(capsys, "workspace", EXAMPLES / preset, "--out", out_dir, *FAMILY_GRID)
    assert code == 0
    lines = out.splitlines()
    assert lines[1].startswith(slice_line) and "(7 values)" in lines[1]
    assert next(line for line in lines if line.startswith("volume:")).split()[2:4] == ["m", "rad^2"]
    assert (out_dir / figure).read_bytes().startswith(PNG_SIGNATURE)


@pytest.mark.parametrize("config, extra, fragment", [
    ("gough_stewart.toml", ("--orientation", "bogus=1"),
     "--orientation: bogus: not a revolute coordinate of this robot (yaw, pitch, roll)"),
    ("gough_stewart.toml", ("--orientation", "yaw"), "--orientation: expected NAME=VALUE[,NAME=VALUE...], got 'yaw'"),
    ("gough_stewart.toml", ("--orientation", "yaw=abc"), "--orientation: yaw: expected a number, got 'abc'"),
    ("gough_stewart.toml", ("--orientation", "yaw=1,yaw=2"), "--orientation: yaw given twice"),
    ("gough_stewart.toml", ("--orientation", "yaw=1", "--position", "z=1"), "--orientation and --position: give one"),
    ("gough_stewart.toml", ("--position", "yaw=1"), "--position: yaw: not a prismatic coordinate of this robot"),
    ("gough_stewart.toml", ("--range", "x=1:0"), "--range: x: LO must be below HI, got 1:0"),
    ("gough_stewart.toml", ("--range", "x=1"), "--range: x: expected LO:HI, got '1'"),
    ("gough_stewart.toml", ("--range", "yaw=0:1"), "--range: yaw: not a mapped coordinate of this robot (x, y, z)"),
    ("gough_stewart.toml", ("--range", "z=0.8:1.2", "--z-range", "0.8", "1.2"), "--z-range and --range z: give one"),
    ("tricept.toml", ("--z-range", "0.8", "1.2"), "--z-range: this robot has no mapped coordinate z"),
    ("paper.toml", ("--position", "z=0.8"),
     "--position: a map varies 3 coordinates; this leaves 2 (alpha1, alpha2) of z, alpha1, alpha2"),
    ("gough_stewart.toml", ("--position", "z=1050"),
     "--position z = 1050 m is 1748 times the robot's size (0.6 m) from home: a position in mm? The unit is m "
     "(1050 mm is 1.05 m)"),
])
def test_workspace_option_errors_write_nothing(capsys, tmp_path, config, extra, fragment):
    out_dir = tmp_path / "out"
    assert_one_line_error(*run(capsys, "workspace", EXAMPLES / config, "--out", out_dir, *FAMILY_GRID, *extra),
                          fragment)
    assert not out_dir.exists()


def test_fk_says_which_strokes_are_past_the_limits(capsys):
    code, out, err = run(capsys, "fk", 2, 0.1, 0.1, 0.1, 0.1, -0.1, EXAMPLES / "gough_stewart.toml")
    assert code == 0 and err == ""
    first, second = out.splitlines()[1:3]
    assert f"{first} {second.strip()}" == ("no mode is reachable: stroke_A = 2 m above limits.stroke_max = 0.4 m, "
                                           "stroke_F = -0.1 m below limits.stroke_min = 0 m")
    assert not any(line.startswith("mode ") and "not reachable" in line for line in out.splitlines())
