"""A subset of the outputs: the same values as the full batch, and no others."""

import numpy as np
import pytest
from conftest import random_motion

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
