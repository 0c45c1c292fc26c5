"""paradyn against the same mechanisms built in Pinocchio, a tree with the
ball joints cut and closed by point constraints: the paper's robot
(tests/pinocchio_reference.py) on its example and random robots, and every
kind of member of the family (tests/pinocchio_family.py) on random members
and motions: forces by both methods, every joint's reaction (forces and
moments), strokes, rates, accelerations, Hooke angles, the Jacobian and both
energies."""

import numpy as np
import pytest
from conftest import random_motion, random_parameters
from family_members import MEMBER_KINDS, paper_document, random_member
from family_members import random_motion as random_member_motion
from pinocchio_family import FamilyReference
from pinocchio_reference import pinocchio_inverse_dynamics, resolved_parameters

import paradyn

RELATIVE = 1e-9


def close(ours, theirs, scale=None, relative=RELATIVE):
    """``ours`` within `relative` of ``theirs``, relative to `scale` (default
    its largest magnitude, at least 1)."""
    scale = max(1.0, np.abs(theirs).max()) if scale is None else scale
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=relative * scale)


def test_paper_example_motion(paper_robot):
    motion = paradyn.cosine_motion(np.linspace(0.0, 3.0, 31), home_height=paper_robot.home_height)
    assert_agrees_with_paper_reference(paper_robot, resolved_parameters(), motion.q, motion.qd, motion.qdd)


@pytest.mark.parametrize("seed", range(8))
def test_random_paper_robots_and_motions(seed):
    rng = np.random.default_rng(seed)
    params = random_parameters(rng)
    robot = paradyn.Robot(**params)
    q, qd, qdd = random_motion(rng, robot.home_height, 8)
    assert_agrees_with_paper_reference(robot, resolved_parameters(**params), q, qd, qdd)


def assert_agrees_with_paper_reference(robot, params, q, qd, qdd):
    ours = robot.evaluate(q, qd, qdd, method="newton_euler")
    for s in range(len(q)):
        ref = pinocchio_inverse_dynamics(params, q[s], qd[s], qdd[s])
        close(ours.force[s], ref["force"])
        close(ours.newton_euler_force[s], ref["force"])
        close(ours.ball_force[s], ref["ball_force"])
        close(ours.stroke[s], ref["stroke"], 1.0, 1e-12)
        close(ours.stroke_rate[s], ref["stroke_rate"], 1.0, 1e-11)
        close(ours.stroke_accel[s], ref["stroke_accel"], 1.0, 1e-10)
        close(ours.phi10[s], ref["phi10"], 1.0, 1e-12)
        close(ours.phi21[s], ref["phi21"], 1.0, 1e-12)
        close(ours.kinetic_energy[s], ref["kinetic_energy"])


def member_robot(document):
    return paradyn.Robot.from_config(paradyn.config_from_document(document))


def reference_values(reference, kinds, q, qd, qdd):
    """What the reference gives, under paradyn's output names."""
    r = reference.solve(q, qd, qdd)
    legs = np.arange(len(kinds))
    actuated = np.array([2 if kind == "UPS" else 0 for kind in kinds])
    hooke = np.array([1 if kind == "UPS" else 2 for kind in kinds])
    values = {key: r[key] for key in ("force", "ball_force", "stroke", "stroke_rate", "stroke_accel", "phi10",
                                      "phi21", "phi10_rate", "phi21_rate", "phi10_accel", "phi21_accel",
                                      "jacobian", "kinetic_energy", "potential_energy", "ball_joint")}
    values.update(
        newton_euler_force=r["force"],
        chain_force=r["chain_joint_force"], chain_moment=r["chain_joint_moment"],
        prismatic_force=r["leg_joint_force"][legs, actuated], prismatic_moment=r["leg_joint_moment"][legs, actuated],
        hooke_force=r["leg_joint_force"][legs, hooke], hooke_moment=r["leg_joint_moment"][legs, hooke],
        platform_position=r["platform_position"], platform_rotation=r["platform_rotation"],
    )
    return values


# Reactions and forces to 1e-9 of the largest force; positions, angles and
# their derivatives to 1e-11 absolute (unit-sized robots and motions).
_FORCES = ("force", "newton_euler_force", "ball_force", "prismatic_force", "hooke_force", "chain_force")
_MOMENTS = ("prismatic_moment", "hooke_moment", "chain_moment")
_KINEMATICS = ("stroke", "stroke_rate", "stroke_accel", "phi10", "phi21", "phi10_rate", "phi21_rate", "phi10_accel",
               "phi21_accel", "jacobian", "ball_joint", "platform_position", "platform_rotation")


