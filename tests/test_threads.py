"""A batch split over threads gives the results of one thread, bit for bit,
and names the same first failure."""

import numpy as np
import pytest
from conftest import random_motion, random_parameters

import paradyn


@pytest.mark.parametrize("method", paradyn.METHODS)
def test_two_threads_give_the_results_of_one(rng, method):
    robot = paradyn.Robot(**random_parameters(rng))
    q, qd, qdd = random_motion(rng, robot.home_height, 3000)  # above 512: both threads get a share
    one = robot.evaluate(q, qd, qdd, method=method, threads=1)
    for threads in (2, 3):
        split = robot.evaluate(q, qd, qdd, method=method, threads=threads)
        assert list(split) == list(one)
        for name in one:
            np.testing.assert_array_equal(split[name], one[name], err_msg=f"{name}, {threads} threads")


@pytest.mark.parametrize("threads", [1, 2, 3])
def test_the_first_failing_sample_is_named_whatever_the_threads(rng, paper_robot, threads):
    q, qd, qdd = random_motion(rng, paper_robot.home_height, 3000)
    q[2500, 1] = np.nan  # in the last share
    q[1200, 2] = np.inf  # in the first or second
    with pytest.raises(paradyn.PoseError, match=r"^t = 1200 s \(sample 1200\): NaN or infinity"):
        paper_robot.evaluate(q, qd, qdd, threads=threads)


@pytest.mark.parametrize("threads", [2, 3])
def test_the_first_failure_is_found_among_many_chunks(rng, paper_robot, threads):
    # 50 000 samples go out in chunks of a few thousand, taken by whichever
    # thread is free: the earliest failure is still the one named.
    q, qd, qdd = random_motion(rng, paper_robot.home_height, 50_000)
    for sample in (49_999, 40_000, 30_124, 30_123):
        q[sample, 0] = np.nan
    with pytest.raises(paradyn.PoseError, match=r"\(sample 30123\): NaN or infinity"):
        paper_robot.evaluate(q, qd, qdd, threads=threads)
