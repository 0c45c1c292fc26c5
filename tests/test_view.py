"""``paradyn view``: the live 3-D view served by viser (docs/getting-started.md).

The view's numbers are checked against ``Robot.evaluate_one`` at the pose a
slider sets, its drawing against the model's joints, and the page in
headless Chromium with its software WebGL: it draws, and what it draws
moves with the slider.
"""

import io
import re
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from chromium_page import WEBGL, find_chromium, load_page
from PIL import Image

from paradyn.cli.common import load
from paradyn.viz.view import RobotView

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.fixture(scope="module", params=("paper", "gough_stewart", "hexaglide"))
def view(request):
    setup = load(EXAMPLES / f"{request.param}.toml")
    shown = RobotView(setup.robot, setup.motion_source().whole(), limits=setup.config.limits,
                      title=request.param, port=free_port())
    yield setup, shown
    shown.close()


def table(state):
    """{leg: (stroke, force, power)} of the panel's table."""
    rows = re.findall(r"^\| (\w+) \| ([-\d.e+]+) \| ([-\d.e+]+) \| ([-\d.e+]+) \|$", state, re.MULTILINE)
    return {leg: tuple(map(float, values)) for leg, *values in rows}


def test_the_scene_holds_the_platform_and_every_leg(view):
    setup, shown = view
    names = set(shown.nodes)
    assert {"/platform", "/base"} <= names
    for leg in setup.robot.legs:
        assert any(name.startswith(f"/legs/{leg}/") for name in names), leg


def test_a_slider_s_pose_shows_the_model_s_strokes_and_forces_held_still(view):
    setup, shown = view
    robot = setup.robot
    q = robot.home + np.where(np.array(robot.joint_types) == "revolute", 0.05, 0.02)
    for slider, value in zip(shown.pose_sliders, q):  # as a user moves them
        slider.value = float(value)
    expected = robot.evaluate_one(q, np.zeros_like(q), np.zeros_like(q))
    shown_values = table(shown.state)
    assert "held still" in shown.state
    for i, leg in enumerate(robot.legs):
        stroke, force, power = shown_values[leg]
        assert stroke == pytest.approx(float(expected.stroke[i]), rel=1e-3, abs=1e-6)
        assert force == pytest.approx(float(expected.force[i]), rel=1e-3, abs=1e-3)
        assert power == 0.0
    # The drawing is the model's: each ball joint where the model puts it.
    for i, leg in enumerate(robot.legs):
        label = f"{leg}-4" if leg[-1].isdigit() else f"{leg}4"
        node = shown.nodes["/joints/" + label.replace("-", "_")]
        np.testing.assert_allclose(node.position, expected.ball_joint[i], atol=1e-12)


def test_the_motion_plays_with_the_forces_of_its_dynamics(view):
    setup, shown = view
    shown.play()
    time.sleep(0.5)
    shown.pause()
    t = shown.time
    assert t > shown.motion.t[0]
    index = int(np.argmin(np.abs(shown.motion.t - t)))
    expected = setup.robot.run(shown.motion).force[index]
    assert f"t = {shown.motion.t[index]:.4g} s" in shown.state
    shown_values = table(shown.state)
    for i, leg in enumerate(setup.robot.legs):
        assert shown_values[leg][1] == pytest.approx(float(expected[i]), rel=1e-3, abs=1e-3)


def test_a_pose_the_robot_cannot_take_is_said_and_the_drawing_stays():
    setup = load(EXAMPLES / "hexaglide.toml")
    shown = RobotView(setup.robot, setup.motion_source().whole(), port=free_port())
    try:
        before = {name: np.array(node.position) for name, node in shown.nodes.items()}
        far = setup.robot.home.copy()
        far[2] += 2.0  # out of the rods' reach
        assert shown.set_pose(far) is None
        assert shown.state.startswith("**This pose cannot be taken:**") and "reach" in shown.state
        assert all(np.array_equal(before[name], node.position) for name, node in shown.nodes.items())
    finally:
        shown.close()


