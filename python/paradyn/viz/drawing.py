"""3-D drawings of any member of the family: one pose, or an animation of a run.

Everything drawn is geometry the core computes, read from
:class:`~paradyn.Results` (``base_joint``, ``piston_joint``, ``ball_joint``,
``leg_axis``, ``chain_joint``, ``chain_axis``, ``platform_position``) and
from the Model (``leg_base``, each leg's ``parameters``,
``leg_platform``, ``chain_masses``); :func:`scene` gathers it:

- the base: the polygon through the legs' base points, ordered around their
  centroid; for each PUS leg its rail, a line along its slider axis over the
  strokes of the run;
- each UPS leg: its cylinder, from the Hooke centre ``X1`` along the leg axis
  ``n`` over the cylinder's length, and its piston, from its lower end
  ``X3`` to the ball joint ``X4``;
- each PUS leg: its slider, a marker on the rail at the Hooke centre ``X1``,
  and its rod from ``X1`` to ``X4``;
- the platform: the polygon through the ball joints, ordered around ``G`` in
  the platform's plane;
- the passive chain: links through its joints' reference points to ``G``,
  and, when its first joint is prismatic, that joint's guide fixed in the
  base, dotted (the paper's passive leg D: the guide ``O D1``, link 1 from
  ``D1`` to ``G``). When every body of the chain is massless the chain is
  not drawn: it is then a parametrisation of the platform's pose (a free
  platform's x, y, z, yaw, pitch, roll), not a part of the machine.

Joints are named after their leg as in the paper: ``A1``, ``A3``, ``A4`` for
leg A (``R1-1``, ``R1-4`` for a leg whose name ends in a digit). Legs are
coloured by their actuator force on one diverging scale for the whole run,
or each in its leg's colour (:func:`paradyn.viz.plots.leg_colour`); the
axes' limits hold the whole run, in equal scale::

    from paradyn.viz import drawing
    fig = drawing.robot_figure(robot, results, index=150)
    drawing.save_animation(robot, results, "robot.gif")

Matplotlib is imported only when a drawing is made.
"""

import pathlib
from dataclasses import dataclass

import numpy as np

from ..robot import actuator_unit
from ..io.atomic import atomic_path, atomic_write
from .figures import new_figure, png_bytes
from .plots import leg_colour, plot_force

FORCE_COLORMAP = "RdBu_r"
"""Diverging colormap of the legs' actuator force: red positive, blue negative."""

JOINT_COLOUR = "#111111"
"""Face colour of every joint marker."""

COLOUR_BY = ("force", "actuator")
"""How :func:`draw_robot` colours the legs: by actuator force, or each in its leg's colour."""

ANIMATION_SUFFIXES = (".gif", ".mp4")
"""The files :func:`save_animation` writes (``.mp4`` needs ffmpeg)."""

VIEW = (24.0, -32.0)
"""The default view of the drawings: elevation and azimuth (degrees), as matplotlib's ``view_init``."""

RAIL_MARGIN = 0.1
"""A PUS rail reaches this fraction of its rod's length beyond the strokes of the run, at each end."""

_BASE_COLOUR = "0.55"
_PLATFORM_COLOUR, _PLATFORM_EDGE = "#F0E442", "#B8A200"  # Okabe-Ito yellow: no leg's colour (plots.LEG_COLOURS)
_CYLINDER_WIDTH, _PISTON_WIDTH, _ROD_WIDTH, _RAIL_WIDTH = 7.0, 3.5, 4.0, 3.0
_SLIDER_SIZE = 13
_OUTLINE_COLOUR = "0.3"
_LINK_COLOUR = "0.45"  # lighter than the joints, so that a joint on it stands out
_LABEL_OFFSET = 8.0  # points from a joint's centre to its label


@dataclass(frozen=True)
class LegScene:
    """One leg as drawn, base axes (m).

    Attributes
    ----------
    name, kind : str
        The leg's name and kind (``"UPS"``, ``"PUS"`` or ``"RUS"``).
    segments : tuple of (str, ndarray (2, 3))
        UPS: ``("cylinder", [X1, X1 + cylinder length n])`` and
        ``("piston", [X3, X4])``; PUS: ``("rod", [X1, X4])``; RUS:
        ``("crank", [X0, X1])`` and ``("rod", [X1, X4])``, X0 on the motor
        axis, X1 the crank tip.
    rail : ndarray, shape (2, 3), or None
        PUS: the rail's ends, along the slider axis over the run's strokes.
    slider : ndarray, shape (3,), or None
        PUS: the slider, at the Hooke centre.
    """

    name: str
    kind: str
    segments: tuple
    rail: np.ndarray | None
    slider: np.ndarray | None


