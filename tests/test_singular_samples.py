"""A singular sample kept with check=False holds its own numbers or NaN,
never another sample's: exactly on a Hooke joint's singularity the stages
after the positions cannot run."""

import numpy as np
import pytest

import paradyn

# One coordinate z and one UPS leg whose Hooke joint's first axis is x0: at
# z = 0 the leg lies along -x0, exactly on the joint's singularity.
ONE_LEG = {
    "platform": {"origin": [0.0, 0.0, 1.0], "mass": 10.0, "inertia": [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]},
    "chain": [{"name": "z", "joint": "prismatic", "axis": [0.0, 0.0, 1.0], "home": 1.0}],
    "leg": [{"name": "A", "kind": "UPS", "base": [1.0, 0.0, 0.0], "platform": [0.5, 0.0, 0.0],
             "hooke_axis": [1.0, 0.0, 0.0], "cylinder": {"mass": 2.0}, "piston": {"mass": 1.0}}],
}
Q, QD, QDD = ([[1.0], [0.5], [0.0]], [[0.1], [0.2], [0.3]], [[0.0], [1.0], [2.0]])


@pytest.fixture(scope="module")
def robot():
    return paradyn.Robot.from_config(paradyn.config_from_document(ONE_LEG))


@pytest.mark.parametrize("method", paradyn.METHODS)
def test_a_sample_on_a_hooke_singularity_has_nan_for_what_it_does_not_define(robot, method):
    res = robot.evaluate(Q, QD, QDD, method=method, check=False)
    closed = np.hypot(0.5, 1.0)  # the leg at home, its zero stroke
    assert res.stroke[2, 0] == pytest.approx(0.5 - closed, abs=1e-15)  # |A4 - A1| - closed length
    assert np.isinf(res.leg_cond[2, 0])
    for name in res:
        if name in ("t", "q", "qd", "qdd", "stroke", "leg_cond", "base_joint", "piston_joint", "ball_joint", "leg_axis",
                    "platform_position", "platform_rotation", "chain_joint", "chain_axis", "hooke_angle",
                    "ball_angle", "platform_tilt", "potential_energy"):
            assert np.isfinite(res[name][2]).all() or name == "leg_cond", name  # defined by the pose alone
        else:
            assert np.isnan(res[name][2]).all(), f"{name} of the singular sample: {res[name][2]}"
            assert np.isfinite(res[name][1]).all(), f"{name} of the regular sample before it"


def test_one_sample_on_it_is_the_batch_row(robot):
    one = robot.evaluate_one(Q[2], QD[2], QDD[2], check=False)
    assert np.isnan(one.jacobian_cond) and np.isnan(one.stroke_rate).all() and np.isnan(one.force).all()
    np.testing.assert_array_equal(one.stroke, robot.evaluate(Q, QD, QDD, check=False).stroke[2])


def test_checked_it_is_an_error_naming_the_sample_and_the_leg(robot):
    with pytest.raises(paradyn.SingularityError, match=r"^t = 2 s \(sample 2\), leg A: Hooke joint singular .*"
                                                       r"singularity measure inf above"):
        robot.evaluate(Q, QD, QDD, t=[0.0, 1.0, 2.0])
