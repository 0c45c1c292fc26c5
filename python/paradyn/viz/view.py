"""A live 3-D view of a robot in the browser (``paradyn view``), served by
viser.

viser because it is a viewer of the field built for exactly this: a
Python process serves a three.js scene and GUI widgets (sliders, buttons,
text) to any browser, its client bundled in the wheel (no network, no
build step), and each widget calls back into Python, where paradyn's
model answers at once. meshcat, the other, serves a scene but has no
widgets of its own: the pose sliders and the numbers beside them would
have to be written in JavaScript.

The scene is :func:`paradyn.viz.drawing.scene`'s, the robot ``draw``
draws: the base and platform polygons, each leg's bodies as cylinders
coloured by its actuator force on ``draw``'s scale (blue pulls, red
pushes), the joints, the sliders' rails, the massive chain. The GUI plays,
pauses and scrubs the motion (its forces the dynamics'), and has a slider
per coordinate that moves the robot to any pose and holds it still there
(the forces of statics); beside them the strokes, the forces, the
singularity measure and every limit of the config broken there.
"""

from __future__ import annotations

import contextlib
import io
import threading
import time

import numpy as np

from ..errors import ParadynError
from ..limits import Limits, broken_limits
from ..robot import actuator_unit
from .drawing import FORCE_COLORMAP, force_norm, scene

FRAME_RATE = 30.0
"""Frames per second while the motion plays."""

_BASE_COLOUR = (140, 140, 140)
_PLATFORM_COLOUR = (180, 180, 190)
_JOINT_COLOUR = (30, 30, 30)


def viser():
    """The viser module, or a ParadynError saying how to install it."""
    try:
        import viser as module
    except ImportError:
        raise ParadynError('the view needs viser: pip install "paradyn[view]"') from None
    return module


def _turn_z_to(direction):
    """wxyz of the rotation taking z onto the unit `direction`."""
    z = np.array([0.0, 0.0, 1.0])
    half = z + direction
    norm = np.linalg.norm(half)
    if norm < 1e-12:  # opposite to z: half a turn about x
        return np.array([0.0, 1.0, 0.0, 0.0])
    half /= norm
    return np.array([z @ half, *np.cross(z, half)])


