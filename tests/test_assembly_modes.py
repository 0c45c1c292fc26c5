"""Every assembly mode of the family's presets: the proven search of members
with up to three coordinates against Newton from random starts, and the
search of the Gough-Stewart platform against its leg lengths, computed here
from the preset's own numbers."""

import math
import pathlib
import tomllib

import numpy as np
import pytest

import paradyn
from paradyn import _core
from paradyn.errors import MotionError, PoseError

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


def preset(name):
    return paradyn.Robot.from_config(EXAMPLES / f"{name}.toml")


def strokes_of(robot, q):
    return _core.measure_poses_batch(robot.model, np.ascontiguousarray(np.atleast_2d(q), dtype=float),
                                     _core.Limits(), False)["stroke"]


def pose_error(robot, a, b):
    """Largest difference of poses, revolute coordinates modulo 2 pi."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    revolute = np.array([kind == "revolute" for kind in robot.joint_types])
    d[..., revolute] = (d[..., revolute] + np.pi) % (2 * np.pi) - np.pi
    return np.abs(d).max(axis=-1)


def rotation(axis, angle):
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = np.eye(3)
    r[i, i] = r[j, j] = c
    r[i, j], r[j, i] = -s, s
    return r


def gough_stewart_leg_lengths(document, q):
    """|G + R p_i - b_i| of the preset's legs at q = (x, y, z, yaw, pitch,
    roll): G = (x, y, z), R = Rz(yaw) Ry(pitch) Rx(roll) (docs/mechanisms.md)."""
    x, y, z, yaw, pitch, roll = q
    r = rotation(2, yaw) @ rotation(1, pitch) @ rotation(0, roll)
    return np.array([np.linalg.norm(np.array([x, y, z]) + r @ leg["platform"] - np.array(leg["base"]))
                     for leg in document["leg"]])


@pytest.fixture(scope="module")
def gough_stewart():
    document = tomllib.loads((EXAMPLES / "gough_stewart.toml").read_text())
    return preset("gough_stewart"), document


def test_the_gough_stewart_search_finds_home_and_only_poses_of_its_leg_lengths(gough_stewart):
    robot, document = gough_stewart
    closed = np.array([leg["closed_length"] for leg in document["leg"]])
    rng = np.random.default_rng(13)
    poses = [robot.home] + [robot.home + rng.uniform(-1, 1, 6) * [0.05, 0.05, 0.05, 0.1, 0.1, 0.1]
                            for _ in range(3)]
    for q in poses:
        strokes = strokes_of(robot, q)[0]
        modes = paradyn.assembly_modes(robot, strokes)
        assert modes.method == "newton" and not modes.complete and not modes.certified.any()
        assert modes.starts == paradyn.assembly.ASSEMBLY_SEARCH_STARTS == 4000
        assert modes.bounded and not modes.full  # starts over a proven box; the list has room
        assert modes.coordinates == ("x", "y", "z", "yaw", "pitch", "roll")
        for mode in modes.q:
            np.testing.assert_allclose(gough_stewart_leg_lengths(document, mode), closed + strokes, rtol=0,
                                       atol=1e-10)
        assert pose_error(robot, modes.q[0], q) <= 1e-9  # the pose itself, nearest home
        assert modes.hits.min() >= 1 and modes.hits.sum() == modes.converged
        assert len(modes.q) >= 2  # and its mirror below the base, at least


def test_a_mode_of_the_search_is_one_platform_pose(gough_stewart):
    # The Euler angles (yaw + pi, pi - pitch, roll + pi) give each pose
    # again: listed once, by the coordinates nearer home.
    robot, document = gough_stewart
    modes = paradyn.assembly_modes(robot, strokes_of(robot, robot.home)[0])
    twins = modes.q.copy()
    twins[:, 3:] = twins[:, 3:] + [np.pi, 0.0, np.pi]
    twins[:, 4] = np.pi - modes.q[:, 4]
    for twin in twins:
        assert pose_error(robot, twin[None], modes.q).min() > 1e-6
    rotations = [rotation(2, q[3]) @ rotation(1, q[4]) @ rotation(0, q[5]) for q in modes.q]
    for a in range(len(modes.q)):
        for b in range(a):
            apart = np.abs(modes.q[a, :3] - modes.q[b, :3]).max() + np.abs(rotations[a] - rotations[b]).max()
            assert apart > 1e-6


@pytest.mark.parametrize("name", ["paper", "tricept", "pus3_paper_leg"])
def test_random_newton_starts_find_only_proven_modes(name):
    robot = preset(name)
    rng = np.random.default_rng(14)
    k = len(robot.coordinates)
    revolute = np.array([kind == "revolute" for kind in robot.joint_types])
    size = robot.model.characteristic_length
    for trial in range(2):
        q = robot.home + np.where(revolute, rng.uniform(-0.2, 0.2, k), rng.uniform(-0.1, 0.1, k) * size)
        strokes = strokes_of(robot, q)[0]
        modes = paradyn.assembly_modes(robot, strokes)
        assert modes.method == "interval" and modes.complete and modes.certified.all()
        assert pose_error(robot, modes.q[0], q) <= 1e-11
        # Newton on the strokes from 3000 random starts over a box around home
        # four robot sizes wide and every angle.
        n = 3000
        starts = robot.home + np.where(revolute, rng.uniform(-np.pi, np.pi, (n, k)),
                                       rng.uniform(-4, 4, (n, k)) * size)
        out = _core.forward_kinematics_batch(robot.model, np.repeat(strokes[None], n, axis=0),
                                             np.ascontiguousarray(starts), False, 1e-13, 60, 0)
        found = out["q"][out["status"] == 0]
        assert len(found) > n / 20
        for pose in found:
            assert pose_error(robot, pose[None], modes.q).min() <= 1e-9, pose
        # The search by Newton starts finds only proven modes too, here all.
        searched = paradyn.assembly_modes(robot, strokes, method="newton")
        assert len(searched.q) == len(modes.q)
        for pose in searched.q:
            assert pose_error(robot, pose[None], modes.q).min() <= 1e-9


@pytest.mark.parametrize("name", ["paper", "tricept", "gough_stewart"])
def test_modes_come_nearest_home_first(name):
    """Both searches order their modes by the distance from home: prismatic
    coordinates in units of the characteristic length, revolute ones in rad
    modulo 2 pi, summed."""
    robot = preset(name)
    k = len(robot.coordinates)
    q = robot.home + np.where([kind == "revolute" for kind in robot.joint_types], 0.1, 0.02)
    modes = paradyn.assembly_modes(robot, strokes_of(robot, q)[0])
    assert len(modes.q) >= 2
    d = modes.q - robot.home
    revolute = np.array([kind == "revolute" for kind in robot.joint_types])
    d[:, revolute] = np.angle(np.exp(1j * d[:, revolute]))
    d[:, ~revolute] /= robot.model.characteristic_length
    distance = np.abs(d).sum(axis=1)
    assert np.all(np.diff(distance) >= 0), distance
    assert k == modes.q.shape[1]


def test_bad_calls(gough_stewart):
    robot, _ = gough_stewart
    with pytest.raises(ValueError, match="method 'interval': proves the modes of up to 3 coordinates; this robot has 6"):
        paradyn.assembly_modes(robot, np.zeros(6), method="interval")
    with pytest.raises(ValueError, match="method: expected 'interval' or 'newton'"):
        paradyn.assembly_modes(robot, np.zeros(6), method="guess")
    with pytest.raises(ValueError, match="starts: expected a positive integer, got 0"):
        paradyn.assembly_modes(robot, np.zeros(6), starts=0)
    with pytest.raises(MotionError, match=r"strokes: expected shape \(6,\)"):
        paradyn.assembly_modes(robot, np.zeros(3))
    with pytest.raises(PoseError, match=r"strokes \(nan, 0, 0, 0, 0, 0\) m: stroke_A = nan m is not a finite number"):
        paradyn.assembly_modes(robot, [np.nan, 0, 0, 0, 0, 0])