@dataclass(frozen=True)
class Scene:
    """Everything :func:`draw_robot` draws at one sample, base axes (m).

    Attributes
    ----------
    joints : dict of str to ndarray, shape (3,)
        Each joint marker by its label: ``X1`` (Hooke centre), ``X3`` (UPS
        piston's lower end), ``X4`` (ball joint) of every leg X, ``G``, and
        the chain's joints (the paper's ``D1``; another member's by their
        coordinates' names) when the chain is drawn.
    base : ndarray, shape (n, 3)
        The base polygon: the legs' base points in order around their centroid.
    legs : tuple of LegScene
    platform : ndarray, shape (n, 3)
        The platform polygon: the ball joints in order around ``G``.
    chain : ndarray, shape (m, 3), or None
        The chain's links, a polyline through its joints' reference points
        to ``G``; None when every chain body is massless.
    guide : ndarray, shape (2, 3), or None
        The first chain joint's fixed guide when it is prismatic (and the
        chain is drawn): from the foot of the base origin on its axis to its
        reference point.
    """

    joints: dict
    base: np.ndarray
    legs: tuple
    platform: np.ndarray
    chain: np.ndarray | None
    guide: np.ndarray | None


def chain_is_drawn(robot):
    """Whether the passive chain is a part to draw: some body of it has a mass."""
    return bool(np.any(np.asarray(robot.model.chain_masses) > 0))


def joint_label(leg, joint):
    """The label of joint `joint` (0: a RUS motor, 1, 3 or 4) of leg `leg`: ``A1``; ``R1-4`` after a digit."""
    return f"{leg}-{joint}" if leg[-1].isdigit() else f"{leg}{joint}"


def scene(robot, results, index):
    """What :func:`draw_robot` draws at sample `index` (see :class:`Scene`).

    Parameters
    ----------
    robot : Robot
        The robot that produced `results`.
    results : Results
        Of :meth:`paradyn.Robot.run`, with a sample axis (the rails span its strokes).
    index : int
        The sample.

    Returns
    -------
    Scene
    """
    model = robot.model
    g = results["platform_position"][index]
    joints = {}
    legs = []
    for i, (name, kind) in enumerate(zip(robot.legs, robot.leg_kinds)):
        joints[joint_label(name, 1)] = results["base_joint"][index, i]
        leg, own_joints = LEG_DRAWINGS[kind].scene(robot, results, index, i)
        legs.append(leg)
        joints.update(own_joints)
        joints[joint_label(name, 4)] = results["ball_joint"][index, i]
    joints["G"] = g
    chain = guide = None
    if chain_is_drawn(robot):
        points = results["chain_joint"][index]
        chain = _distinct([*points, g])
        if robot.joint_types[0] == "prismatic":
            guide = np.array([_foot_of_origin(points[0], results["chain_axis"][index, 0]), points[0]])
        names = ("D1",) if robot.is_paper else robot.coordinates
        for point in _distinct(points):
            if np.linalg.norm(point - g) > 1e-9:
                joints[", ".join(n for n, p in zip(names, points) if np.linalg.norm(p - point) <= 1e-9)] = point
    order = _order_around(np.asarray(model.leg_platform), np.zeros(3))  # around G, platform axes
    base = np.asarray(model.leg_base)
    return Scene(joints, base[_order_around(base, base.mean(axis=0))], tuple(legs),
                 results["ball_joint"][index][order], chain, guide)


def _cylinder_top(robot, results, i, index=slice(None)):
    """The top of UPS leg `i`'s cylinder, X1 + cylinder length n, at sample `index` (default every
    sample: shape (N, 3)) (m)."""
    length = robot.model.leg(i).parameters.cylinder_length
    return results["base_joint"][index, i] + length * results["leg_axis"][index, i]


def _ups_scene(robot, results, index, i):
    """A UPS leg: its cylinder from X1, its piston from X3 to the ball joint; and X3."""
    name, hooke, ball = robot.legs[i], results["base_joint"][index, i], results["ball_joint"][index, i]
    piston = results["piston_joint"][index, i]
    segments = (("cylinder", np.array([hooke, _cylinder_top(robot, results, i, index)])),
                ("piston", np.array([piston, ball])))
    return LegScene(name, "UPS", segments, None, None), {joint_label(name, 3): piston}