def test_the_limits_a_pose_breaks_are_listed():
    setup = load(EXAMPLES / "gough_stewart.toml")
    robot, limits = setup.robot, setup.config.limits
    shown = RobotView(robot, setup.motion_source().whole(), limits=limits, port=free_port())
    try:
        q = robot.home.copy()
        q[2] += 0.45  # every leg past stroke_max
        shown.set_pose(q)
        stroke = robot.evaluate_one(q, np.zeros(6), np.zeros(6)).stroke
        assert np.all(stroke > limits.stroke_max)
        worst = robot.legs[int(np.argmax(stroke))]
        assert (f"limits.stroke_max = {limits.stroke_max:g} m exceeded by every leg: stroke up to "
                f"{stroke.max():.6g} m (leg {worst})") in shown.state
        shown.set_pose(robot.home)
        assert "within every limit the config sets" in shown.state
    finally:
        shown.close()


def _picture(png):
    image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)
    return image[:, : image.shape[1] * 2 // 3]  # the scene, left of the panel


@pytest.mark.skipif(find_chromium() is None, reason="needs Chromium")
def test_chromium_draws_the_robot_and_the_slider_moves_it():
    setup = load(EXAMPLES / "gough_stewart.toml")
    shown = RobotView(setup.robot, setup.motion_source().whole(), port=free_port())
    try:
        first = load_page(shown.url, width=1000, height=700, flags=WEBGL, settle=4.0)
        shown.set_pose(setup.robot.home + np.array([0.15, 0.0, 0.1, 0.3, 0.0, 0.0]))
        second = load_page(shown.url, width=1000, height=700, flags=WEBGL, settle=4.0)
    finally:
        shown.close()
    assert not [error for error in first.errors if "favicon" not in error], first.errors
    assert all(request.startswith(("http://127.0.0.1", "ws://127.0.0.1", "data:", "blob:"))
               for request in first.requests), first.requests  # nothing from the internet
    scene = _picture(first.screenshot)
    coloured = np.abs(scene - scene[5, 5]).sum(axis=2) > 60  # off the background
    assert coloured.mean() > 0.01  # the robot is drawn
    red = (scene[..., 0] > 150) & (scene[..., 2] < 120)
    assert red.sum() > 100  # legs that push, coloured as draw colours them
    assert np.abs(_picture(second.screenshot) - scene).sum(axis=2).astype(bool).mean() > 0.005  # it moved


@pytest.mark.alone  # ./run-tests runs it on its own: it times a stop after Ctrl-C
def test_paradyn_view_serves_until_interrupted():
    port = free_port()
    # Ctrl-C's default action in the child, whatever this process inherited: a
    # shell's background job starts with SIGINT ignored, and so would the view.
    process = subprocess.Popen([sys.executable, "-m", "paradyn", "view", str(EXAMPLES / "tricept.toml"), "--port",
                                str(port)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        line = process.stdout.readline()
        url = re.search(r"open (http://\S+)", line).group(1)
        assert url == f"http://127.0.0.1:{port}"
        with urllib.request.urlopen(url, timeout=10) as page:
            assert page.status == 200 and b"<html" in page.read(2000).lower()
        process.send_signal(signal.SIGINT)
        out, err = process.communicate(timeout=20)
    finally:
        process.kill()
    assert process.returncode == 0, err
    assert out.strip() == "paradyn view: stopped" and "Traceback" not in err and "leaked" not in err


def test_paradyn_view_without_viser_says_how_to_install_it(monkeypatch, capsys):
    from paradyn.cli import main

    monkeypatch.setitem(sys.modules, "viser", None)
    assert main(["view"]) == 2
    assert capsys.readouterr().err.strip() == 'paradyn: error: the view needs viser: pip install "paradyn[view]"'

