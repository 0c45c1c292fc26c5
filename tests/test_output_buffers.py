"""Output buffers of dropped results are reused by the next batch of the same
size: never those of a result, or of a view, still alive."""

import gc

import numpy as np
from conftest import random_motion

OUTPUTS = ("stroke", "force", "power")


def test_a_live_result_and_its_views_keep_their_values_through_later_batches(rng, paper_robot):
    motions = [random_motion(rng, paper_robot.home_height, 20_000) for _ in range(3)]
    first = paper_robot.evaluate(*motions[0], outputs=OUTPUTS)
    expected = {name: first[name].copy() for name in OUTPUTS}
    view = first["force"][100:200]
    second = paper_robot.evaluate(*motions[1], outputs=OUTPUTS)
    del first
    gc.collect()
    third = paper_robot.evaluate(*motions[2], outputs=OUTPUTS)  # may reuse the buffers of stroke and power
    np.testing.assert_array_equal(view, expected["force"][100:200])
    assert not np.shares_memory(third["force"], view)
    assert not any(np.shares_memory(third[name], second[name]) for name in OUTPUTS)


def test_a_batch_into_reused_buffers_equals_one_into_fresh_ones(rng, paper_robot):
    q, qd, qdd = random_motion(rng, paper_robot.home_height, 20_000)
    fresh = paper_robot.evaluate(q, qd, qdd)
    expected = {name: np.array(fresh[name]) for name in fresh}
    for _ in range(3):  # every output, each time into the buffers the last one dropped
        del fresh
        gc.collect()
        fresh = paper_robot.evaluate(q, qd, qdd)
        for name, values in expected.items():
            np.testing.assert_array_equal(fresh[name], values, err_msg=name)