def _pus_scene(robot, results, index, i):
    """A PUS leg: its rod from the slider to the ball joint, its rail."""
    name, hooke, ball = robot.legs[i], results["base_joint"][index, i], results["ball_joint"][index, i]
    return LegScene(name, "PUS", (("rod", np.array([hooke, ball])),), _rail(robot, results, i), hooke), {}


def _rus_scene(robot, results, index, i):
    """A RUS leg: its crank from the motor axis (X0) to the crank tip, its rod to the ball joint; and X0."""
    name, hooke, ball = robot.legs[i], results["base_joint"][index, i], results["ball_joint"][index, i]
    motor = results["piston_joint"][index, i]  # the actuated body's reference point: on the motor axis
    segments = (("crank", np.array([motor, hooke])), ("rod", np.array([hooke, ball])))
    return LegScene(name, "RUS", segments, None, None), {joint_label(name, 0): motor}


def _motor(robot, results, i):
    """Leg `i`'s motor axis point over the run (N, 3)."""
    return results["piston_joint"][:, i]


def _foot_of_origin(point, axis):
    """The foot of the base origin on the line through `point` along the unit `axis` (both (..., 3))."""
    return point - np.sum(point * axis, axis=-1, keepdims=True) * axis


def _rail(robot, results, i):
    """Leg `i`'s rail: along its slider axis over the run's strokes, with a margin."""
    model = robot.model
    slider = model.leg(i).parameters
    axis = np.asarray(slider.slider_axis)
    margin = RAIL_MARGIN * slider.rod_length
    stroke = results["stroke"][:, i]
    ends = (stroke.min() - margin, stroke.max() + margin)
    return np.asarray(model.leg_base)[i] + np.outer(ends, axis)


@dataclass(frozen=True)
class _LegDrawing:
    """How a leg kind is drawn: `scene(robot, results, index, i)` gives its
    LegScene and its own joints at a sample; `extent(robot, results, i)` the
    points it reaches over the run, beyond its joints; `force_sign` what a
    positive force does."""

    scene: object
    extent: object
    force_sign: str


LEG_DRAWINGS = {
    "UPS": _LegDrawing(_ups_scene, _cylinder_top, "> 0 pushes"),
    "PUS": _LegDrawing(_pus_scene, _rail, "> 0 along the slider axis"),
    "RUS": _LegDrawing(_rus_scene, _motor, "> 0 turns the crank about its axis"),
}
"""Leg kind -> how it is drawn; one entry per kind of the core (tests/test_layout.py)."""


def _distinct(points):
    """`points` without the repeats of the point before, as an array (m, 3)."""
    kept = [points[0]]
    for point in points[1:]:
        if np.linalg.norm(point - kept[-1]) > 1e-9:
            kept.append(point)
    return np.array(kept)


def _plane(points):
    """Two unit vectors spanning the best-fit plane of `points` about their centroid (``x, y`` if degenerate)."""
    centred = points - points.mean(axis=0)
    if len(points) < 3 or np.linalg.matrix_rank(centred, tol=1e-9) < 2:
        return np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    _, _, vt = np.linalg.svd(centred)
    return vt[0], vt[1]


def _order_around(points, centre):
    """The indices of `points` in order of their angle around `centre`, in their plane."""
    u, v = _plane(points)
    relative = points - centre
    return np.argsort(np.arctan2(relative @ v, relative @ u), kind="stable")


def force_norm(results):
    """The colour scale of the legs: symmetric about 0, up to the run's peak ``|force|`` (N)."""
    from matplotlib.colors import Normalize

    peak = float(np.max(np.abs(results["force"])))
    return Normalize(-peak, peak) if peak > 0 else Normalize(-1.0, 1.0)


