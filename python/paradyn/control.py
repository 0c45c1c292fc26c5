"""Controllers and sensors of a simulated robot (:meth:`paradyn.Robot.simulate`).

The control laws run in the C++ core, at the integrator's fixed step, as a
digital controller runs at its rate (docs/control.md)::

    >>> ct = paradyn.control.ComputedTorque(reference=motion, bandwidth=30.0)
    >>> sim = robot.simulate(motion.t, ct, sensor=paradyn.control.Sensor(delay=1e-3))

- :class:`ComputedTorque`: ``tau = M(q) (qdd_ref + Kd e' + Kp e) + h(q, qd)``,
  ``f = J^-T tau``: the inverse dynamics of eq. (20)-(21) as feed-forward
  and exact linearisation, with ``Kp = w^2``, ``Kd = 2 zeta w``.
- :class:`StrokePD`: each leg alone, ``f_i = K_i (lambda_ref_i - lambda_i) +
  D_i (rate_ref_i - rate_i)``, ``K_i = m_i w^2``, ``D_i = 2 zeta w m_i``, with
  ``m_i`` the leg's effective mass at home (the diagonal of ``J^-T M J^-1``):
  the plain joint-space PD to compare with.

Each may run on a model of its own (``model=``: e.g. the robot with a wrong
payload), not the plant's.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from . import _core
from .arrays import NON_NEGATIVE, POSITIVE, real_number
from .motion import Motion
from .schema import PAPER_ROBOT


_DEFAULT_GAINS = _core.ControlGains()


@dataclass(frozen=True)
class _Controller:
    reference: Motion
    bandwidth: float = _DEFAULT_GAINS.bandwidth
    damping: float = _DEFAULT_GAINS.damping
    model: object = None

    def __post_init__(self):
        real_number("bandwidth", self.bandwidth, ValueError, sign=POSITIVE)
        real_number("damping", self.damping, ValueError, sign=POSITIVE)


class ComputedTorque(_Controller):
    """The computed-torque law tracking `reference`.

    Attributes
    ----------
    reference : Motion
        The motion to track (its ``q``, ``qd``, ``qdd`` at the simulation's
        times, the same coordinates as the robot's).
    bandwidth : float
        ``w`` (rad/s) of the closed loop's error dynamics.
    damping : float
        ``zeta``.
    model : Robot, optional
        The controller's model of the robot; default the plant.
    """

    kind = "computed_torque"


class StrokePD(_Controller):
    """A PD on each leg's stroke tracking `reference`'s strokes; attributes
    as for :class:`ComputedTorque`."""

    kind = "stroke_pd"


@dataclass(frozen=True)
class Sensor:
    """What a controller sees of the state: Gaussian noise and a delay.

    Attributes
    ----------
    position_noise : float
        Standard deviation on each prismatic coordinate (m).
    angle_noise : float
        On each revolute coordinate (rad).
    velocity_noise : float
        On each prismatic coordinate's rate (m/s).
    angular_velocity_noise : float
        On each revolute coordinate's rate (rad/s).
    delay : float
        s, rounded to whole steps of the integrator.
    seed : int
        Of the noise.
    """

    position_noise: float = 0.0
    angle_noise: float = 0.0
    velocity_noise: float = 0.0
    angular_velocity_noise: float = 0.0
    delay: float = 0.0
    seed: int = 0

    def __post_init__(self):
        for name in ("position_noise", "angle_noise", "velocity_noise", "angular_velocity_noise", "delay"):
            real_number(name, getattr(self, name), ValueError, sign=NON_NEGATIVE)
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ValueError(f"seed: expected an integer >= 0, got {self.seed!r}")


CONTROLLERS = (ComputedTorque, StrokePD)
"""The controllers :meth:`paradyn.Robot.simulate` runs in the core."""


def with_payload(config, factor):
    """`config` with its platform's mass and inertia times `factor` (e.g.
    1.3: a payload 30 % heavier): for a controller's model with a wrong
    payload, ``Robot.from_config(with_payload(config, 1.3))``.

    Parameters
    ----------
    config : paradyn.Config
    factor : float
        Positive.

    Returns
    -------
    paradyn.Config
    """
    factor = real_number("payload factor", factor, ValueError, sign=POSITIVE)
    if config.mechanism is not None:
        platform = config.mechanism.platform
        inertia = None if platform.inertia is None else tuple(
            tuple(factor * value for value in row) for row in platform.inertia)
        scaled = dataclasses.replace(platform, mass=factor * platform.mass, inertia=inertia)
        return dataclasses.replace(config, mechanism=dataclasses.replace(config.mechanism, platform=scaled))
    robot = dict(config.robot)
    default_mass = next(key.default for key in PAPER_ROBOT if key.flat == "platform_mass")
    robot["platform_mass"] = factor * robot.get("platform_mass", default_mass)
    if "platform_inertia" in robot:  # else derived from the mass
        robot["platform_inertia"] = (factor * np.asarray(robot["platform_inertia"], dtype=float)).tolist()
    return dataclasses.replace(config, robot=robot)
