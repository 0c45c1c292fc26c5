"""Tests of paradyn.forward, paradyn.assembly and paradyn.workspace: forward
kinematics, assembly modes, forward rates and workspace maps, against the
inverse model."""

import math

import numpy as np
import pytest

import paradyn
from paradyn import _core
from paradyn.errors import ConfigError, MotionError, PoseError
from paradyn.limits import default_limits, resolve_limits
from paradyn.workspace import default_slices, grid_axes, line_at_home, slice_maps

from conftest import random_parameters


def wrapped_error(a, b):
    """Largest difference of poses, angles modulo 2 pi."""
    d = np.asarray(a) - np.asarray(b)
    d[..., 1:] = (d[..., 1:] + np.pi) % (2 * np.pi) - np.pi
    return float(np.max(np.abs(d)))


def measured(robot, q):
    """The workspace measures of poses q (N, 3), singular ones included."""
    return _core.measure_poses_batch(robot.model, np.ascontiguousarray(np.atleast_2d(q), dtype=float),
                                     _core.Limits(), False)


def strokes_of(robot, q):
    return measured(robot, q)["stroke"]


def random_poses(rng, robot, n):
    return np.column_stack([robot.home_height + rng.uniform(-0.1, 0.2, n), rng.uniform(-0.3, 0.3, (n, 2))])


def singular_pose(robot):
    """Home height, tilted about x until det J changes sign (0.5 .. 0.7 rad), bisected."""
    def det(alpha1):
        return measured(robot, [robot.home_height, alpha1, 0.0])["jacobian_det"][0]

    lo, hi = 0.5, 0.7
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if det(mid) * det(lo) > 0 else (lo, mid)
    return np.array([robot.home_height, lo, 0.0])


# --- forward kinematics -------------------------------------------------------

def test_inverse_then_forward_returns_the_pose_on_random_robots(rng):
    for _ in range(20):
        robot = paradyn.Robot(**random_parameters(rng))
        q = random_poses(rng, robot, 200)
        solution = paradyn.forward_kinematics(robot, strokes_of(robot, q))
        assert solution.q.shape == (200, 3)
        assert wrapped_error(solution.q, q) <= 1e-12
        assert np.all(solution.residual <= 1e-13)
        assert solution.iterations.max() <= 8


def test_one_stroke_vector_gives_one_pose(paper_robot):
    q = np.array([0.8, 0.1, -0.05])
    solution = paradyn.forward_kinematics(paper_robot, strokes_of(paper_robot, q)[0])
    assert solution.q.shape == (3,)
    assert np.ndim(solution.iterations) == 0
    assert wrapped_error(solution.q, q) <= 1e-12


def test_continuation_follows_a_trajectory_in_few_steps(paper_robot):
    motion = paradyn.cosine_motion(np.linspace(0.0, 3.0, 301), home_height=paper_robot.home_height)
    strokes = paper_robot.run(motion)["stroke"]
    solution = paradyn.forward_kinematics(paper_robot, strokes, motion.q[0], continuation=True)
    assert wrapped_error(solution.q, motion.q) <= 1e-12
    assert solution.iterations.max() <= 3


def test_threads_do_not_change_the_results(rng, paper_robot):
    strokes = strokes_of(paper_robot, random_poses(rng, paper_robot, 2000))
    one = paradyn.forward_kinematics(paper_robot, strokes, threads=1)
    many = paradyn.forward_kinematics(paper_robot, strokes, threads=4)
    assert np.array_equal(one.q, many.q)


def test_forward_kinematics_failures_are_one_line_pose_errors(paper_robot):
    with pytest.raises(PoseError, match=r"sample 1: strokes \(5, 0, 0\) m: forward kinematics did not converge"):
        paradyn.forward_kinematics(paper_robot, [[0, 0, 0], [5, 0, 0]])
    with pytest.raises(PoseError, match=r"^strokes \(nan, 0, 0\) m: stroke_A = nan m is not a finite number$"):
        paradyn.forward_kinematics(paper_robot, [np.nan, 0, 0])
    with pytest.raises(PoseError, match=r"stroke_B = -1\.5 m shortens the leg to 0 m, its closed_length 1\.5 m plus "
                                        r"the stroke$"):
        paradyn.forward_kinematics(paper_robot, [0, -1.5, 0])
    with pytest.raises(PoseError, match=r"stroke_C = -1\.6 m shortens the leg to -0\.1 m"):
        paradyn.assembly_modes(paper_robot, [0, 0, -1.6])
    with pytest.raises(MotionError, match="strokes: expected shape"):
        paradyn.forward_kinematics(paper_robot, [0, 0])
    with pytest.raises(MotionError, match="real numbers"):
        paradyn.forward_kinematics(paper_robot, ["a", "b", "c"])
    with pytest.raises(MotionError, match="q0: expected 1 or 2 poses"):
        paradyn.forward_kinematics(paper_robot, np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="max_iterations"):
        paradyn.forward_kinematics(paper_robot, [0, 0, 0], max_iterations=-1)


