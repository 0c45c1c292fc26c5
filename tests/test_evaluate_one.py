"""Robot.evaluate_one: the keys and values of a row of the batch, whatever
form the three vectors come in, and the batch's errors."""

import pathlib
import tomllib

import numpy as np
import pytest
from conftest import random_motion, random_parameters

import paradyn
from paradyn.io.config import config_from_document

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


@pytest.mark.parametrize("method", paradyn.METHODS)
def test_one_sample_is_a_row_of_the_batch(rng, method):
    robot = paradyn.Robot(**random_parameters(rng))
    q, qd, qdd = random_motion(rng, robot.home_height, 4)
    batch = robot.evaluate(q, qd, qdd, method=method)
    for s in range(len(q)):
        one = robot.evaluate_one(q[s], qd[s], qdd[s], method=method)
        assert list(one) == list(batch)
        assert len(one) == len(batch)
        assert one["t"] == 0.0 and type(one["t"]) is np.float64
        for name in list(batch)[1:]:
            expected = batch[name][s]
            assert type(one[name]) is type(expected), name
            assert np.shape(one[name]) == np.shape(expected), name
            np.testing.assert_array_equal(one[name], expected, err_msg=name)


def test_an_array_is_made_once_and_kept(paper_robot):
    one = paper_robot.evaluate_one(np.array([0.8, 0.1, -0.1]), np.zeros(3), np.zeros(3))
    assert one.force is one["force"]


@pytest.mark.parametrize("convert", [list, tuple, lambda v: np.asarray(v, dtype=np.float32),
                                     lambda v: np.reshape(v, (1, 3)), lambda v: np.repeat(v, 2)[::2]])
def test_any_form_of_three_numbers_gives_the_same(paper_robot, convert):
    # Values that float32 holds exactly.
    q, qd, qdd = np.array([0.75, 0.125, -0.125]), np.array([0.25, 0.5, -0.5]), np.array([1.0, -1.0, 0.5])
    expected = paper_robot.evaluate_one(q, qd, qdd)
    one = paper_robot.evaluate_one(*(convert(v) for v in (q, qd, qdd)))
    for name in expected:
        np.testing.assert_array_equal(one[name], expected[name], err_msg=name)


def test_unknown_keys(paper_robot):
    one = paper_robot.evaluate_one([0.8, 0.0, 0.0], [0, 0, 0], [0, 0, 0])
    with pytest.raises(KeyError):
        one["ball_force"]  # Newton-Euler's only
    with pytest.raises(AttributeError):
        one.no_such_output
    assert "force" in one and "ball_force" not in one


@pytest.mark.parametrize("args, error, message", [
    (([0.8, 0.0], [0, 0, 0], [0, 0, 0]), paradyn.MotionError, r"^q: expected shape \(N, 3\), got \(1, 2\)$"),
    (([0.8, 0.0, 0.0], [0, 0, 0], ["a", 0, 0]), paradyn.MotionError, r"^qdd: expected an array of real numbers"),
    (([0.8, 0.0, 0.0], [True, False, True], [0, 0, 0]), paradyn.MotionError, r"^qd: expected an array of real"),
    (([0.8, np.nan, 0.0], [0, 0, 0], [0, 0, 0]), paradyn.PoseError,
     r"^t = 0 s \(sample 0\): NaN or infinity in the platform motion$"),
])
def test_errors_are_the_batch_s(paper_robot, args, error, message):
    with pytest.raises(error, match=message):
        paper_robot.evaluate_one(*args)


def test_an_unknown_method(paper_robot):
    with pytest.raises(ValueError, match=r"^method: expected one of virtual_powers, newton_euler, got 'lagrange'$"):
        paper_robot.evaluate_one(np.array([0.8, 0.0, 0.0]), np.zeros(3), np.zeros(3), method="lagrange")


def test_a_singular_leg_names_the_joint_at_fault():
    """A PUS leg whose rod turns perpendicular to its slider is singular at
    its slider, not at its Hooke joint: the Hexaglide preset raised to just
    below its rods' reach (the rods end up perpendicular to the rails, which
    run along x), with a threshold the measure passes there."""
    document = tomllib.loads((EXAMPLES / "hexaglide.toml").read_text(encoding="utf-8"))
    document["limits"]["singularity_condition"] = 1e4
    robot = paradyn.Robot.from_config(config_from_document(document, label="hexaglide.toml"))
    rest = np.zeros(6)
    low, high = robot.home[2], 2.0  # the highest platform the rods reach, by bisection
    for _ in range(60):
        middle = (low + high) / 2
        try:
            robot.evaluate_one(robot.home + [0, 0, middle - robot.home[2], 0, 0, 0], rest, rest, check=False)
            low = middle
        except paradyn.PoseError:
            high = middle
    pose = robot.home + [0, 0, low - 1e-9 - robot.home[2], 0, 0, 0]
    near = robot.evaluate_one(pose, rest, rest, check=False)
    rods = near["ball_joint"] - near["piston_joint"]
    across = np.abs(rods[:, 0]) / np.linalg.norm(rods, axis=1)  # |s . n|, the rails along x
    assert across.max() < 1e-3 and near["leg_cond"].max() > 1e4
    first = robot.legs[int(np.flatnonzero(near["leg_cond"] > 1e4)[0])]
    with pytest.raises(paradyn.SingularityError, match=rf"^t = 0 s \(sample 0\), leg {first}: slider singular "
                       r"\(rod perpendicular to its slider\): singularity measure [0-9.e+]+ above "
                       r"limits.singularity_condition 1e\+04$"):
        robot.evaluate_one(pose, rest, rest)


def test_calls_in_any_order_give_each_sample_its_own_values_and_failure(rng):
    # evaluate_one keeps its workspace between calls: a sample after a failed
    # one, a failure after another, and the results of earlier calls are each
    # the batch's.
    robot = paradyn.Robot(**random_parameters(rng))
    q, qd, qdd = random_motion(rng, robot.home_height, 3)
    batch = robot.evaluate(q, qd, qdd, method="newton_euler")
    earlier = []
    for s in (0, 1, 2):
        with pytest.raises(paradyn.PoseError, match=r"^t = 0 s \(sample 0\): NaN or infinity"):
            robot.evaluate_one([np.nan, 0.0, 0.0], qd[s], qdd[s], method="newton_euler")
        earlier.append(robot.evaluate_one(q[s], qd[s], qdd[s], method="newton_euler"))
    for s, one in enumerate(earlier):
        for name in ("force", "ball_force", "hooke_angle", "jacobian_cond"):
            np.testing.assert_array_equal(one[name], batch[name][s], err_msg=name)
    # Singular samples in turn, each named as on a robot's first call.
    home = float(paradyn.Robot().evaluate_one(robot.home, np.zeros(3), np.zeros(3)).jacobian_cond)
    strict = paradyn.Robot(singularity_condition=1.5 * home)
    poses = strict.home + rng.uniform(-0.3, 0.3, (200, 3))
    measures = strict.evaluate(poses, np.zeros_like(poses), np.zeros_like(poses), check=False).jacobian_cond
    messages = []
    for pose in poses[measures > 1.6 * home][:3]:
        with pytest.raises(paradyn.SingularityError) as first_call:
            paradyn.Robot(singularity_condition=1.5 * home).evaluate_one(pose, np.zeros(3), np.zeros(3))
        with pytest.raises(paradyn.SingularityError) as later_call:
            strict.evaluate_one(pose, np.zeros(3), np.zeros(3))
        assert str(later_call.value) == str(first_call.value)
        messages.append(str(first_call.value))
    assert len(set(messages)) == 3
