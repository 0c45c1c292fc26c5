"""Checks of the family reference ``pinocchio_family.py`` itself (no paradyn code).

The reference must be exact to round-off, so it is checked against what holds
for any correct model of docs/mechanisms.md: the written
geometry (product of exponentials, strokes, Hooke angles), finite differences
of positions, the power balance, statics by the gradient of the potential
energy, Newton-Euler on every body from the reported reactions, frictionless
joints (no reaction along a free direction), ``J^T f = M qdd + h`` with the
kinetic energy ``qd^T M qd / 2``, and the paper's robot against the older
paper-only reference ``pinocchio_reference.py``.

Finite differences use the fourth-order central stencil; with the steps
below their truncation and round-off errors are about 1e-11 relative, and the
tolerances of 1e-8 relative leave a wide margin while still catching any
wrong term.
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from family_members import (
    MEMBER_KINDS,
    MOTION_CONDITION_LIMIT,
    paper_document,
    random_member,
    random_motion,
    random_paper_parameters,
)
from pinocchio_family import FamilyReference, resolve_document
from pinocchio_reference import pinocchio_inverse_dynamics, resolved_parameters

import pinocchio as pin

SAMPLES = 3
STEP = 3e-4
FD_RELATIVE = 1e-8
EXACT_RELATIVE = 1e-12

# Per kind two members: one with the preset's axes (tilt 0), one turned off
# them (the paper's robot is never turned: two random parameter sets).
MEMBERS = [
    pytest.param((kind, tilt), id=f"{kind}-{number}")
    for kind in MEMBER_KINDS
    for number, tilt in enumerate((0.0, 0.3))
]


@pytest.fixture(scope="module", params=MEMBERS)
def member(request):
    """A random member, its reference and a few random states near home."""
    kind, tilt = request.param
    rng = np.random.default_rng([MEMBER_KINDS.index(kind), int(10 * tilt)])
    document = random_member(rng, kind, tilt)
    return FamilyReference(document), *random_motion(rng, document, SAMPLES)


def derivative(function, x, step):
    """Fourth-order central difference of ``function`` at ``x``."""
    values = [np.asarray(function(x + m * step), dtype=float) for m in (-2, -1, 1, 2)]
    return (values[0] - 8.0 * values[1] + 8.0 * values[2] - values[3]) / (12.0 * step)


def along_path(reference, q, qd, qdd):
    """``t -> solve`` along the path ``q + qd t + qdd t^2 / 2`` (constant qdd)."""
    return lambda t: reference.solve(q + qd * t + qdd * t**2 / 2.0, qd + qdd * t, qdd)


def rotation_about(axis, angle):
    """Rotation matrix about a unit ``axis`` (Rodrigues)."""
    skew = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * skew + (1.0 - np.cos(angle)) * skew @ skew


def chain_poses(document, q):
    """Body poses ``(R_j, t_j)`` by the product of exponentials of docs/mechanisms.md.

    ``T_j = exp(S_1 (q_1 - h_1)) ... exp(S_j (q_j - h_j))``, a revolute factor
    being the rotation about its axis through its point, a prismatic one the
    translation along its axis.
    """
    rotation, translation = np.eye(3), np.zeros(3)
    poses = []
    for joint, value in zip(document["chain"], q):
        angle = value - joint["home"]
        if joint["joint"] == "revolute":
            step = rotation_about(joint["axis"], angle)
            offset = joint["point"] - step @ joint["point"]
        else:
            step, offset = np.eye(3), joint["axis"] * angle
        translation = translation + rotation @ offset
        rotation = rotation @ step
        poses.append((rotation, translation))
    return poses


def hooke_frame(leg):
    """``u, w0, v`` and the home axis ``n0`` of a leg (the conventions).

    At home the Hooke centre is the base point (UPS), on the slider at the home stroke (PUS) or the
    crank tip at the home stroke (RUS).
    """
    n0 = leg["ball_home"] - leg_axis(leg, leg["ball_home"], leg.get("home_stroke", 0.0))[0]
    n0 /= np.linalg.norm(n0)
    u = leg["hooke_axis"]
    w0 = np.cross(n0, u)
    w0 /= np.linalg.norm(w0)
    return u, w0, np.cross(u, w0), n0


def legs_of(reference):
    """The resolved legs, each with its ball centre at home added."""
    origin = reference.document["platform"]["origin"]
    return [leg | {"ball_home": origin + leg["platform"]} for leg in reference.document["leg"]]


def crank_turn(leg, stroke):
    """The rotation of the body carrying the Hooke joint from home: a RUS crank's, by its angle
    less its home angle; else none."""
    return rotation_about(leg["axis"], stroke - leg["home_stroke"]) if leg["kind"] == "RUS" else np.eye(3)


def leg_axis(leg, ball, stroke):
    """Hooke centre and unit leg axis: UPS from the base, PUS from base + stroke axis, RUS
    from the crank tip turned by the stroke about the motor axis."""
    if leg["kind"] == "UPS":
        centre = leg["base"]
    elif leg["kind"] == "PUS":
        centre = leg["base"] + stroke * leg["axis"]
    else:
        centre = leg["base"] + rotation_about(leg["axis"], stroke) @ (leg["crank_tip"] - leg["base"])
    axis = ball - centre
    return centre, axis / np.linalg.norm(axis)


def scale_of(result):
    """Force scale of a result (N), at least 1."""
    return max(1.0, np.abs(result["force"]).max(), np.abs(result["ball_force"]).max())


# --------------------------------------------------------------------------
# The document and its defaults


def minimal_document():
    """Two legs with only the required keys: every optional one defaulted."""
    return {
        "platform": {"origin": [0.0, 0.0, 1.0]},
        "chain": [
            {"name": "z", "joint": "prismatic", "axis": [0.0, 0.0, 2.0]},
            {"name": "a", "joint": "revolute", "axis": [0.0, 1.0, 0.0], "point": [0.0, 0.0, 1.0]},
        ],
        "leg": [
            {
                "name": "U",
                "kind": "UPS",
                "base": [1.0, 0.0, 0.0],
                "platform": [0.2, 0.0, 0.0],
                "hooke_axis": [1.0, 0.0, 0.0],
                "cylinder": {"mass": 2.0},
                "piston": {"mass": 1.0, "length": 0.5},
            },
            {
                "name": "P",
                "kind": "PUS",
                "base": [-0.6, 0.0, 0.2],
                "platform": [-0.2, 0.0, 0.0],
                "axis": [0.6, 0.0, -2.0],
                "hooke_axis": [0.0, 1.0, 0.0],
                "rod": {"mass": 1.5},
            },
        ],
    }


def test_defaults_of_the_conventions():
    doc = resolve_document(minimal_document())
    assert doc["gravity"] == 9.81
    platform = doc["platform"]
    assert platform["mass"] == 0.0
    np.testing.assert_array_equal(platform["com"], 0.0)
    np.testing.assert_array_equal(platform["inertia"], 0.0)
    z, a = doc["chain"]
    np.testing.assert_array_equal(z["axis"], [0.0, 0.0, 1.0])
    np.testing.assert_array_equal(z["point"], 0.0)  # the base origin for the first joint
    assert z["home"] == 0.0 and z["mass"] == 0.0
    np.testing.assert_array_equal(a["com"], a["point"])
    # A prismatic joint after another takes that joint's point.
    swapped = minimal_document()
    swapped["chain"].reverse()
    np.testing.assert_array_equal(resolve_document(swapped)["chain"][1]["point"], a["point"])
    ups, pus = doc["leg"]
    length = np.hypot(0.8, 1.0)
    assert ups["closed_length"] == pytest.approx(length, rel=1e-15)
    assert ups["cylinder"]["length"] == ups["closed_length"]
    assert ups["cylinder"]["com"] == pytest.approx(length / 2)
    assert ups["cylinder"]["inertia_transverse"] == pytest.approx(2.0 * length**2 / 12)
    assert ups["cylinder"]["inertia_axial"] == 0.0
    assert ups["piston"]["com"] == 0.25
    assert ups["piston"]["inertia_transverse"] == pytest.approx(1.0 * 0.25 / 12)
    np.testing.assert_array_equal(ups["ball_axis"], [0.0, 0.0, 1.0])
    rod_length = np.hypot(0.4, 0.8)
    assert pus["rod_length"] == pytest.approx(rod_length, rel=1e-15)
    assert pus["slider"]["mass"] == 0.0
    assert pus["rod"]["com"] == pytest.approx(rod_length / 2)
    assert pus["rod"]["inertia_transverse"] == pytest.approx(1.5 * rod_length**2 / 12)
    np.testing.assert_allclose(
        pus["axis"], np.array([0.3, 0.0, -1.0]) / np.hypot(0.3, 1.0), rtol=1e-15
    )

    reference = FamilyReference(minimal_document())
    assert reference.coordinate_names == ("z", "a") and reference.leg_kinds == ("UPS", "PUS")
    result = reference.solve(reference.home, np.zeros(2), np.zeros(2))
    for key in ("stroke", "phi10", "phi21"):
        np.testing.assert_allclose(result[key], 0.0, atol=1e-15)


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda d: d["chain"][0].update(axis=[0.0, 0.0, 0.0]), "zero vector"),
        (lambda d: d["chain"][1].pop("point"), "point is required"),
        (lambda d: d["platform"].update(mass=1.0), "inertia is required"),
        (lambda d: d["leg"][0].update(hooke_axis=[-0.8, 0.0, 1.0]), "lies along the leg"),
        (lambda d: d["leg"][1].update(axis=[2.0, 0.0, -1.0]), "perpendicular to its slider"),
        (lambda d: d["leg"].pop(), "n = k"),
        (lambda d: d["leg"][1].update(name="U"), "duplicate"),
        (
            lambda d: d["chain"][1].update(inertia=[[1, 0, 0], [0, -1, 0], [0, 0, 1]]),
            "semi-definite",
        ),
    ],
)
def test_invalid_documents_raise(edit, message):
    document = minimal_document()
    edit(document)
    with pytest.raises(ValueError, match=message):
        FamilyReference(document)


def test_unassemblable_pose_raises():
    reference = FamilyReference(minimal_document())
    # 2 m higher, the ball is farther than the rod's length from the
    # inclined rail of the PUS leg.
    with pytest.raises(ValueError, match="cannot be assembled"):
        reference.solve([2.0, 0.0], np.zeros(2), np.zeros(2))
    with pytest.raises(ValueError, match="shape"):
        reference.solve([0.0], [0.0], [0.0])


# --------------------------------------------------------------------------
# Kinematics


def test_loop_closure_and_constraint_rates(member):
    """Newton to round-off; ``J_c v = 0``; ``J_c a = -drift``: ball and tip accelerate alike."""
    reference, q, qd, qdd = member
    model = reference.model
    data = model.createData()
    for s in range(SAMPLES):
        config, velocity, basis, bias_acceleration, constraint = reference._state(q[s], qd[s])
        residual, _ = reference._closure(config)
        assert np.abs(residual).max() < 1e-14 * reference._length_scale
        np.testing.assert_allclose(constraint @ velocity, 0.0, atol=1e-13)
        acceleration = basis @ qdd[s] + bias_acceleration
        pin.forwardKinematics(model, data, config, velocity, acceleration)
        pin.updateFramePlacements(model, data)
        for number in range(len(reference.leg_names)):
            ball, tip = (
                model.getFrameId(f"{reference.leg_names[number]}_{end}") for end in ("ball", "tip")
            )
            relative = (
                pin.getFrameClassicalAcceleration(model, data, ball, pin.LOCAL_WORLD_ALIGNED).linear
                - pin.getFrameClassicalAcceleration(
                    model, data, tip, pin.LOCAL_WORLD_ALIGNED
                ).linear
            )
            np.testing.assert_allclose(relative, 0.0, atol=1e-12)


def test_geometry_matches_the_written_model(member):
    """Platform pose by products of exponentials; strokes and Hooke angles in closed form."""
    reference, q, _, _ = member
    document = reference.document
    for s in range(SAMPLES):
        result = reference.solve(q[s], np.zeros_like(q[s]), np.zeros_like(q[s]))
        rotation, translation = chain_poses(document, q[s])[-1]
        centre = rotation @ document["platform"]["origin"] + translation
        np.testing.assert_allclose(result["platform_position"], centre, atol=1e-14)
        np.testing.assert_allclose(result["platform_rotation"], rotation, atol=1e-14)
        for i, leg in enumerate(legs_of(reference)):
            ball = centre + rotation @ leg["platform"]
            np.testing.assert_allclose(result["ball_joint"][i], ball, atol=1e-14)
            d = ball - leg["base"]
            if leg["kind"] == "UPS":
                stroke = np.linalg.norm(d) - leg["closed_length"]
            elif leg["kind"] == "RUS":
                # A cos + B sin = E for the crank tip's circle, the root whose rod leans as at home.
                a, crank = leg["axis"], leg["crank_tip"] - leg["base"]
                radial = crank - (crank @ a) * a
                A, B = d @ radial, d @ np.cross(a, radial)
                E = (d @ d + crank @ crank - leg["rod_length"] ** 2) / 2.0 - (crank @ a) * (d @ a)
                stroke = np.arctan2(B, A) - leg["branch"] * np.arccos(E / np.hypot(A, B))
                stroke = np.mod(stroke + np.pi, 2.0 * np.pi) - np.pi
            else:
                s_d = leg["axis"] @ d
                sigma = np.sign(leg["axis"] @ (leg["ball_home"] - leg["base"]))
                stroke = s_d - sigma * np.sqrt(s_d**2 - d @ d + leg["rod_length"] ** 2)
            assert result["stroke"][i] == pytest.approx(stroke, abs=1e-13)
            # n = C (-cos(psi) u - sin(psi) sin(phi1) w0 + sin(psi) cos(phi1) v), sin(psi) > 0,
            # C the crank's turn (RUS).
            u, w0, v, n0 = hooke_frame(leg)
            _, n = leg_axis(leg, ball, stroke)
            n = crank_turn(leg, stroke).T @ n
            psi = np.arctan2(np.hypot(n @ w0, n @ v), -(n @ u))
            beta = np.arctan2(n0 @ v, -(n0 @ u))
            assert result["phi10"][i] == pytest.approx(np.arctan2(-(n @ w0), n @ v), abs=1e-13)
            assert result["phi21"][i] == pytest.approx(psi - beta, abs=1e-13)


def test_home_pose(member):
    reference = member[0]
    k = len(reference.home)
    result = reference.solve(reference.home, np.zeros(k), np.zeros(k))
    origin = reference.document["platform"]["origin"]
    np.testing.assert_allclose(result["platform_position"], origin, atol=1e-15)
    np.testing.assert_allclose(result["platform_rotation"], np.eye(3), atol=1e-15)
    for i, leg in enumerate(legs_of(reference)):
        home = (
            np.linalg.norm(leg["ball_home"] - leg["base"]) - leg["closed_length"]
            if leg["kind"] == "UPS"
            else leg.get("home_stroke", 0.0)  # a rod of its own length moves the slider or crank at home
        )
        assert result["stroke"][i] == pytest.approx(home, abs=1e-15)
    np.testing.assert_allclose(result["phi10"], 0.0, atol=1e-15)
    np.testing.assert_allclose(result["phi21"], 0.0, atol=1e-15)
    assert result["kinetic_energy"] == 0.0


def test_rates_match_finite_differences(member):
    """Rates and accelerations of the strokes and Hooke angles, and d stroke / dq."""
    reference, q, qd, qdd = member
    for s in range(SAMPLES):
        path = along_path(reference, q[s], qd[s], qdd[s])
        result = path(0.0)
        for name in ("stroke", "phi10", "phi21"):
            rate = derivative(lambda t, key=name: path(t)[key], 0.0, STEP)
            accel = derivative(lambda t, key=f"{name}_rate": path(t)[key], 0.0, STEP)
            np.testing.assert_allclose(result[f"{name}_rate"], rate, atol=FD_RELATIVE)
            np.testing.assert_allclose(result[f"{name}_accel"], accel, atol=FD_RELATIVE)
        for j in range(len(q[s])):
            column = derivative(
                lambda x: reference.solve(q[s] + x * np.eye(len(q[s]))[j], qd[s], qdd[s])["stroke"],
                0.0,
                STEP,
            )
            np.testing.assert_allclose(result["jacobian"][:, j], column, atol=FD_RELATIVE)


def test_continuation_from_a_previous_solution(member):
    reference, q, qd, qdd = member
    previous = reference.solve(q[0], qd[0], qdd[0])
    for s in range(1, SAMPLES):
        from_home = reference.solve(q[s], qd[s], qdd[s])
        continued = reference.solve(q[s], qd[s], qdd[s], guess=previous)
        for key in ("stroke", "phi10", "phi21", "force"):
            np.testing.assert_allclose(
                continued[key], from_home[key], rtol=0, atol=1e-12 * scale_of(from_home)
            )
        previous = continued


# --------------------------------------------------------------------------
# Dynamics against physics


def test_power_balance(member):
    """Frictionless joints and workless cuts: sum f stroke_rate = d(T + V)/dt."""
    reference, q, qd, qdd = member
    for s in range(SAMPLES):
        path = along_path(reference, q[s], qd[s], qdd[s])
        result = path(0.0)
        power = result["force"] @ result["stroke_rate"]
        energy_rate = derivative(
            lambda t: path(t)["kinetic_energy"] + path(t)["potential_energy"], 0.0, STEP
        )
        scale = np.abs(result["force"]) @ np.abs(result["stroke_rate"]) + 1.0
        assert power == pytest.approx(energy_rate, abs=FD_RELATIVE * scale)


def test_statics_by_the_gradient_of_the_potential(member):
    """At rest J^T f = grad V (virtual work), and h(q, 0) = grad V."""
    reference, q, _, _ = member
    k = len(reference.home)
    zero = np.zeros(k)
    for s in range(SAMPLES):
        result = reference.solve(q[s], zero, zero)
        gradient = np.array(
            [
                derivative(
                    lambda x: reference.solve(q[s] + x * np.eye(k)[j], zero, zero)[
                        "potential_energy"
                    ],
                    0.0,
                    STEP,
                )
                for j in range(k)
            ]
        )
        force = np.linalg.solve(result["jacobian"].T, gradient)
        np.testing.assert_allclose(result["force"], force, atol=FD_RELATIVE * scale_of(result))
        np.testing.assert_allclose(
            reference.bias(q[s], zero), gradient, atol=FD_RELATIVE * scale_of(result)
        )


def test_equation_of_motion_in_q(member):
    """J^T f = M qdd + h; M symmetric positive definite; T = qd^T M qd / 2."""
    reference, q, qd, qdd = member
    for s in range(SAMPLES):
        result = reference.solve(q[s], qd[s], qdd[s])
        mass = reference.mass_matrix(q[s])
        assert np.abs(mass - mass.T).max() <= EXACT_RELATIVE * np.abs(mass).max()
        assert np.linalg.eigvalsh(mass).min() > 0.0
        lhs = result["jacobian"].T @ result["force"]
        rhs = mass @ qdd[s] + reference.bias(q[s], qd[s])
        np.testing.assert_allclose(lhs, rhs, rtol=0, atol=EXACT_RELATIVE * scale_of(result))
        energy = 0.5 * qd[s] @ mass @ qd[s]
        assert result["kinetic_energy"] == pytest.approx(energy, rel=EXACT_RELATIVE)


def _axisymmetric(table, n):
    nn = np.outer(n, n)
    return table["inertia_transverse"] * (np.eye(3) - nn) + table["inertia_axial"] * nn


def bodies(reference, q, result):
    """Every body: its Pinocchio joint, its parts and the actions on it.

    Mass properties from the resolved document alone (docs/mechanisms.md and the
    conventions). ``parts``: ``(mass, com, inertia about com)`` in base
    axes; ``actions``: ``(force, moment about point, point)``. A joint's
    reaction acts on its body and, reversed, on the previous body.
    """
    document = reference.document
    poses = chain_poses(document, q)
    chain_forces, chain_moments = result["chain_joint_force"], result["chain_joint_moment"]
    out = []
    points = [
        rotation @ joint["point"] + translation
        for joint, (rotation, translation) in zip(document["chain"], poses)
    ]
    k = len(poses)
    for j, (joint, (rotation, translation)) in enumerate(zip(document["chain"], poses)):
        parts = [
            (
                joint["mass"],
                rotation @ joint["com"] + translation,
                rotation @ joint["inertia"] @ rotation.T,
            )
        ]
        actions = [(chain_forces[j], chain_moments[j], points[j])]
        if j + 1 < k:
            actions.append((-chain_forces[j + 1], -chain_moments[j + 1], points[j + 1]))
        else:
            platform = document["platform"]
            centre = rotation @ platform["origin"] + translation
            parts.append(
                (
                    platform["mass"],
                    centre + rotation @ platform["com"],
                    rotation @ platform["inertia"] @ rotation.T,
                )
            )
            actions += [
                (mu, np.zeros(3), ball)
                for mu, ball in zip(result["ball_force"], result["ball_joint"])
            ]
        out.append((reference.chain_joints[j], parts, actions))
    for i, leg in enumerate(document["leg"]):
        ball, stroke = result["ball_joint"][i], result["stroke"][i]
        centre, n = leg_axis(leg, ball, stroke)
        forces, moments = result["leg_joint_force"][i], result["leg_joint_moment"][i]
        mu = result["ball_force"][i]
        if leg["kind"] == "UPS":
            cylinder, piston = leg["cylinder"], leg["piston"]
            a3 = ball - piston["length"] * n
            body_points = (centre, centre, a3)
            parts = (
                [],
                [(cylinder["mass"], centre + cylinder["com"] * n, _axisymmetric(cylinder, n))],
                [(piston["mass"], ball - piston["com"] * n, _axisymmetric(piston, n))],
            )
        elif leg["kind"] == "RUS":
            rod, crank = leg["rod"], leg["crank"]
            turn = crank_turn(leg, stroke)
            body_points = (leg["base"], centre, centre)
            parts = (
                [(crank["mass"], leg["base"] + turn @ (crank["com"] - leg["base"]),
                  turn @ crank["inertia"] @ turn.T)],
                [],
                [(rod["mass"], centre + rod["com"] * n, _axisymmetric(rod, n))],
            )
        else:
            rod = leg["rod"]
            body_points = (centre, centre, centre)
            parts = (
                [(leg["slider"]["mass"], centre, np.zeros((3, 3)))],
                [],
                [(rod["mass"], centre + rod["com"] * n, _axisymmetric(rod, n))],
            )
        for j in range(3):
            actions = [(forces[j], moments[j], body_points[j])]
            if j < 2:
                actions.append((-forces[j + 1], -moments[j + 1], body_points[j + 1]))
            else:
                actions.append((-mu, np.zeros(3), ball))
            out.append((reference.leg_joints[i][j], parts[j], actions))
    return out


def test_newton_euler_on_every_body(member):
    """Each body: sum of forces = m a_com, sum of moments = dH/dt, from the reactions.

    Velocities and accelerations of the bodies from Pinocchio's forward
    kinematics of the closed tree (checked above by finite differences);
    masses, centres of mass, inertias and where each reaction acts from the
    document and the conventions.
    """
    reference, q, qd, qdd = member
    model = reference.model
    data = model.createData()
    weight = np.array([0.0, 0.0, -reference.document["gravity"]])
    for s in range(SAMPLES):
        result = reference.solve(q[s], qd[s], qdd[s])
        config, velocity, basis, bias_acceleration, _ = reference._state(q[s], qd[s])
        pin.forwardKinematics(model, data, config, velocity, basis @ qdd[s] + bias_acceleration)
        force_scale = scale_of(result)
        for joint, parts, actions in bodies(reference, q[s], result):
            placement, v, a = data.oMi[joint], data.v[joint], data.a[joint]
            rotation = placement.rotation
            omega, alpha = rotation @ v.angular, rotation @ a.angular
            about = actions[0][2]
            force = sum(f for f, _, _ in actions)
            moment = sum(m + np.cross(p - about, f) for f, m, p in actions)
            for mass, com, inertia in parts:
                r = placement.actInv(com)  # com in the body frame
                com_accel = rotation @ (
                    a.linear
                    + np.cross(a.angular, r)
                    + np.cross(v.angular, v.linear + np.cross(v.angular, r))
                )
                force = force + mass * (weight - com_accel)
                moment = moment + np.cross(com - about, mass * (weight - com_accel))
                moment = moment - inertia @ alpha - np.cross(omega, inertia @ omega)
            np.testing.assert_allclose(force, 0.0, atol=EXACT_RELATIVE * force_scale)
            np.testing.assert_allclose(
                moment, 0.0, atol=EXACT_RELATIVE * force_scale * reference._length_scale
            )


def test_reactions_have_no_component_along_free_directions(member):
    """Frictionless joints: a revolute joint's moment about its axis and a
    prismatic joint's force along it vanish, except the actuated one's = f."""
    reference, q, qd, qdd = member
    document = reference.document
    for s in range(SAMPLES):
        result = reference.solve(q[s], qd[s], qdd[s])
        scale = scale_of(result)
        rotation = np.eye(3)
        for j, (joint, (next_rotation, _)) in enumerate(
            zip(document["chain"], chain_poses(document, q[s]))
        ):
            axis = rotation @ joint["axis"]  # moved by the bodies before it
            free = result[
                "chain_joint_moment" if joint["joint"] == "revolute" else "chain_joint_force"
            ][j]
            assert abs(free @ axis) < EXACT_RELATIVE * scale * reference._length_scale
            rotation = next_rotation
        for i, leg in enumerate(legs_of(reference)):
            u, w0, _, _ = hooke_frame(leg)
            turn = crank_turn(leg, result["stroke"][i])
            w = turn @ rotation_about(u, result["phi10"][i]) @ w0
            u = turn @ u
            _, n = leg_axis(leg, result["ball_joint"][i], result["stroke"][i])
            forces, moments = result["leg_joint_force"][i], result["leg_joint_moment"][i]
            if leg["kind"] == "UPS":
                revolute, actuated, axis = ((0, u), (1, w)), forces[2], n
            elif leg["kind"] == "RUS":  # the motor's torque about its axis
                revolute, actuated, axis = ((1, u), (2, w)), moments[0], leg["axis"]
            else:
                revolute, actuated, axis = ((1, u), (2, w)), forces[0], leg["axis"]
            for j, hinge in revolute:
                assert abs(moments[j] @ hinge) < EXACT_RELATIVE * scale * reference._length_scale
            assert actuated @ axis == pytest.approx(result["force"][i], abs=EXACT_RELATIVE * scale)


# --------------------------------------------------------------------------
# The paper's robot: the same numbers as the paper-only reference


@pytest.mark.parametrize("seed", [None, 0, 1, 2])
def test_paper_member_equals_paper_reference(seed):
    """Forces, ball forces, strokes, angles and energies at 1e-10 relative.

    ``paper_document`` puts link 1's com at D1, the older reference at
    mid-link: V differs by the constant m1 g l1 / 2.
    """
    rng = np.random.default_rng(seed)
    parameters = {} if seed is None else random_paper_parameters(rng)
    document = paper_document(**parameters)
    reference = FamilyReference(document)
    resolved = resolved_parameters(**parameters)
    offset = (
        resolved["passive_link_mass"] * resolved["gravity"] * resolved["passive_link_length"] / 2.0
    )
    q, qd, qdd = random_motion(rng, document, SAMPLES, size=1.5)
    for s in range(SAMPLES):
        ours = reference.solve(q[s], qd[s], qdd[s])
        theirs = pinocchio_inverse_dynamics(parameters, q[s], qd[s], qdd[s])
        scale = scale_of(theirs)
        for key in ("force", "ball_force"):
            np.testing.assert_allclose(ours[key], theirs[key], rtol=0, atol=1e-10 * scale)
        for key in ("stroke", "stroke_rate", "stroke_accel", "phi10", "phi21"):
            np.testing.assert_allclose(ours[key], theirs[key], rtol=0, atol=1e-12)
        assert ours["kinetic_energy"] == pytest.approx(
            theirs["kinetic_energy"], rel=1e-10, abs=1e-12
        )
        assert ours["potential_energy"] + offset == pytest.approx(
            theirs["potential_energy"], rel=1e-10
        )


# --------------------------------------------------------------------------
# Independence and the generators


def test_reference_does_not_import_paradyn():
    """The reference and the generators run without paradyn (a fresh interpreter)."""
    code = (
        "import sys; sys.path.insert(0, sys.argv[1]); "
        "import pinocchio_family, family_members; "
        "assert not any(m.split('.')[0] == 'paradyn' for m in sys.modules), 'paradyn imported'"
    )
    subprocess.run([sys.executable, "-c", code, str(Path(__file__).parent)], check=True)


@pytest.mark.parametrize("kind", MEMBER_KINDS)
def test_generators_are_seeded_and_give_good_motions(kind):
    first = random_member(np.random.default_rng(7), kind)
    second = random_member(np.random.default_rng(7), kind)
    assert first == second  # plain lists and floats, as tomllib gives
    reference = FamilyReference(first)
    q, qd, qdd = random_motion(np.random.default_rng(8), first, 4)
    assert q.shape == qd.shape == qdd.shape == (4, len(reference.home))
    for sample in q:
        measures = reference.condition(sample)
        assert max(measures["kappa"], measures["leg_kappa"].max()) < MOTION_CONDITION_LIMIT