@pytest.mark.parametrize("kind", MEMBER_KINDS)
@pytest.mark.parametrize("seed", range(3))
def test_every_kind_of_member(kind, seed):
    rng = np.random.default_rng(1000 + seed)
    assert_member_agrees(random_member(rng, kind), rng)


@pytest.mark.parametrize("seed", range(3))
def test_pus_legs_with_their_rod_length_given(seed):
    # A calibrated rod is not as long as the leg at home: the Hooke centre
    # there is off the base point, on the slider's root nearer it.
    rng = np.random.default_rng(3000 + seed)
    document = random_member(rng, "hexaglide")
    for leg in document["leg"]:
        home = np.add(document["platform"]["origin"], leg["platform"]) - leg["base"]
        leg["rod_length"] = float(np.linalg.norm(home) * (1.0 + rng.uniform(-0.02, 0.02)))
    robot = member_robot(document)
    home_stroke = robot.evaluate_one(robot.home, np.zeros(6), np.zeros(6))["stroke"]
    assert np.all(np.abs(home_stroke) > 1e-4)  # the home pose has strokes of its own
    assert_member_agrees(document, rng)


def assert_member_agrees(document, rng):
    robot = member_robot(document)
    reference = FamilyReference(document)
    assert robot.coordinates == tuple(reference.coordinate_names)
    assert robot.legs == tuple(reference.leg_names) and robot.leg_kinds == tuple(reference.leg_kinds)
    q, qd, qdd = random_member_motion(rng, document, 4)
    ours = robot.evaluate(q, qd, qdd, method="newton_euler")
    for s in range(len(q)):
        theirs = reference_values(reference, robot.leg_kinds, q[s], qd[s], qdd[s])
        force_scale = max(1.0, np.abs(theirs["prismatic_force"]).max(), np.abs(theirs["chain_force"]).max())
        for key in _FORCES + _MOMENTS:
            close(ours[key][s], theirs[key], force_scale)  # N, and N m on a metre-sized robot
        for key in _KINEMATICS:
            close(ours[key][s], theirs[key], 1.0, 1e-11)
        energy = max(1.0, abs(theirs["kinetic_energy"]), abs(theirs["potential_energy"]))
        close(ours.kinetic_energy[s], theirs["kinetic_energy"], energy, 1e-12)
        close(ours.potential_energy[s], theirs["potential_energy"], energy, 1e-12)


@pytest.mark.parametrize("seed", range(3))
def test_the_paper_s_robot_is_the_same_member_both_ways(seed):
    # Its own parameters, and the same robot written in the family's keys:
    # the same results, and the family form's reaction moments and potential
    # energy are Pinocchio's.
    rng = np.random.default_rng(2000 + seed)
    params = random_parameters(rng)
    own = paradyn.Robot(**params)
    document = paper_document(**params)
    member = member_robot(document)
    assert not member.is_paper and own.is_paper
    q, qd, qdd = random_motion(rng, own.home_height, 5)
    a = own.evaluate(q, qd, qdd, method="newton_euler")
    b = member.evaluate(q, qd, qdd, method="newton_euler")
    for key in ("force", "stroke", "stroke_rate", "stroke_accel", "phi10", "phi21", "ball_force", "prismatic_force",
                "prismatic_moment", "hooke_force", "hooke_moment", "chain_force", "chain_moment", "kinetic_energy",
                "potential_energy", "jacobian", "jacobian_cond", "leg_cond"):
        close(a[key], b[key], None, 1e-12)
    close(a.passive_prismatic_moment, b.chain_moment[:, 0], None, 1e-12)
    close(a.platform_hooke_moment, b.chain_moment[:, 2], None, 1e-12)
    reference = FamilyReference(document)
    for s in range(len(q)):
        theirs = reference_values(reference, own.leg_kinds, q[s], qd[s], qdd[s])
        scale = max(1.0, np.abs(theirs["prismatic_force"]).max())
        close(a.hooke_moment[s], theirs["hooke_moment"], scale)
        close(a.prismatic_moment[s], theirs["prismatic_moment"], scale)
        close(a.passive_prismatic_moment[s], theirs["chain_moment"][0], scale)
        close(a.platform_hooke_moment[s], theirs["chain_moment"][2], scale)
        close(a.potential_energy[s], theirs["potential_energy"], max(1.0, abs(theirs["potential_energy"])), 1e-12)