class RobotView:
    """A robot and its motion served to the browser (module docstring).

    Parameters
    ----------
    robot : Robot
    motion : Motion
        What play and the time slider show.
    limits : Limits, optional
        The joint limits to report broken (default none).
    title : str, optional
        Shown at the top of the panel.
    host, port
        Where to serve; port 0: any free one.

    Attributes
    ----------
    server : viser.ViserServer
    url : str
    """

    def __init__(self, robot, motion, *, limits=None, title=None, host="127.0.0.1", port=8080):
        from matplotlib import colormaps

        self.robot, self.motion, self.limits = robot, motion, limits or Limits()
        self.run = robot.run(motion)
        self._colours = colormaps[FORCE_COLORMAP]
        self._norm = force_norm(self.run)
        with contextlib.redirect_stdout(io.StringIO()):  # viser prints a banner of its own
            self.server = viser().ViserServer(host=host, port=port, verbose=False)
        self.url = f"http://{host}:{self.server.get_port()}"
        self.server.scene.set_up_direction("+z")
        size = robot.model.characteristic_length
        self._radius = 0.03 * size
        points = np.vstack([robot.model.leg_base, self.run["platform_position"]])
        middle = (points.min(axis=0) + points.max(axis=0)) / 2
        extent = float(np.max(np.linalg.norm(points - middle, axis=1))) + size
        self.server.initial_camera.look_at = middle
        self.server.initial_camera.position = middle + np.array([1.2, -1.8, 0.9]) * extent
        self.server.scene.add_grid("/floor", width=3 * extent, height=3 * extent, cell_size=size / 2)
        self._nodes = {}
        self._lock = threading.RLock()  # a pose's drawing and the player's frames, one at a time
        self._syncing = False
        self._playing = threading.Event()
        self._stop = threading.Event()
        self._build_gui(title)
        self.show_time(float(motion.t[0]))
        self._player = threading.Thread(target=self._play, daemon=True)
        self._player.start()

    # --- the GUI ------------------------------------------------------------------------------

    def _build_gui(self, title):
        gui, t = self.server.gui, self.motion.t
        if title:
            gui.add_markdown(f"**{title}**")
        with gui.add_folder("Motion"):
            self._play_button = gui.add_button("Play")
            step = float(np.min(np.diff(t))) if len(t) > 1 else 1.0
            self._time = gui.add_slider("t (s)", min=float(t[0]), max=float(t[-1]) if len(t) > 1 else float(t[0]) + 1,
                                        step=step, initial_value=float(t[0]))
        self._play_button.on_click(lambda _: self._toggle())
        self._time.on_update(lambda _: self._synced() or self.show_time(self._time.value))
        low, high = self._pose_ranges()
        self._pose = []
        with gui.add_folder("Pose, held still"):
            for j, name in enumerate(self.robot.coordinates):
                unit = "rad" if self.robot.joint_types[j] == "revolute" else "m"
                span = float(high[j] - low[j])
                slider = gui.add_slider(f"{name} ({unit})", min=float(low[j]), max=float(high[j]),
                                        step=span / 1000.0, initial_value=float(self.motion.q[0, j]))
                slider.on_update(lambda _: self._synced() or self.set_pose([s.value for s in self._pose]))
                self._pose.append(slider)
        self._state = gui.add_markdown("")

    def _pose_ranges(self):
        """Each coordinate's slider range: the motion's, widened by half the robot's size or 0.5 rad,
        out to the centimetre or the hundredth of a radian."""
        revolute = np.array(self.robot.joint_types) == "revolute"
        margin = np.where(revolute, 0.5, 0.5 * self.robot.model.characteristic_length)
        return (np.floor((self.motion.q.min(axis=0) - margin) * 100) / 100,
                np.ceil((self.motion.q.max(axis=0) + margin) * 100) / 100)

    def _synced(self):
        """Whether a widget's change is the view's own (the sliders following the motion)."""
        return self._syncing

    @contextlib.contextmanager
    def _sync(self):
        self._syncing = True
        try:
            yield
        finally:
            self._syncing = False

    def _toggle(self):
        if self._playing.is_set():
            self.pause()
        else:
            self.play()

    def play(self):
        """Play the motion (the Play button)."""
        self._playing.set()
        self._play_button.label = "Pause"

    def pause(self):
        """Stop playing it where it is (once the frame under way is drawn)."""
        self._playing.clear()
        with self._lock:
            self._play_button.label = "Play"

    @property
    def time(self) -> float:
        """The time slider's value (s)."""
        return float(self._time.value)

    @property
    def pose_sliders(self) -> tuple:
        """The coordinates' sliders (viser handles: setting ``value`` is moving one)."""
        return tuple(self._pose)

    def _play(self):
        """Advance the time slider in real time while playing, from the start again at the end."""
        t = self.motion.t
        while not self._stop.is_set():
            if not self._playing.wait(0.2):
                continue
            with self._lock:
                if not self._playing.is_set():  # paused meanwhile
                    continue
                now = self._clock + 1.0 / FRAME_RATE  # not the slider's: it holds the sample shown
                self.show_time(float(t[0]) if now > t[-1] else now)
            time.sleep(1.0 / FRAME_RATE)

    def close(self):
        """Stop playing and serving; the robot is let go (the server's threads may outlive the call)."""
        self._stop.set()
        self._player.join(timeout=2.0)
        with contextlib.redirect_stdout(io.StringIO()):  # and its farewell
            self.server.stop()
        self.robot = self.run = None

    # --- what is shown ------------------------------------------------------------------------

    def show_time(self, t):
        """The motion at the sample nearest time `t` (s), where playing goes on from."""
        with self._lock:
            self.show_sample(int(np.argmin(np.abs(self.motion.t - t))))
            self._clock = float(t)

    def show_sample(self, index):
        """The motion's sample `index`: its pose and the forces of the dynamics there."""
        with self._lock:
            one = self.robot.evaluate(self.motion.q[index:index + 1], self.motion.qd[index:index + 1],
                                      self.motion.qdd[index:index + 1], limits=self.limits)
            self._draw(one)
            self._state.content = self._describe(one, f"t = {self.motion.t[index]:.4g} s of the motion")
            with self._sync():
                self._time.value = float(self.motion.t[index])
                for slider, value in zip(self._pose, self.motion.q[index]):
                    slider.value = float(np.clip(value, slider.min, slider.max))

    def set_pose(self, q):
        """The robot at pose `q`, held still (the forces of statics); a pose it
        cannot take is said in the panel and the drawing stays as it was.

        Returns
        -------
        Results or None
            The pose's, or None when the robot cannot take it.
        """
        q = np.asarray(q, dtype=np.float64)[None, :]
        with self._lock:
            self.pause()
            try:
                one = self.robot.evaluate(q, np.zeros_like(q), np.zeros_like(q), limits=self.limits)
            except ParadynError as error:
                self._state.content = f"**This pose cannot be taken:** {error}"
                return None
            self._draw(one)
            self._state.content = self._describe(one, "this pose, held still")
            return one

    def _describe(self, one, what):
        """The panel's text: the strokes, forces and powers, the singularity measure, the limits broken."""
        joints = self.robot.actuator_joints
        rows = [f"| leg | stroke ({actuator_unit(joints, 'stroke')}) | force ({actuator_unit(joints, 'force')}) | "
                "power (W) |", "| --- | ---: | ---: | ---: |"]
        for i, leg in enumerate(self.robot.legs):
            rows.append(f"| {leg} | " + " | ".join(_number(one[key][0, i]) for key in ("stroke", "force", "power"))
                        + " |")
        measure = max(float(one["jacobian_cond"][0]), float(np.max(one["leg_cond"][0])))
        broken = broken_limits(self.limits, self.robot.legs, one)
        lines = [f"**{what}**", "", *rows, "",
                 f"singularity measure {measure:.4g} (singular above {self.robot.model.singularity_condition:.3g})",
                 ""]
        lines += [f"- {line}" for line in broken] if broken else [
            "within every limit the config sets" if self.limits.checked else "no limits set in the config"]
        return "\n".join(lines)

    def _draw(self, one):
        """Move every node of the scene to the pose of `one` (a one-sample Results), making them the first time."""
        parts = {key: np.concatenate([self.run[key], one[key]]) for key in self.run}  # the rails span the motion
        drawn = scene(self.robot, parts, len(self.run["t"]))
        force = one["force"][0]
        add, r = self.server.scene, self._radius
        for leg, f in zip(drawn.legs, force):
            colour = tuple(int(255 * c) for c in self._colours(self._norm(f))[:3])
            for body, (start, end) in leg.segments:
                vector = end - start
                self._node(f"/legs/{leg.name}/{body}", lambda: add.add_cylinder(
                    f"/legs/{leg.name}/{body}", radius=r * (1.0 if body != "piston" else 0.6), height=1.0),
                    position=(start + end) / 2, wxyz=_turn_z_to(vector / np.linalg.norm(vector)),
                    height=float(np.linalg.norm(vector)), color=colour)
            if leg.rail is not None:
                self._node(f"/legs/{leg.name}/rail", lambda: add.add_line_segments(
                    f"/legs/{leg.name}/rail", points=np.zeros((1, 2, 3)), colors=_BASE_COLOUR, thickness=3.0, thickness_units="screen"),
                    points=leg.rail[None])
                self._node(f"/legs/{leg.name}/slider", lambda: add.add_box(
                    f"/legs/{leg.name}/slider", dimensions=(3 * r, 3 * r, 3 * r), color=colour),
                    position=leg.slider, color=colour)
        for label, point in drawn.joints.items():
            key = "/joints/" + "".join(c if c.isalnum() else "_" for c in label)
            self._node(key, lambda: add.add_icosphere(key, radius=1.2 * r, color=_JOINT_COLOUR), position=point)
        self._polygon("/base", drawn.base, _BASE_COLOUR)
        self._polygon("/platform", drawn.platform, _PLATFORM_COLOUR, centre=drawn.joints["G"])
        if drawn.chain is not None:
            links = np.stack([drawn.chain[:-1], drawn.chain[1:]], axis=1)
            self._node("/chain", lambda: add.add_line_segments("/chain", points=links, colors=_JOINT_COLOUR,
                                                               thickness=4.0, thickness_units="screen"), points=links)

    def _polygon(self, name, corners, colour, centre=None):
        """A filled polygon (a fan around `centre`, default its corners' mean) with its outline."""
        add = self.server.scene
        centre = corners.mean(axis=0) if centre is None else centre
        vertices = np.vstack([centre, corners])
        n = len(corners)
        faces = np.array([[0, 1 + i, 1 + (i + 1) % n] for i in range(n)])
        self._node(name, lambda: add.add_mesh_simple(name, vertices=vertices, faces=faces, color=colour,
                                                     opacity=0.6, side="double"), vertices=vertices)
        edges = np.stack([corners, np.roll(corners, -1, axis=0)], axis=1)
        self._node(f"{name}_outline", lambda: add.add_line_segments(f"{name}_outline", points=edges, colors=colour,
                                                                    thickness=3.0, thickness_units="screen"), points=edges)

    def _node(self, name, make, **properties):
        """The scene node `name` (made by `make()` the first time) with `properties` set."""
        if name not in self._nodes:
            self._nodes[name] = make()
        node = self._nodes[name]
        for key, value in properties.items():
            setattr(node, key, value)
        return node

    @property
    def nodes(self) -> dict:
        """The scene's nodes by name: ``/legs/X/cylinder``, ``/joints/A4``, ``/platform``..."""
        return dict(self._nodes)

    @property
    def state(self) -> str:
        """The panel's text (markdown)."""
        return self._state.content


def _number(value):
    """A table cell: 4 significant digits, and no ``-0``."""
    text = f"{float(value):.4g}"
    return "0" if float(text) == 0.0 else text
