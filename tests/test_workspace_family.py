"""Workspace maps of the family's presets: the Gough-Stewart platform's
constant-orientation and orientation workspaces, the Tricept's and 3-PUS's
maps of their three coordinates; against the inverse model and the limits."""

import math
import pathlib

import numpy as np
import pytest

import paradyn
from paradyn.errors import MotionError, PoseError
from paradyn.workspace import default_slices, grid_axes
from test_workspace import within_every_limit

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture(scope="module")
def presets():
    return {name: paradyn.Robot.from_config(EXAMPLES / f"{name}.toml")
            for name in ("gough_stewart", "tricept", "pus3_paper_leg")}


def preset_limits(name):
    config = paradyn.load_config(EXAMPLES / f"{name}.toml")
    return {key: getattr(config.limits, key) for key in paradyn.limits.LIMIT_KEYS}


def test_an_unlimited_box_inside_the_workspace_is_its_volume(presets):
    robot = presets["gough_stewart"]
    x, y, z, yaw, pitch, roll = robot.home
    positions = paradyn.workspace_map(robot, np.linspace(-0.1, 0.1, 5), np.linspace(-0.05, 0.15, 6),
                                      z + np.linspace(-0.1, 0.05, 4), yaw, pitch, roll, statics=False)
    assert positions.reachable.shape == (5, 6, 4, 1, 1, 1) and positions.reachable.all()
    assert positions.volume == pytest.approx(0.2 * 0.2 * 0.15, rel=1e-12) and positions.volume_unit == "m^3"
    assert positions.mapped == (0, 1, 2) and positions.slice_axis == 2 and positions.plane == (0, 1)
    assert positions.slice_name == "height"
    np.testing.assert_allclose(positions.slice_area, 0.2 * 0.2, rtol=1e-12)
    assert positions.slice_range == pytest.approx((z - 0.1, z + 0.05))
    assert positions.touches_edge
    np.testing.assert_array_equal(positions.yaw, [yaw])  # each axis by its coordinate's name
    angles = np.linspace(-0.1, 0.1, 5)
    orientations = paradyn.workspace_map(robot, x, y, z, angles, angles, angles, statics=False)
    assert orientations.reachable.all() and orientations.volume == pytest.approx(0.2**3, rel=1e-12)
    assert orientations.volume_unit == "rad^3" and orientations.slice_axis == 3
    assert orientations.slice_name == "yaw" and orientations.plane == (4, 5)