def draw_robot(robot, results, index, ax, *, norm=None, labels=True, zoom=1.25, colour_by="force", view=VIEW):
    """Draw the robot at sample `index` on the 3-D axes `ax` (see :func:`scene`).

    Parameters
    ----------
    robot : Robot
        The robot that produced `results`.
    results : Results
        Of :meth:`paradyn.Robot.run`.
    index : int
        The sample to draw.
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        Made with ``computed_zorder=False``, so that joints stay on top.
    norm : matplotlib.colors.Normalize, optional
        Force (N) to colour; :func:`force_norm` of `results` by default.
    labels : bool
        Name the joints (``A1``, ``A4``, ``G``...).
    zoom : float
        Scale of the drawing in its axes (matplotlib's ``set_box_aspect``).
    colour_by : {"force", "actuator"}
        Colour each leg by its actuator force on `norm`'s scale, or in its
        leg's colour (:func:`~paradyn.viz.plots.leg_colour`).
    view : (float, float)
        Elevation and azimuth of the view (degrees).

    Returns
    -------
    Axes3D
        `ax`, its limits set to hold the whole run, in equal scale.
    """
    from matplotlib import colormaps
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    if colour_by not in COLOUR_BY:
        raise ValueError(f"colour_by: expected one of {', '.join(COLOUR_BY)}, got {colour_by!r}")
    norm = norm or force_norm(results)
    colour = colormaps[FORCE_COLORMAP]
    drawn = scene(robot, results, index)

    def segment(a, b, **style):
        ax.plot(*np.transpose([a, b]), solid_capstyle="butt", **style)

    ax.add_collection3d(Poly3DCollection([drawn.base], facecolor=_BASE_COLOUR, alpha=0.18,
                                         edgecolor=_BASE_COLOUR))
    for leg in drawn.legs:
        if leg.rail is not None:
            segment(*leg.rail, color=_BASE_COLOUR, linewidth=_RAIL_WIDTH)
    if drawn.guide is not None:
        segment(*drawn.guide, color=_BASE_COLOUR, linewidth=2.0, linestyle=":")
    if drawn.chain is not None:
        ax.plot(*drawn.chain.T, color=_LINK_COLOUR, linewidth=4.0, solid_capstyle="butt")
    widths = {"cylinder": _CYLINDER_WIDTH, "piston": _PISTON_WIDTH, "rod": _ROD_WIDTH, "crank": _CYLINDER_WIDTH}
    for i, leg in enumerate(drawn.legs):
        rgba = colour(norm(results["force"][index, i])) if colour_by == "force" else leg_colour(i)
        # A dark outline under the leg keeps a leg of near-zero force (white) visible.
        for part, ends in leg.segments:
            segment(*ends, color=_OUTLINE_COLOUR, linewidth=widths[part] + 1.6)
        for part, ends in leg.segments:
            segment(*ends, color=rgba, linewidth=widths[part])
        if leg.slider is not None:
            ax.plot(*leg.slider[:, None], linestyle="", marker="s", markersize=_SLIDER_SIZE, color=rgba,
                    markeredgecolor=_OUTLINE_COLOUR, markeredgewidth=1.2)
    ax.add_collection3d(Poly3DCollection([drawn.platform], facecolor=_PLATFORM_COLOUR, alpha=0.6,
                                         edgecolor=_PLATFORM_EDGE, linewidth=1.6))

    markers = {joint_label(leg.name, joint): style for leg in drawn.legs
               for joint, style in ((1, ("s", 8)), (3, ("D", 5)), (4, ("o", 8)))}
    for name, point in drawn.joints.items():
        marker, size = markers.get(name, ("o", 7))  # G and the chain's joints: circles
        ax.plot(*point[:, None], linestyle="", marker=marker, markersize=size, color=JOINT_COLOUR,
                markeredgecolor="white", markeredgewidth=0.8, zorder=4)  # above the labels
    _set_limits(ax, run_bounds(robot, results), zoom)
    ax.view_init(*view)
    if labels:
        _label_joints(ax, robot, drawn)
    return ax


def run_bounds(robot, results):
    """The box that holds every point drawn over the whole run: (low, high), each shape (3,) (m)."""
    model = robot.model
    points = [np.asarray(model.leg_base), results["ball_joint"].reshape(-1, 3), results["base_joint"].reshape(-1, 3),
              results["piston_joint"].reshape(-1, 3), results["platform_position"]]
    points += [LEG_DRAWINGS[kind].extent(robot, results, i) for i, kind in enumerate(robot.leg_kinds)]
    if chain_is_drawn(robot):
        points.append(results["chain_joint"].reshape(-1, 3))
        if robot.joint_types[0] == "prismatic":
            points.append(_foot_of_origin(results["chain_joint"][:, 0], results["chain_axis"][:, 0]))
    points = np.concatenate(points)
    return points.min(axis=0), points.max(axis=0)


