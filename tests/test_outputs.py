"""The outputs: a subset has the values of the full batch and no others;
each sample has its own bodies' orientations."""

import numpy as np
import pytest
from conftest import random_motion
from presets import EXAMPLES

import paradyn


def test_subset_has_the_values_of_the_full_batch(paper_robot, rng):
    """Bit for bit, but where the subset goes through the stages in packs of
    samples (an actuator's and the singularity measures' outputs): to
    round-off there, as docs/python-api.md says."""
    q, qd, qdd = random_motion(rng, paper_robot.home_height, 500)
    full = paper_robot.evaluate(q, qd, qdd, method="newton_euler")
    for names, packed in ((("force",), True), (("force", "power", "jacobian_cond"), True),
                          (("ball_force", "leg_rotation"), False), (("force", "ball_joint"), False)):
        part = paper_robot.evaluate(q, qd, qdd, method="newton_euler", outputs=names)
        assert set(part) == {"t", "q", "qd", "qdd", *names}
        for name in names:
            if packed:
                assert np.all(np.abs(part[name] - full[name]) <= 1e-12 * (1.0 + np.abs(full[name]))), name
            else:
                assert part[name].tobytes() == full[name].tobytes(), name


def test_outputs_are_the_documented_ones(paper_robot, rng):
    q, qd, qdd = random_motion(rng, paper_robot.home_height, 3)
    # Without friction, no friction; the regressor only by name.
    default = {"t", "q", "qd", "qdd", *paradyn.OUTPUTS} - {"friction", "regressor"}
    assert set(paper_robot.evaluate(q, qd, qdd)) == default
    newton = paper_robot.evaluate(q, qd, qdd, method="newton_euler")
    assert set(newton) == {*default, *paradyn.REACTIONS}
    rough = paradyn.Robot(friction_coulomb=10.0)
    assert set(rough.evaluate(q, qd, qdd)) == {*default, "friction"}
    assert "computed only when asked for by name" in paradyn.OUTPUTS["regressor"][2]


@pytest.mark.parametrize("names, method", [(("forces",), "virtual_powers"), (("ball_force",), "virtual_powers")])
def test_unknown_outputs_are_refused(paper_robot, names, method):
    q = np.array([[paper_robot.home_height, 0.0, 0.0]])
    with pytest.raises(ValueError, match=f"outputs: unknown output '{names[0]}'"):
        paper_robot.evaluate(q, 0 * q, 0 * q, method=method, outputs=names)


@pytest.mark.parametrize("name", ["paper", "gough_stewart", "pus3_paper_leg", "rus_stewart"])
def test_each_sample_gets_its_own_bodies_orientations(name, rng):
    """cross_rotation and leg_rotation, formed once a sample for both, are
    each sample's own: rotations that carry the leg's home axis to its axis
    now, and whose relative turn is about one axis fixed in the cross (the
    Hooke joint's second) at every sample."""
    robot = paradyn.Robot.from_config(EXAMPLES / f"{name}.toml")
    k, n = len(robot.home), 50
    reach = 0.02 if name == "rus_stewart" else 0.05
    q = robot.home + rng.uniform(-reach, reach, (n, k))
    names = ("cross_rotation", "leg_rotation", "leg_axis")
    out = robot.evaluate(q, np.zeros((n, k)), np.zeros((n, k)), outputs=names)
    home = robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k))
    cross, leg, axis = out["cross_rotation"], out["leg_rotation"], out["leg_axis"]
    eye = np.eye(3)
    for rotation in (cross, leg):
        assert np.abs(np.swapaxes(rotation, -1, -2) @ rotation - eye).max() < 1e-12
        assert np.abs(np.linalg.det(rotation) - 1.0).max() < 1e-12
    # R_leg n0 = n, sample by sample: a stale or another sample's matrix fails here.
    carried = np.einsum("slij,lj->sli", leg, home["leg_axis"])
    assert np.abs(carried - axis).max() < 1e-12
    assert np.abs(np.diff(axis, axis=0)).max() > 1e-3  # the samples' axes differ
    # cross^T leg = Rot(w0, phi21): the same axis w0 at every sample.
    relative = np.swapaxes(cross, -1, -2) @ leg
    w0 = np.stack([relative[..., 2, 1] - relative[..., 1, 2], relative[..., 0, 2] - relative[..., 2, 0],
                   relative[..., 1, 0] - relative[..., 0, 1]], axis=-1)
    turned = np.linalg.norm(w0, axis=-1)  # 2 sin(phi21): the axis is defined where it is not tiny
    assert (turned > 1e-6).mean() > 0.5
    w0 = w0[turned > 1e-6] / turned[turned > 1e-6][:, None]
    legs = np.nonzero(turned > 1e-6)[1]
    for i in np.unique(legs):
        ws = w0[legs == i]
        ws *= np.sign(ws @ ws[0])[:, None]
        assert np.abs(ws - ws[0]).max() < 1e-9
