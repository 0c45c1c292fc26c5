"""The geometric parameters of a robot, as its config holds them, and the
robot they make.

Each leg kind's parameters (``LEG_GEOMETRY``): UPS ``base`` (3),
``platform`` (3), ``closed_length``; PUS ``base`` (3), its slider ``axis``
(two tilts), ``platform`` (3), ``rod_length``; RUS its motor axis (``base``
shifted across it, two shifts, and ``axis``, two tilts), ``crank_tip`` (3:
the crank's radius, its offset along the axis and the motor's zero),
``platform`` (3), ``rod_length``. With a measured target, its position on the
platform (3) and the passive chain's axes (two tilts each)
and revolute joints' points (two shifts each, across the axis); with the
pose measured in the chain's coordinates the chain is the frame the pose is
given in, and its geometry is not a parameter. An axis ``a0`` tilted by
``(t1, t2)`` is ``unit(a0 + t1 e1 + t2 e2)``, a point shifted by ``(s1, s2)``
is ``p0 + s1 e1 + s2 e2``, with ``e1 = unit(a0 x c)``, ``c`` the base axis
least along ``a0``, and ``e2 = a0 x e1`` (docs/calibration.md).

Every other value the model derives from the geometry (a tube's length, a
body's centre of mass and inertia) is held at the nominal robot's, so that
only the geometry moves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..inertial import mechanism_with
from ..robot import Robot


def across(axis) -> tuple[np.ndarray, np.ndarray]:
    """``(e1, e2)``: an orthonormal pair across the unit `axis` (module docstring)."""
    axis = np.asarray(axis, dtype=np.float64)
    c = np.eye(3)[int(np.argmin(np.abs(axis)))]
    e1 = np.cross(axis, c)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(axis, e1)


def _tilted(axis, tilts):
    e1, e2 = across(axis)
    tilted = axis + tilts[0] * e1 + tilts[1] * e2
    return tilted / np.linalg.norm(tilted)


def _point(prefix, values):
    return [(f"{prefix}.{c}", "m", float(v)) for c, v in zip("xyz", values)]


def _ups_parameters(leg, own):
    return [*_point("base", leg.base), *_point("platform", leg.platform),
            ("closed_length", "m", float(own.closed_length))]


def _ups_pin(leg, own):
    leg.closed_length = float(own.closed_length)
    for body, length in (("cylinder", own.cylinder_length), ("piston", own.piston_length)):
        part = getattr(leg, body)
        part.length = float(length)
        setattr(leg, body, part)


def _ups_apply(leg, own, v):
    leg.base, leg.platform, leg.closed_length = v[0:3], v[3:6], float(v[6])


def _pus_parameters(leg, own):
    return [*_point("base", leg.base), ("axis.tilt_1", "rad", 0.0), ("axis.tilt_2", "rad", 0.0),
            *_point("platform", leg.platform), ("rod_length", "m", float(own.rod_length))]


def _pus_pin(leg, own):
    leg.axis = np.asarray(own.slider_axis, dtype=np.float64)
    leg.rod_length = float(own.rod_length)


def _pus_apply(leg, own, v):
    leg.base, leg.axis, leg.platform = v[0:3], _tilted(np.array(own.slider_axis), v[3:5]), v[5:8]
    leg.rod_length = float(v[8])


def _rus_parameters(leg, own):
    # The motor axis is a line: two shifts across it (a shift along it moves nothing) and two tilts.
    return [("base.shift_1", "m", 0.0), ("base.shift_2", "m", 0.0), ("axis.tilt_1", "rad", 0.0),
            ("axis.tilt_2", "rad", 0.0), *_point("crank_tip", own.crank_tip), *_point("platform", leg.platform),
            ("rod_length", "m", float(own.rod_length))]


def _rus_pin(leg, own):
    leg.axis = np.asarray(own.motor_axis, dtype=np.float64)  # the crank's com is a point already (mechanism_with)
    leg.rod_length = float(own.rod_length)


def _rus_apply(leg, own, v):
    e1, e2 = across(own.motor_axis)
    leg.base = np.asarray(leg.base) + v[0] * e1 + v[1] * e2
    leg.axis = _tilted(np.array(own.motor_axis), v[2:4])
    leg.crank_tip, leg.platform, leg.rod_length = v[4:7], v[7:10], float(v[10])


@dataclass(frozen=True)
class LegGeometry:
    """A leg kind's geometric parameters: ``parameters(leg, own)`` their
    (name, unit, nominal value) from the leg's description and resolved
    parameters, ``pin(leg, own)`` fixes in the description what the model
    would derive from them, ``apply(leg, own, values)`` sets them (`own`:
    the nominal robot's resolved parameters)."""

    parameters: object
    pin: object
    apply: object


LEG_GEOMETRY = {"UPS": LegGeometry(_ups_parameters, _ups_pin, _ups_apply),
                "PUS": LegGeometry(_pus_parameters, _pus_pin, _pus_apply),
                "RUS": LegGeometry(_rus_parameters, _rus_pin, _rus_apply)}
"""Leg kind -> its geometric parameters; one entry per kind of the core (tests/test_layout.py)."""


class Geometry:
    """The geometric parameters of `robot` and the robot each set of values makes.

    Parameters
    ----------
    robot : Robot
        The nominal robot (its config).
    target : array_like, shape (3,), optional
        A measured target's nominal position on the platform (from ``G``,
        platform axes); given, the target and the chain's geometry are
        parameters too.

    Attributes
    ----------
    names, units : tuple of str
        ``leg.A.base.x``, ``chain.alpha1.axis.tilt_1``, ``target.x``...; m or rad.
    nominal : ndarray, shape (p,)
        The nominal robot's values.
    """

    def __init__(self, robot: Robot, target=None):
        self.robot = robot
        self.has_target = target is not None
        mechanism = self._pinned()
        model = robot.model
        entries = []
        for i, leg in enumerate(mechanism.legs):
            entries += [(f"leg.{leg.name}.{name}", unit, value)
                        for name, unit, value in LEG_GEOMETRY[leg.kind].parameters(leg, model.leg(i).parameters)]
        self._leg_counts = [sum(1 for name, _, _ in entries if name.startswith(f"leg.{leg.name}."))
                            for leg in mechanism.legs]
        if self.has_target:
            for joint in mechanism.chain:
                entries += [(f"chain.{joint.name}.axis.tilt_{m}", "rad", 0.0) for m in (1, 2)]
                if joint.joint == "revolute":
                    entries += [(f"chain.{joint.name}.point.shift_{m}", "m", 0.0) for m in (1, 2)]
            entries += [(f"target.{c}", "m", float(v)) for c, v in zip("xyz", np.asarray(target, dtype=float))]
        self.names = tuple(name for name, _, _ in entries)
        self.units = tuple(unit for _, unit, _ in entries)
        self.nominal = np.array([value for _, _, value in entries])
        self.nominal.setflags(write=False)

    def _pinned(self):
        """The nominal robot's description with every value the model would
        derive from the geometry set to the nominal robot's (a new copy:
        the core's lists hand out their elements by reference)."""
        model = self.robot.model
        mechanism = mechanism_with(model, model.inertial_parameters)
        legs = mechanism.legs
        for i, leg in enumerate(legs):
            LEG_GEOMETRY[leg.kind].pin(leg, model.leg(i).parameters)
        mechanism.legs = legs
        chain = mechanism.chain
        for j, joint in enumerate(chain):
            resolved = model.joint(j)
            joint.axis = np.array(resolved.axis, dtype=np.float64)
            if joint.joint == "revolute":
                joint.point = np.array(resolved.point, dtype=np.float64)
            if joint.com is None:
                joint.com = np.array(resolved.point, dtype=np.float64)
        mechanism.chain = chain
        return mechanism

    def target(self, values) -> np.ndarray:
        """The target's position on the platform at `values`, shape (3,)."""
        return np.asarray(values[-3:], dtype=np.float64) if self.has_target else np.zeros(3)

    def mechanism(self, values):
        """The core's description of the robot with the geometric parameters `values`."""
        values = np.asarray(values, dtype=np.float64)
        mechanism = self._pinned()
        legs, chain = mechanism.legs, mechanism.chain
        first = 0
        for i, (leg, count) in enumerate(zip(legs, self._leg_counts)):
            LEG_GEOMETRY[leg.kind].apply(leg, self.robot.model.leg(i).parameters, values[first:first + count])
            first += count
        if self.has_target:
            for j, joint in enumerate(chain):
                resolved = self.robot.model.joint(j)
                axis = np.array(resolved.axis, dtype=np.float64)
                joint.axis = _tilted(axis, values[first:first + 2])
                first += 2
                if joint.joint == "revolute":
                    e1, e2 = across(axis)
                    joint.point = np.array(resolved.point) + values[first] * e1 + values[first + 1] * e2
                    first += 2
        mechanism.legs, mechanism.chain = legs, chain
        return mechanism

    def robot_at(self, values) -> Robot:
        """The robot with the geometric parameters `values`.

        Raises
        ------
        ConfigError
            When the model refuses the geometry (a leg that cannot reach its ball joint at home...).
        """
        return Robot.from_description(self.mechanism(values))