def robot_figure(robot, results, index, *, width=8.0, height=6.0, dpi=120, colour_by="force", view=VIEW):
    """A figure of the robot at sample `index`, with a colour bar of the force.

    Parameters and the drawing as for :func:`draw_robot`; `width` and
    `height` in inches, `dpi` pixels per inch. With ``colour_by="actuator"``
    there is no colour bar.

    Returns
    -------
    matplotlib.figure.Figure
        Not attached to pyplot; its 3-D axes are ``figure.axes[0]``.
    """
    figure = new_figure(width, height)
    figure.set_dpi(dpi)
    ax = figure.add_subplot(projection="3d", computed_zorder=False)
    norm = force_norm(results)
    draw_robot(robot, results, index, ax, norm=norm, colour_by=colour_by, view=view)
    how = "by actuator force" if colour_by == "force" else "each in its own colour"
    ax.set_title(f"The robot at t = {results['t'][index]:.3f} s; legs coloured {how}")
    if colour_by == "force":
        _force_colorbar(figure, ax, norm, robot)
    return figure


def save_drawing(robot, results, index, path, *, title=None, **figure):
    """Write :func:`robot_figure` to `path` (whole or not at all).

    Parameters
    ----------
    robot, results, index
        As for :func:`draw_robot`.
    path : str or os.PathLike
        A ``.png`` file; its folder must exist.
    title : str, optional
        What was run, shown at the top.
    **figure
        `width`, `height`, `dpi`, `colour_by` and `view` of :func:`robot_figure`.

    Returns
    -------
    pathlib.Path
    """
    png = png_bytes(robot_figure(robot, results, index, **figure), title)
    with atomic_write(path, "wb") as file:
        file.write(png)
    return pathlib.Path(path)


def animation_frames(samples, frames):
    """The sample indices of an animation: `frames` of them (at most `samples`), evenly spaced."""
    return np.unique(np.linspace(0, samples - 1, min(frames, samples)).round().astype(int))


def check_animation_path(path):
    """Raise ValueError unless :func:`save_animation` can write `path`: a
    ``.gif``, or a ``.mp4`` with ffmpeg installed."""
    from matplotlib.animation import FFMpegWriter

    suffix = pathlib.Path(path).suffix.lower()
    if suffix not in ANIMATION_SUFFIXES:
        raise ValueError(f"{path}: expected a {' or '.join(ANIMATION_SUFFIXES)} file")
    if suffix == ".mp4" and not FFMpegWriter.isAvailable():
        raise ValueError(f"{path}: writing .mp4 needs ffmpeg, which is not installed; write a .gif")


