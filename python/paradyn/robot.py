"""The robot: parameters in, named arrays of the inverse model out.

>>> import paradyn
>>> robot = paradyn.Robot(platform_mass=8.0)
>>> motion = paradyn.cosine_motion(np.linspace(0, 3, 301), home_height=robot.home_height)
>>> res = robot.run(motion)
>>> res.force.shape
(301, 3)
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from . import _core
from .config import ROBOT_KEYS, load_config
from .errors import ConfigError, MotionError, PoseError
from .motion import Motion

# What each named output holds: shape after the sample axis, unit, meaning.
# Legs are A, B, C in this order wherever an axis of length 3 is "leg".
OUTPUTS: dict[str, tuple[str, str, str]] = {
    "lambda_D": ("()", "m", "passive leg's stroke, z - l1 - l6 (eq. 8)"),
    "stroke": ("(leg,)", "m", "actuator stroke lambda = |A4 - A1| - l5 - l3"),
    "stroke_rate": ("(leg,)", "m/s", "stroke rate v32"),
    "stroke_accel": ("(leg,)", "m/s^2", "stroke acceleration gamma32"),
    "phi10": ("(leg,)", "rad", "base Hooke joint, first angle (about e_i)"),
    "phi21": ("(leg,)", "rad", "base Hooke joint, second angle (zero at home)"),
    "phi10_rate": ("(leg,)", "rad/s", "omega10"),
    "phi21_rate": ("(leg,)", "rad/s", "omega21"),
    "phi10_accel": ("(leg,)", "rad/s^2", "epsilon10"),
    "phi21_accel": ("(leg,)", "rad/s^2", "epsilon21"),
    "force": ("(leg,)", "N", "actuator force f32, along +n on the piston (> 0 pushes)"),
    "power": ("(leg,)", "W", "actuator power p32 = f32 v32"),
    "jacobian": ("(leg, 3)", "m/m, m/rad", "stroke rates = jacobian @ (z_dot, alpha1_dot, alpha2_dot)"),
    "platform_rotation": ("(3, 3)", "-", "R = Rx(alpha1) Ry(alpha2), platform to base axes"),
    "platform_omega": ("(3,)", "rad/s", "platform's angular velocity"),
    "platform_epsilon": ("(3,)", "rad/s^2", "platform's angular acceleration"),
    "base_joint": ("(leg, 3)", "m", "A1, centre of the base Hooke joint"),
    "piston_joint": ("(leg, 3)", "m", "A3, lower end of the piston"),
    "ball_joint": ("(leg, 3)", "m", "A4, centre of the ball joint"),
    "leg_axis": ("(leg, 3)", "-", "unit leg axis n, from A1 to A4"),
    "piston_joint_velocity": ("(leg, 3)", "m/s", "velocity of A3"),
    "piston_joint_acceleration": ("(leg, 3)", "m/s^2", "acceleration of A3"),
    "ball_joint_velocity": ("(leg, 3)", "m/s", "velocity of A4"),
    "ball_joint_acceleration": ("(leg, 3)", "m/s^2", "acceleration of A4"),
    "cross_omega": ("(leg, 3)", "rad/s", "angular velocity of the base Hooke joint's cross"),
    "cross_epsilon": ("(leg, 3)", "rad/s^2", "angular acceleration of the cross"),
    "leg_omega": ("(leg, 3)", "rad/s", "angular velocity of the cylinder and piston"),
    "leg_epsilon": ("(leg, 3)", "rad/s^2", "angular acceleration of the cylinder and piston"),
    "cross_rotation": ("(leg, 3, 3)", "-", "orientation of the cross, Rot(e_i, phi10)"),
    "leg_rotation": ("(leg, 3, 3)", "-", "orientation of cylinder and piston, Rot(e_i, phi10) Rot(t_i, phi21)"),
    "virtual_rates": ("(actuator, leg A-D, joint)", "per m/s",
                      "eq. (16): joint rates for a unit rate of one actuator"),
    "kinetic_energy": ("()", "J", "kinetic energy of the whole mechanism"),
    "potential_energy": ("()", "J", "potential energy, sum of m g z_com"),
    "mechanical_power": ("()", "W", "d/dt (kinetic + potential); equals the sum of the powers"),
}


class Results(Mapping):
    """Named arrays of one evaluation, by key (``res["force"]``) or attribute
    (``res.force``). Batch results have a leading sample axis of length N;
    see :data:`OUTPUTS` for each array's shape, unit and meaning. ``t`` (s)
    and the motion ``q, qd, qdd`` that produced them are included."""

    def __init__(self, arrays: dict[str, np.ndarray]):
        self._arrays = arrays

    def __getitem__(self, key):
        return self._arrays[key]

    def __iter__(self):
        return iter(self._arrays)

    def __len__(self):
        return len(self._arrays)

    def __getattr__(self, name):
        try:
            return self._arrays[name]
        except KeyError:
            raise AttributeError(name) from None

    def __repr__(self):
        return f"Results({', '.join(self._arrays)})"


def _samples(name: str, value) -> np.ndarray:
    array = np.ascontiguousarray(value, dtype=np.float64)
    if array.ndim != 2 or array.shape[1] != 3:
        raise MotionError(f"{name}: expected shape (N, 3), got {array.shape}")
    return array


class Robot:
    """The 3-DOF parallel robot of Zhang & Staicu with given parameters.

    Parameters
    ----------
    **parameters
        Any of the flat names of :data:`paradyn.config.ROBOT_KEYS`
        (``platform_edge``, ``cylinder_mass``, ``platform_inertia``...), in SI
        units; the rest take the paper's values and MECHANISM.md's defaults,
        derived from the values given (``cylinder_com = cylinder_length / 2``...).

    Raises
    ------
    ConfigError
        For an unknown name or an invalid value, naming its config key.
    """

    def __init__(self, **parameters):
        core = _core.Parameters()
        for name, value in parameters.items():
            if name not in ROBOT_KEYS:
                raise ConfigError(f"{name}: unknown robot parameter")
            try:
                setattr(core, name, None if value is None else _parameter_value(name, value))
            except (TypeError, ValueError) as error:
                raise ConfigError(f"{ROBOT_KEYS[name]}: {error}") from None
        try:
            self._model = _core.Model(core)
        except ValueError as error:
            raise ConfigError(str(error)) from None
        self._given = dict(parameters)

    @classmethod
    def from_config(cls, path=None) -> Robot:
        """The robot of a TOML config file (``None``: the paper's example)."""
        config = load_config(path)
        try:
            return cls(**config.robot)
        except ConfigError as error:
            raise ConfigError(f"{path}: {error}") from None

    @property
    def model(self) -> _core.Model:
        """The validated C++ model."""
        return self._model

    @property
    def home_height(self) -> float:
        """l1 + l6 (m): the height of G at the home pose."""
        return self._model.home_height

    @property
    def base_radius(self) -> float:
        """l0 (m), given or derived from beta."""
        return self._model.base_radius

    def evaluate(self, q, qd, qdd, t=None) -> Results:
        """Inverse kinematics and dynamics of N samples.

        Parameters
        ----------
        q, qd, qdd : array_like, shape (N, 3)
            Platform pose ``(z [m], alpha1 [rad], alpha2 [rad])`` and its first
            and second time derivatives.
        t : array_like, shape (N,), optional
            Sample times (s), used to name a failing sample; default ``0..N-1``.

        Returns
        -------
        Results
            Named arrays with a leading axis of length N (see :data:`OUTPUTS`).

        Raises
        ------
        PoseError
            When a sample is a pose the legs cannot take (degenerate leg axis,
            singular Hooke joint or Jacobian), naming its time and leg.
        """
        q, qd, qdd = _samples("q", q), _samples("qd", qd), _samples("qdd", qdd)
        if not (len(q) == len(qd) == len(qdd)):
            raise MotionError(f"q, qd, qdd: different numbers of samples ({len(q)}, {len(qd)}, {len(qdd)})")
        t = np.arange(len(q), dtype=np.float64) if t is None else np.asarray(t, dtype=np.float64)
        if t.shape != (len(q),):
            raise MotionError(f"t: expected shape ({len(q)},), got {t.shape}")
        arrays, failure = _core.evaluate_batch(self._model, q, qd, qdd)
        if failure is not None:
            index, leg, reason = failure
            where = f"t = {t[index]:.6g} s (sample {index})" + (f", leg {leg}" if leg else "")
            raise PoseError(f"{where}: {reason}")
        return Results({"t": t, "q": q, "qd": qd, "qdd": qdd, **arrays})

    def evaluate_one(self, q, qd, qdd) -> Results:
        """One sample: ``q, qd, qdd`` of shape (3,); arrays without a sample axis."""
        batch = self.evaluate(np.reshape(q, (1, 3)), np.reshape(qd, (1, 3)), np.reshape(qdd, (1, 3)))
        return Results({name: value[0] for name, value in batch.items()})

    def run(self, motion: Motion) -> Results:
        """Evaluate a :class:`Motion` (``t``, ``q``, ``qd``, ``qdd``)."""
        return self.evaluate(motion.q, motion.qd, motion.qdd, t=motion.t)


def _parameter_value(name: str, value):
    if name in ("platform_com", "platform_inertia"):
        shape = (3,) if name == "platform_com" else (3, 3)
        array = np.asarray(value, dtype=np.float64)
        if array.shape != shape:
            raise ValueError(f"expected shape {shape}, got {array.shape}")
        if not np.all(np.isfinite(array)):
            raise ValueError("must hold finite numbers only")
        return array
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise TypeError(f"expected a number, got {type(value).__name__}")
    if not math.isfinite(value):
        raise ValueError(f"must be a finite number (got {value})")
    return float(value)