# --- assembly modes -----------------------------------------------------------

def test_assembly_modes_hold_the_original_pose_nearest_home_first(rng):
    for trial in range(20):
        robot = paradyn.Robot(**random_parameters(rng)) if trial else paradyn.Robot()
        q = random_poses(rng, robot, 1)[0]
        modes = paradyn.assembly_modes(robot, strokes_of(robot, q)[0])
        assert modes.complete and modes.exhausted and modes.undecided == 0
        assert modes.certified.all()
        assert np.all(modes.residual <= 1e-13)
        distances = [wrapped_error(m, q) for m in modes.q]
        assert min(distances) <= 1e-12
        # Mirror images in the base plane come in pairs.
        for m in modes.q:
            assert min(wrapped_error(other, -m) for other in modes.q) <= 1e-11
        # Nearest the home pose first: near home, that is the original pose.
        assert distances[0] <= 1e-12


def test_a_dense_scan_of_newton_starts_finds_no_mode_missed(paper_robot):
    q = np.array([0.9, 0.15, -0.1])
    strokes = strokes_of(paper_robot, q)
    modes = paradyn.assembly_modes(paper_robot, strokes[0])
    reach = paper_robot.model.paper.platform_radius + 1.5 + strokes.min()
    grid = np.stack(np.meshgrid(np.linspace(-reach, reach, 16), np.linspace(-np.pi, np.pi, 30, endpoint=False),
                                np.linspace(-np.pi, np.pi, 30, endpoint=False), indexing="ij"), -1).reshape(-1, 3)
    out = _core.forward_kinematics_batch(paper_robot.model, np.repeat(strokes, len(grid), axis=0), grid,
                                         False, 1e-13, 60, 0)
    found = out["q"][out["status"] == 0]
    assert len(found) > len(grid) / 4
    for pose in found:
        assert min(wrapped_error(pose, m) for m in modes.q) <= 1e-9, pose
    for m in modes.q:  # and every listed mode has a basin the scan falls into
        assert min(wrapped_error(pose, m) for pose in found) <= 1e-9


def test_reachable_flags_follow_the_joint_limits(paper_robot):
    modes = paradyn.assembly_modes(paper_robot, [0.05, 0.0, -0.02])
    assert modes.reachable.all()  # no limit given: none checked
    modes = paradyn.assembly_modes(paper_robot, [0.05, 0.0, -0.02], ball_angle_max=math.pi / 2)
    assert modes.reachable[0] and modes.q[0, 0] > 0
    below = modes.q[:, 0] < 0  # legs pointing down to the platform: ball angles above 90 deg
    assert not modes.reachable[below].any() and below.any()
    tight = paradyn.assembly_modes(paper_robot, [0.05, 0.0, -0.02], hooke_angle_max=0.01)
    assert not tight.reachable.any()
    assert np.array_equal(tight.q, modes.q)


def test_unreachable_and_invalid_strokes(paper_robot):
    none = paradyn.assembly_modes(paper_robot, [5.0, 0.0, 0.0])
    assert none.q.shape == (0, 3) and none.complete
    with pytest.raises(PoseError, match="is not a finite number"):
        paradyn.assembly_modes(paper_robot, [np.nan, 0.0, 0.0])
    with pytest.raises(MotionError, match=r"expected shape \(3,\)"):
        paradyn.assembly_modes(paper_robot, np.zeros((2, 3)))


