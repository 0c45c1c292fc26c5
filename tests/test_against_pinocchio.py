"""paradyn's actuator forces (both methods) and ball-joint forces against the same mechanism built in Pinocchio
(tests/pinocchio_reference.py: a tree with the ball joints cut and closed by
point constraints), on the paper's example and on random robots and motions."""

import numpy as np
import pytest
from conftest import random_motion, random_parameters
from pinocchio_reference import pinocchio_inverse_dynamics, resolved_parameters

import paradyn

RELATIVE = 1e-9


def assert_agrees(robot, params, q, qd, qdd):
    ours = robot.evaluate(q, qd, qdd)
    newton = robot.evaluate(q, qd, qdd, method="newton_euler")
    for s in range(len(q)):
        ref = pinocchio_inverse_dynamics(params, q[s], qd[s], qdd[s])
        scale = max(1.0, np.abs(ref["force"]).max())
        np.testing.assert_allclose(ours.force[s], ref["force"], rtol=0, atol=RELATIVE * scale)
        np.testing.assert_allclose(newton.force[s], ref["force"], rtol=0, atol=RELATIVE * scale)
        ball_scale = max(1.0, np.abs(ref["ball_force"]).max())
        np.testing.assert_allclose(newton.ball_force[s], ref["ball_force"], rtol=0, atol=RELATIVE * ball_scale)
        np.testing.assert_allclose(ours.stroke[s], ref["stroke"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours.stroke_rate[s], ref["stroke_rate"], rtol=0, atol=1e-11)
        np.testing.assert_allclose(ours.stroke_accel[s], ref["stroke_accel"], rtol=0, atol=1e-10)
        np.testing.assert_allclose(ours.phi10[s], ref["phi10"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours.phi21[s], ref["phi21"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours.kinetic_energy[s], ref["kinetic_energy"], rtol=1e-12, atol=1e-12)


def test_paper_example_motion(paper_robot):
    motion = paradyn.cosine_motion(np.linspace(0.0, 3.0, 31), home_height=paper_robot.home_height)
    assert_agrees(paper_robot, resolved_parameters(), motion.q, motion.qd, motion.qdd)


@pytest.mark.parametrize("seed", range(12))
def test_random_robots_and_motions(seed):
    rng = np.random.default_rng(seed)
    params = random_parameters(rng)
    robot = paradyn.Robot(**params)
    q, qd, qdd = random_motion(rng, robot.home_height, 8)
    assert_agrees(robot, resolved_parameters(**params), q, qd, qdd)