@pytest.mark.parametrize("name, grid", [
    ("gough_stewart", lambda h: (np.linspace(-0.4, 0.4, 17), np.linspace(-0.4, 0.4, 17), h[2] + np.linspace(-0.3, 0.3, 13),
                                 h[3], h[4], h[5])),
    ("gough_stewart", lambda h: (h[0], h[1], h[2] + 0.05, *[np.radians(np.linspace(-30, 30, 13))] * 3)),
    ("tricept", lambda h: (*[np.radians(np.linspace(-40, 40, 17))] * 2, h[2] + np.linspace(-0.4, 0.4, 17))),
    ("pus3_paper_leg", lambda h: (h[0] + np.linspace(-0.3, 0.6, 16), *[np.radians(np.linspace(-50, 50, 17))] * 2)),
])
def test_reachable_means_within_every_limit_of_the_preset(presets, name, grid):
    robot = presets[name]
    limits = preset_limits(name)
    w = paradyn.workspace_map(robot, *grid(robot.home), **limits)
    within = within_every_limit(w, robot.model.singularity_condition)
    assert np.array_equal(w.reachable, within)
    assert 0 < w.reachable.sum() < w.reachable.size  # the limits bound the map
    # The measures are the inverse model's at the poses.
    index = np.argwhere(w.reachable)[::37]
    q = np.array([[axis[i] for axis, i in zip(w.axes, row)] for row in index])
    res = robot.evaluate(q, np.zeros_like(q), np.zeros_like(q))
    at = tuple(index.T)
    np.testing.assert_allclose(w.stroke[at], res["stroke"], atol=1e-15)
    np.testing.assert_allclose(w.ball_angle[at], res["ball_angle"], atol=1e-15)
    np.testing.assert_allclose(w.jacobian_cond[at], res["jacobian_cond"], rtol=1e-12)
    np.testing.assert_allclose(w.jacobian_det[at], np.linalg.det(res["jacobian"]), rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(w.static_force[at], res["force"], rtol=1e-10, atol=1e-9)


def test_a_slice_keeps_its_own_coordinate(presets):
    robot = presets["tricept"]
    angles = np.radians(np.linspace(-20, 20, 9))
    grid = paradyn.workspace_map(robot, angles, angles, robot.home[2] + np.linspace(-0.2, 0.2, 5), statics=False)
    assert grid.slice_axis == 2 and grid.slice_name == "tube" and grid.volume_unit == "m rad^2"
    one = paradyn.workspace_map(robot, angles, angles, robot.home[2], statics=False, slice_along="tube")
    assert one.slice_axis == 2 and one.plane == (0, 1) and one.volume_unit == "rad^2"
    np.testing.assert_array_equal(one.reachable[:, :, 0], grid.reachable[:, :, 2])


@pytest.mark.parametrize("name, fixed", [("tricept", {}), ("pus3_paper_leg", {}),
                                         ("gough_stewart", {3: 0.0, 4: 0.0, 5: 0.0}),
                                         ("gough_stewart", {0: 0.0, 1: 0.0, 2: 1.05})])
def test_the_default_grid_holds_the_workspace(presets, name, fixed):
    """The scanned default ranges hold every reachable pose of a grid twice
    as wide, and reach no further than two scan steps beyond them."""
    robot = presets[name]
    limits = preset_limits(name)
    axes = grid_axes(robot, fixed, points=(9, 11), **limits)
    size = robot.model.characteristic_length
    mapped = [j for j in range(len(axes)) if j not in fixed]
    assert [len(axes[j]) for j in fixed] == [1] * len(fixed)
    wide = list(axes)
    for j in mapped:
        half = math.pi / 2 if robot.joint_types[j] == "revolute" else 4.0 * size
        wide[j] = robot.home[j] + np.linspace(-half, half, 61)
    w = paradyn.workspace_map(robot, *wide, statics=False, **limits)
    assert w.reachable.any()
    for j in mapped:
        along = w.axes[j][w.reachable.any(axis=tuple(a for a in range(len(axes)) if a != j))]
        assert axes[j][0] <= along[0] and along[-1] <= axes[j][-1], robot.coordinates[j]
        if robot.joint_types[j] == "prismatic":
            step = 2 * 2.0 * size / 20  # the scan's: home +- 2 L_c in 21 values
            assert axes[j][0] >= along[0] - 3 * step - 1e-3 and axes[j][-1] <= along[-1] + 3 * step + 1e-3
    values = default_slices(paradyn.workspace_map(robot, *axes, statics=False, **limits))
    if robot.joint_types[w.slice_axis] == "revolute":  # to the degree
        assert all(abs(math.degrees(v) - round(math.degrees(v))) < 1e-9 for v in values)


def test_bad_grids_name_the_coordinates(presets):
    robot = presets["gough_stewart"]
    with pytest.raises(MotionError, match=r"expected 6 grid axes, one per coordinate \(x, y, z, yaw, pitch, roll\), "
                                          r"got 3"):
        paradyn.workspace_map(robot, 0.0, 0.0, 1.0)
    with pytest.raises(MotionError, match="^pitch: must be strictly increasing"):
        paradyn.workspace_map(robot, 0.0, 0.0, 1.0, 0.0, [0.1, 0.0], 0.0)
    with pytest.raises(MotionError, match="slice_along: expected one of x, y, z, yaw, pitch, roll, got 'alpha1'"):
        paradyn.workspace_map(robot, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, slice_along="alpha1")
    with pytest.raises(MotionError, match=f"at most {paradyn.workspace.MAX_POSES}"):
        paradyn.workspace_map(robot, *[np.linspace(0, 1, 200)] * 3, 0.0, 0.0, 0.0)
    assert math.isnan(paradyn.workspace_map(robot, *robot.home).volume)


@pytest.mark.parametrize("name, orientation, out_of_reach", [("gough_stewart", False, False),
                                                             ("gough_stewart", True, False),
                                                             ("hexaglide", False, True)])
def test_the_inverse_model_agrees_with_the_map_pose_by_pose(name, orientation, out_of_reach):
    """Robot.evaluate with the map's limits, the independent check: a reachable
    pose evaluates within every limit, strokes within the stroke limits; an
    unreachable one violates a limit, is singular, or cannot be taken."""
    robot = paradyn.Robot.from_config(EXAMPLES / f"{name}.toml")
    h = robot.home
    if orientation:
        angles = np.radians(np.linspace(-35, 35, 15))
        grid = (h[0], h[1], h[2] + 0.05, angles, angles, angles)
    else:
        side = np.linspace(-0.6, 0.6, 15)
        grid = (side, side, h[2] + np.linspace(-0.5, 0.5, 15), h[3], h[4], h[5])
    w = paradyn.workspace_map(robot, *grid, **preset_limits(name))
    assert 0 < w.reachable.sum() < w.reachable.size
    index = np.argwhere(np.ones(w.reachable.shape, dtype=bool))
    q = np.array([[axis[i] for axis, i in zip(w.axes, row)] for row in index])
    taken = w.status.reshape(-1) == 0
    res = robot.evaluate(q[taken], np.zeros_like(q[taken]), np.zeros_like(q[taken]), check=False, limits=w.limits)
    reachable = w.reachable.reshape(-1)[taken]
    singular = np.maximum(res["jacobian_cond"], res["leg_cond"].max(axis=1)) > robot.model.singularity_condition
    refused = res["limit_violated"].astype(bool) | singular
    assert np.array_equal(reachable, ~refused)
    stroke = res["stroke"][reachable]
    assert np.all(stroke >= w.limits.stroke_min) and np.all(stroke <= w.limits.stroke_max)
    assert (~taken).any() == out_of_reach  # a PUS rod cannot reach its slider's line
    for pose in q[~taken][:5]:  # the legs cannot take these at all
        with pytest.raises(PoseError):
            robot.evaluate_one(pose, np.zeros(6), np.zeros(6))


def test_a_map_measures_each_pose_as_that_pose_alone(presets):
    """A map's poses go through the core several at once (packs of poses)
    and split over threads; each pose mapped on its own gives the same
    measures, to round-off, and the same verdict."""
    robot = presets["gough_stewart"]
    h = robot.home
    limits = preset_limits("gough_stewart")
    grid = (np.linspace(-0.4, 0.4, 5), np.linspace(-0.3, 0.3, 3), h[2] + np.linspace(-0.3, 0.3, 7), h[3], h[4], h[5])
    w = paradyn.workspace_map(robot, *grid, threads=2, **limits)
    assert 0 < w.reachable.sum() < w.reachable.size
    for index in np.ndindex(w.reachable.shape):
        alone = paradyn.workspace_map(robot, *(axis[i] for axis, i in zip(w.axes, index)), **limits)
        assert alone.status.item() == w.status[index] and alone.reachable.item() == w.reachable[index]
        for key in ("stroke", "hooke_angle", "ball_angle", "platform_tilt", "leg_cond", "jacobian_det",
                    "jacobian_cond", "static_force", "payload"):
            np.testing.assert_allclose(getattr(alone, key).reshape(-1), np.reshape(getattr(w, key)[index], -1),
                                       rtol=1e-10, atol=1e-12, err_msg=f"{key} at {index}")


LIMIT_MEASURES = {  # the measure each limit bounds, and on which side
    "stroke_min": (lambda w: w.stroke.min(axis=-1), "above"),
    "stroke_max": (lambda w: w.stroke.max(axis=-1), "below"),
    "hooke_angle_max": (lambda w: w.hooke_angle.max(axis=-1), "below"),
    "ball_angle_max": (lambda w: w.ball_angle.max(axis=-1), "below"),
    "platform_tilt_max": (lambda w: w.platform_tilt, "below"),
    "force_max": (lambda w: np.abs(w.static_force).max(axis=-1), "below"),
}


@pytest.mark.parametrize("name", ["gough_stewart", "hexaglide"])
@pytest.mark.parametrize("key", sorted(LIMIT_MEASURES))
def test_each_limit_refuses_exactly_the_poses_beyond_it(name, key):
    """Each limit alone, set at the median of its own measure over a grid
    that varies all six coordinates: it refuses the poses beyond it and no
    other."""
    robot = paradyn.Robot.from_config(EXAMPLES / f"{name}.toml")
    h = robot.home
    grid = [h[j] + np.linspace(-0.15, 0.15, 5) for j in range(3)] + [h[j] + np.linspace(-0.3, 0.3, 5)
                                                                   for j in range(3, 6)]
    free = paradyn.workspace_map(robot, *grid)
    measure, side = LIMIT_MEASURES[key]
    values = measure(free)
    bound = float(np.median(values[free.reachable]))
    limited = paradyn.workspace_map(robot, *grid, **{key: bound})
    within = values >= bound if side == "above" else values <= bound
    assert np.array_equal(limited.reachable, free.reachable & within)
    assert 0 < limited.reachable.sum() < free.reachable.sum()


def test_the_figures_refuse_a_map_of_two_coordinates(tmp_path):
    from paradyn.viz.workspace_plots import save_workspace_plots

    robot = paradyn.Robot()
    grid = paradyn.workspace_map(robot, np.linspace(0.6, 0.9, 4), np.linspace(-0.2, 0.2, 5), 0.0, statics=False)
    with pytest.raises(ValueError, match=r"^the workspace figures draw maps of three coordinates; this one maps 2 "
                                         r"\(z, alpha1\)$"):
        save_workspace_plots(grid, [grid], grid, tmp_path)
    assert not list(tmp_path.iterdir())


def test_the_singularity_measure_s_colours_span_the_values_mapped(presets):
    # The Gough-Stewart's measure varies from 1.1 to 1.3 over its workspace:
    # on a fixed 1-to-10 log scale every slice would be one colour.
    from paradyn.viz.workspace_plots import jacobian_cond_figure
    from paradyn.workspace import slice_maps

    from paradyn.limits import LIMIT_KEYS

    robot = presets["gough_stewart"]
    config = paradyn.load_config(EXAMPLES / "gough_stewart.toml")
    limits = {key: getattr(config.limits, key) for key in LIMIT_KEYS}  # the preset's, as paradyn workspace takes them
    at_home = {j: float(robot.home[j]) for j in (3, 4, 5)}  # the orientation, as paradyn workspace maps it
    grid = paradyn.workspace_map(robot, *grid_axes(robot, at_home, points=(5, 9), **limits), statics=False, **limits)
    slices = slice_maps(robot, grid, default_slices(grid)[:2], points=21, **limits)
    figure = jacobian_cond_figure(slices)[0]  # (figure, axes)
    norm = next(c.norm for ax in figure.axes for c in ax.collections if hasattr(c, "norm"))
    shown = np.concatenate([s.jacobian_cond[s.reachable] for s in slices])
    assert norm.vmin == pytest.approx(shown.min()) and norm.vmax == pytest.approx(shown.max())
    assert type(norm).__name__ == "Normalize"  # less than a decade: linear