def test_singular_strokes_give_an_uncertified_mode(paper_robot):
    q = singular_pose(paper_robot)
    modes = paradyn.assembly_modes(paper_robot, strokes_of(paper_robot, q)[0])
    assert modes.exhausted and not modes.complete and modes.undecided > 0
    k = int(np.argmin([wrapped_error(m, q) for m in modes.q]))
    assert wrapped_error(modes.q[k], q) <= 1e-5
    assert not modes.certified[k]


# --- forward rates ------------------------------------------------------------

def test_forward_rates_invert_the_inverse_model(rng):
    for _ in range(10):
        robot = paradyn.Robot(**random_parameters(rng))
        q = random_poses(rng, robot, 100)
        qd, qdd = rng.uniform(-1, 1, (100, 3)), rng.uniform(-2, 2, (100, 3))
        res = robot.evaluate(q, qd, qdd)
        fqd, fqdd = paradyn.forward_rates(robot, q, res["stroke_rate"], res["stroke_accel"])
        assert np.max(np.abs(fqd - qd)) <= 1e-12
        assert np.max(np.abs(fqdd - qdd)) <= 1e-11


def test_forward_rates_against_finite_differences_of_forward_kinematics(paper_robot):
    q0 = np.array([0.85, 0.1, 0.2])
    lam0 = strokes_of(paper_robot, q0)[0]
    rate, accel, h = np.array([0.1, -0.2, 0.05]), np.array([0.3, 0.1, -0.4]), 1e-5

    def pose(t):
        return paradyn.forward_kinematics(paper_robot, lam0 + rate * t + accel * t * t / 2, q0).q

    def platform_rate(t):
        return paradyn.forward_rates(paper_robot, pose(t), rate + accel * t)[0]

    qd, qdd = paradyn.forward_rates(paper_robot, pose(0.0), rate, accel)
    np.testing.assert_allclose(qd, (pose(h) - pose(-h)) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(qdd, (platform_rate(h) - platform_rate(-h)) / (2 * h), atol=1e-6)
    # Zero stroke accelerations still accelerate the platform (velocity products).
    assert np.abs(paradyn.forward_rates(paper_robot, pose(0.0), rate)[1]).max() > 1e-3


def test_forward_rates_at_a_singular_pose_are_a_pose_error(paper_robot):
    with pytest.raises(PoseError, match="Jacobian singular"):
        paradyn.forward_rates(paper_robot, singular_pose(paper_robot), [0.1, 0.0, 0.0])


# --- workspace maps -----------------------------------------------------------

# Strokes within +-50 % of l3 + l5, Hooke angles up to 45 deg, ball angles up
# to 90 deg, 1000 N: a design's limits, set explicitly (none is set unless given).
DESIGN_LIMITS = {"stroke_min": -0.75, "stroke_max": 0.75, "hooke_angle_max": math.pi / 4,
                 "ball_angle_max": math.pi / 2, "force_max": 1000.0}


@pytest.fixture(scope="module")
def paper_map():
    robot = paradyn.Robot()
    alpha = np.radians(np.linspace(-90, 90, 37))
    return robot, paradyn.workspace_map(robot, np.linspace(0.0, 2.05, 42), alpha, alpha, **DESIGN_LIMITS)


def test_no_limit_is_checked_unless_given(paper_robot):
    assert default_limits(paper_robot) == dict.fromkeys(("stroke_min", "stroke_max", "force_max", "hooke_angle_max",
                                                          "ball_angle_max", "platform_tilt_max"))
    limits = resolve_limits(paper_robot, stroke_max=0.5, ball_angle_max=None)
    assert limits.stroke_max == 0.5 and limits.ball_angle_max is None and limits.stroke_min is None


@pytest.mark.parametrize("given, message", [
    ({"hooke_angle_max": -1.0}, r"limits.hooke_angle_max must be positive \(got -1\)"),
    ({"stroke_min": 0.5, "stroke_max": 0.2}, r"limits.stroke_min must be below limits.stroke_max \(0.5 >= 0.2\)"),
    ({"force_max": "big"}, "limits.force_max: expected a number"),
    ({"ball_angle_max": math.nan}, "limits.ball_angle_max: expected a number"),
    ({"stroke_mx": 0.1}, "limits.stroke_mx: unknown limit"),
])
def test_bad_limits_name_their_key(paper_robot, given, message):
    with pytest.raises(ConfigError, match=message):
        resolve_limits(paper_robot, **given)


def test_map_shapes_and_home(paper_map):
    robot, w = paper_map
    assert w.reachable.shape == (42, 37, 37)
    assert w.stroke.shape == w.hooke_angle.shape == (42, 37, 37, 3)
    home = paradyn.workspace_map(robot, robot.home_height, 0.0, 0.0)
    assert home.reachable[0, 0, 0]
    # The singularity measure: J's revolute columns times l4, sqrt(sum s^2 sum s^-2) / 3.
    at_home = robot.evaluate_one(robot.home, np.zeros(3), np.zeros(3)).jacobian
    sigma = np.linalg.svd(at_home @ np.diag([1.0, 1 / 0.75 * math.sqrt(3), 1 / 0.75 * math.sqrt(3)]),
                          compute_uv=False)
    assert home.jacobian_cond[0, 0, 0] == pytest.approx(math.sqrt((sigma**2).sum() * (sigma**-2).sum()) / 3,
                                                        rel=1e-12)
    assert not w.touches_edge


def within_every_limit(w, singularity_condition):
    """The poses of the map `w` whose measures hold every limit it checked,
    the singularity measures of J and of every leg included."""
    def bound(key, unset):
        value = getattr(w.limits, key)
        return unset if value is None else value

    with np.errstate(invalid="ignore"):  # NaN where the pose cannot be evaluated
        return ((w.status == 0) & np.all(w.stroke >= bound("stroke_min", -math.inf), axis=-1)
                & np.all(w.stroke <= bound("stroke_max", math.inf), axis=-1)
                & np.all(w.hooke_angle <= bound("hooke_angle_max", math.inf), axis=-1)
                & np.all(w.ball_angle <= bound("ball_angle_max", math.inf), axis=-1)
                & (w.platform_tilt <= bound("platform_tilt_max", math.inf))
                & np.all(np.abs(w.static_force) <= bound("force_max", math.inf), axis=-1)
                & (w.jacobian_cond <= singularity_condition)
                & np.all(w.leg_cond <= singularity_condition, axis=-1))


def test_reachable_means_within_every_limit(paper_map):
    _, w = paper_map
    within = within_every_limit(w, paradyn.Robot().model.singularity_condition)
    assert np.array_equal(w.reachable, within)
    assert (within != (within & np.all(np.abs(w.static_force) <= 200.0, axis=-1))).any()  # the force bound matters


def test_measures_agree_with_the_inverse_model(paper_map):
    robot, w = paper_map
    k = np.argwhere(w.reachable)[::50]
    q = np.column_stack([w.z[k[:, 0]], w.alpha1[k[:, 1]], w.alpha2[k[:, 2]]])
    res = robot.evaluate(q, np.zeros_like(q), np.zeros_like(q))
    at = tuple(k.T)
    np.testing.assert_allclose(w.stroke[at], res["stroke"], atol=1e-15)
    np.testing.assert_allclose(w.hooke_angle[at], res["hooke_angle"], atol=1e-15)
    np.testing.assert_allclose(w.ball_angle[at], res["ball_angle"], atol=1e-15)
    np.testing.assert_allclose(w.jacobian_cond[at], res["jacobian_cond"], rtol=1e-12)
    np.testing.assert_allclose(w.jacobian_det[at], np.linalg.det(res["jacobian"]), rtol=1e-10, atol=1e-15)


def test_payload_is_the_load_that_takes_one_actuator_to_force_max(paper_map):
    robot, w = paper_map
    k = np.argwhere(w.reachable & (w.payload > 1.0))[::400]
    for i, j, l in k:
        q = [w.z[i], w.alpha1[j], w.alpha2[l]]
        load = w.payload[i, j, l] / 9.81  # kg at G
        heavier = paradyn.Robot(platform_mass=5.0 + load)
        force = heavier.evaluate_one(q, [0, 0, 0], [0, 0, 0]).force
        assert np.max(np.abs(force)) == pytest.approx(1000.0, rel=1e-9)


def test_volume_of_an_unlimited_map_is_the_grid_box(paper_robot):
    w = paradyn.workspace_map(paper_robot, np.linspace(0.3, 1.2, 10), np.linspace(-0.4, 0.4, 9),
                              np.linspace(-0.2, 0.5, 8), statics=False)
    assert w.reachable.all() and w.touches_edge
    assert w.volume == pytest.approx(0.9 * 0.8 * 0.7, rel=1e-12)
    assert np.isnan(w.payload).all()


def test_volume_converges_with_the_grid(paper_robot):
    def volume(n):
        alpha = np.radians(np.linspace(-90, 90, 2 * n + 1))
        limits = {key: value for key, value in DESIGN_LIMITS.items() if key != "force_max"}
        return paradyn.workspace_map(paper_robot, np.linspace(0.0, 2.05, n + 1), alpha, alpha,
                                     statics=False, **limits).volume
    coarse, fine = volume(30), volume(60)
    assert fine == pytest.approx(coarse, rel=0.03)
    assert fine == pytest.approx(1.55, rel=0.03)  # m rad^2, the paper's robot with DESIGN_LIMITS


def test_boundary_is_the_reachable_set_s_edge(paper_map):
    _, w = paper_map
    r = np.pad(w.reachable, 1)
    interior = np.ones_like(w.reachable)
    for axis in range(3):
        for step in (-1, 1):
            interior &= np.roll(r, step, axis)[1:-1, 1:-1, 1:-1]
    assert np.array_equal(w.boundary, w.reachable & ~interior)
    assert w.boundary.sum() < w.reachable.sum()


def test_singular_loci_are_marked(paper_robot):
    alpha1 = np.linspace(0.5, 0.8, 31)
    w = paradyn.workspace_map(paper_robot, paper_robot.home_height, alpha1, 0.0, statics=False)
    marked = alpha1[w.jacobian_singular[0, :, 0]]
    assert marked.size == 1 and abs(marked[0] - singular_pose(paper_robot)[1]) <= 0.01
    # The Hooke singularity: a level platform with its ball joints in the base
    # plane (z = 0, exactly singular: marked). Its measure grows as 1 / sin psi
    # towards it, above the threshold only within 1e-8 of it.
    low = paradyn.workspace_map(paper_robot, np.linspace(-0.2, 0.2, 41), 0.0, 0.0, statics=False)
    marked = low.z[low.hooke_singular[:, 0, 0]]
    assert marked.tolist() == [0.0]
    assert low.status[20, 0, 0] == _core.STATUS_SINGULAR_HOOKE_JOINT
    near = low.leg_cond[21, 0, 0]  # z = 0.01 m: sin psi about 0.01 / 1.5
    assert np.all(near > 50) and np.all(near < paper_robot.model.singularity_condition)
    assert np.all(low.leg_cond[21, 0, 0] > low.leg_cond[30, 0, 0])


def test_map_summaries(paper_map):
    robot, w = paper_map
    low, high = w.slice_range
    assert 0.0 < low < robot.home_height < high < 2.05
    assert w.slice_area.shape == (42,) and w.slice_area.max() > 1.0
    assert 5.0 < w.largest_jacobian_cond < 1e4
    # J's measure alone: at the bottom, the legs almost flat, theirs is the larger.
    alpha = np.radians(np.linspace(-90, 90, 37))
    low = paradyn.workspace_map(robot, np.linspace(0.05, 0.06, 3), alpha, alpha, **DESIGN_LIMITS)
    q = np.stack([axis.ravel() for axis in np.meshgrid(*low.axes, indexing="ij")], axis=-1)[low.reachable.ravel()]
    res = robot.evaluate(q, np.zeros_like(q), np.zeros_like(q))
    assert low.largest_jacobian_cond == pytest.approx(res["jacobian_cond"].max(), rel=1e-12)
    assert low.largest_jacobian_cond < 2.0 < 10.0 < res["leg_cond"].max()
    assert w.payload_capacity >= 0.0


def test_bad_grids(paper_robot):
    with pytest.raises(MotionError, match="alpha1: must be strictly increasing"):
        paradyn.workspace_map(paper_robot, [0.7], [0.1, 0.0], [0.0])
    with pytest.raises(MotionError, match=r"^z\[0\]: not finite \(nan\)$"):
        paradyn.workspace_map(paper_robot, [np.nan], [0.0], [0.0])
    with pytest.raises(MotionError, match="at most"):
        paradyn.workspace_map(paper_robot, np.linspace(0, 1, 1000), np.linspace(0, 1, 100), np.linspace(0, 1, 100))


# --- the default grid of ``paradyn workspace`` --------------------------------

def test_the_paper_robot_s_default_grid_reaches_the_highest_pose(paper_robot):
    """z from 0 to the highest the legs reach within stroke_max: above it the
    inverse model finds no orientation within the stroke limit; alpha1,
    alpha2 symmetric about home."""
    z, alpha1, alpha2 = grid_axes(paper_robot, points=(11, 13), half_angle=math.radians(60), stroke_max=0.75)
    assert len(z) == 11 and z[0] == 0.0 and len(alpha1) == len(alpha2) == 13
    np.testing.assert_allclose(alpha1, -alpha1[::-1], rtol=0, atol=1e-15)
    assert alpha1[-1] == math.radians(60) and np.array_equal(alpha1, alpha2)
    alpha = np.radians(np.linspace(-90, 90, 61))
    level = paradyn.workspace_map(paper_robot, np.linspace(1.0, z[-1], 200), 0.0, 0.0, statics=False,
                                  stroke_max=0.75)
    assert level.reachable.any()  # the bound is above the level platform's reach, not far above it
    assert level.slice_range[1] > 0.85 * z[-1]
    above = paradyn.workspace_map(paper_robot, z[-1] + np.array([1e-9, 0.01, 0.1]), alpha, alpha, statics=False,
                                  stroke_max=0.75)
    assert not above.reachable.any() and (above.status == 0).any()
    assert grid_axes(paper_robot, points=(3, 3))[0][-1] > z[-1]  # no stroke_max: up to the closed length


def test_given_ranges_and_fixed_coordinates_of_a_grid(paper_robot):
    z, alpha1, alpha2 = grid_axes(paper_robot, {2: 0.1}, {0: (0.5, 1.5)}, points=(5, 7))
    np.testing.assert_array_equal(z, np.linspace(0.5, 1.5, 5))
    np.testing.assert_array_equal(alpha2, [0.1])
    assert alpha1[0] == -alpha1[-1] == -math.pi / 2 and len(alpha1) == 7
    with pytest.raises(MotionError, match="^fixed: every coordinate"):
        grid_axes(paper_robot, {0: 1.0, 1: 0.0, 2: 0.0})
    with pytest.raises(MotionError, match="^ranges: alpha2 is fixed, not mapped$"):
        grid_axes(paper_robot, {2: 0.0}, {2: (-0.1, 0.1)})
    with pytest.raises(ConfigError, match="limits.stroke_mx: unknown limit"):
        grid_axes(paper_robot, stroke_mx=0.5)


def test_slices_and_the_line_at_home_of_a_map(paper_robot):
    """A slice with the grid's own plane values is the grid's slice, computed
    again (to round-off); default slices lie inside the reachable range, to
    the centimetre."""
    axes = grid_axes(paper_robot, points=(9, 11), **DESIGN_LIMITS)
    grid = paradyn.workspace_map(paper_robot, *axes, **DESIGN_LIMITS)
    values = default_slices(grid)
    low, high = grid.slice_range
    assert len(values) == 4 and low < values[0] < values[1] < values[2] < values[3] < high
    assert all(abs(100 * v - round(100 * v)) < 1e-9 for v in values)
    slices = slice_maps(paper_robot, grid, [axes[0][3], axes[0][5]], points=11, **DESIGN_LIMITS)
    for one, i in zip(slices, (3, 5)):
        assert one.reachable.shape == (1, 11, 11) and one.slice_axis == 0 and one.plane == (1, 2)
        np.testing.assert_array_equal(one.reachable[0], grid.reachable[i])
        # A pose measured in a pack of poses and alone agree to round-off (PoseBatch).
        np.testing.assert_allclose(one.payload[0], grid.payload[i], rtol=1e-12)
    line = line_at_home(paper_robot, grid, **DESIGN_LIMITS)
    assert line.reachable.shape == (20 * 9, 1, 1) and line.axes[1].tolist() == line.axes[2].tolist() == [0.0]
    assert line.axes[0][0] == axes[0][0] and line.axes[0][-1] == axes[0][-1] and np.isnan(line.payload).all()
    nothing = paradyn.workspace_map(paper_robot, np.linspace(0.0, 0.001, 5), 0.5, [0.5, 0.6], stroke_max=-0.7)
    assert not nothing.reachable.any() and default_slices(nothing)[0] == 0.0  # in the grid's range