def save_animation(robot, results, path, *, frames=60, fps=15, dpi=80, title=None, view=VIEW):
    """Write an animation of the run: the robot beside its force plot with a time cursor.

    Parameters
    ----------
    robot, results
        As for :func:`draw_robot`.
    path : str or os.PathLike
        A ``.gif`` (Pillow) or ``.mp4`` file (ffmpeg, H.264); its folder must
        exist. Written whole or not at all.
    frames : int
        Number of frames, samples evenly spaced over the run (fewer if the
        run has fewer samples).
    fps : int
        Frames per second.
    dpi : int
        Pixels per inch of the 9.6 x 4.8 in figure.
    title : str, optional
        What was run, shown at the top.
    view : (float, float)
        Elevation and azimuth of the view (degrees).

    Returns
    -------
    int
        The number of frames written.

    Raises
    ------
    ValueError
        If `path` is neither ``.gif`` nor ``.mp4``, or ffmpeg is missing for ``.mp4``.
    """
    from matplotlib.animation import FFMpegWriter, PillowWriter
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    check_animation_path(path)
    writer = (PillowWriter(fps=fps) if pathlib.Path(path).suffix.lower() == ".gif"
              else FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"]))

    figure = new_figure(9.6, 4.8)  # 768 x 384 px at 80 dpi: even sides, as H.264 needs
    FigureCanvasAgg(figure)
    grid = figure.add_gridspec(1, 2, width_ratios=(1.15, 1.0))
    robot_ax = figure.add_subplot(grid[0], projection="3d", computed_zorder=False)
    force_ax = figure.add_subplot(grid[1])
    norm = force_norm(results)
    plot_force(results, force_ax)
    cursor = force_ax.axvline(results["t"][0], color="0.2", linewidth=1.2)
    _force_colorbar(figure, robot_ax, norm, robot)
    if title:
        figure.suptitle(title, fontsize="small", color="0.3")

    indices = animation_frames(len(results["t"]), frames)
    with atomic_path(path) as temporary:
        with writer.saving(figure, temporary, dpi):
            for k, index in enumerate(indices):
                robot_ax.cla()
                draw_robot(robot, results, index, robot_ax, norm=norm, labels=False, zoom=1.15, view=view)
                robot_ax.set_axis_off()  # no ticks to draw in every frame; the base gives the scale
                robot_ax.set_title(f"The robot at t = {results['t'][index]:.2f} s")
                cursor.set_xdata([results["t"][index]] * 2)
                writer.grab_frame()
                if k == 0:  # the layout of the first frame holds for all: skip its cost
                    figure.set_layout_engine("none")
    return len(indices)


def _force_colorbar(figure, ax, norm, robot):
    from matplotlib.cm import ScalarMappable

    bar = figure.colorbar(ScalarMappable(norm, FORCE_COLORMAP), ax=ax, shrink=0.6, pad=0.08)
    kinds = sorted(set(robot.leg_kinds), key=robot.leg_kinds.index)
    sign = (LEG_DRAWINGS[kinds[0]].force_sign if len(kinds) == 1
            else ", ".join(f"{kind} {LEG_DRAWINGS[kind].force_sign}" for kind in kinds))
    symbol = " $f_{32}$" if robot.is_paper else ""
    bar.set_label(f"actuator force{symbol} ({actuator_unit(robot.actuator_joints, 'force')}), {sign}")


def _label_joints(ax, robot, drawn):
    """Name each joint beside its marker on the picture: a leg's joints away
    from the base's centre, G and the chain's joints to the right (the
    chain's joints closer than a quarter of L_c to one another under one label).

    Call after the view and the limits are set: the labels are placed where
    the joints project."""
    from matplotlib.patheffects import withStroke
    from mpl_toolkits.mplot3d import proj3d

    halo = [withStroke(linewidth=2.5, foreground="white")]  # legible over a leg of the label's colour

    def projected(point):
        x, y, _ = proj3d.proj_transform(*point, ax.get_proj())
        return np.array([x, y])

    centre = drawn.base.mean(axis=0)
    colours = {joint_label(name, joint): leg_colour(i)
               for i, name in enumerate(robot.legs) for joint in (1, 3, 4)}
    sliders = {joint_label(leg.name, 1) for leg in drawn.legs if leg.slider is not None}
    right = np.array([1.0, 0.0])
    labels = []  # (text, point, colour, offset in points, direction on the picture)
    chain = []  # [text, point] of the chain's joints
    for name, point in drawn.joints.items():
        if name in colours:
            away = projected(point) - projected([centre[0], centre[1], point[2]])
            away = ax.transData.transform(away) - ax.transData.transform((0.0, 0.0))  # on the picture
            direction = away / np.linalg.norm(away) if np.linalg.norm(away) > 1e-9 else right
            offset = _LABEL_OFFSET + (_SLIDER_SIZE / 2 if name in sliders else 0.0)
            labels.append((name, point, colours[name], offset, direction))
        elif name == "G":
            labels.append((name, point, JOINT_COLOUR, _LABEL_OFFSET, right))
        else:
            near = [label for label in chain
                    if np.linalg.norm(label[1] - point) < robot.model.characteristic_length / 4]
            if near:
                near[0][0] += f", {name}"
            else:
                chain.append([name, point])
    labels += [(text, point, JOINT_COLOUR, _LABEL_OFFSET, right) for text, point in chain]
    for text, point, colour, offset, direction in labels:
        ax.annotate(text, projected(point), xytext=tuple(offset * direction), textcoords="offset points",
                    color=colour, fontsize=8, fontweight="bold", path_effects=halo,
                    ha="center" if abs(direction[0]) < 0.5 else ("left" if direction[0] > 0 else "right"),
                    va="center" if abs(direction[1]) < 0.5 else ("bottom" if direction[1] > 0 else "top"))


def _set_limits(ax, bounds, zoom):
    """Limits that hold the whole run (`bounds`, with a margin), in equal scale, so that every frame shares them."""
    low, high = bounds
    size = float(np.max(high - low))
    span = np.maximum(high - low, 0.05 * size)
    middle = (low + high) / 2
    low, high = middle - span / 2 - 0.08 * size, middle + span / 2 + 0.08 * size
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    ax.set_box_aspect(tuple(high - low), zoom=zoom)
    ax.set_xlabel("$x_0$ (m)")
    ax.set_ylabel("$y_0$ (m)")
    ax.set_zlabel("$z_0$ (m)")
