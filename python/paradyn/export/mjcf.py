"""A MuJoCo model (MJCF) of any member of the family.

MuJoCo simulates kinematic trees; the loops of a parallel robot are closed by
equality constraints. The model written here is paradyn's mechanism cut open
at its ball joints:

- The passive chain, from the world: one body per chain joint, body and joint
  named by the coordinate, a ``hinge`` (revolute) or ``slide`` (prismatic)
  about or along the joint's axis. MuJoCo's joint zero is the home pose:
  ``qpos = q - home``. The body ``platform`` is fixed to the last one.
- Each leg, from the world, in the leg-chain order of the conventions, its
  bodies and joints named after the leg. UPS: ``LEG_cross`` (hinge about the
  Hooke joint's first axis ``u``), ``LEG_cylinder`` (hinge about its second
  axis ``w0``), ``LEG_piston`` (slide along the leg's home axis ``n0``). PUS:
  ``LEG_slider`` (slide along the slider's axis), ``LEG_cross`` (hinge about
  ``u``), ``LEG_rod`` (hinge about ``w0``). RUS: ``LEG_crank`` (hinge about
  the motor axis), ``LEG_cross`` (hinge about ``u``, fixed in the crank),
  ``LEG_rod`` (hinge about ``w0``). Every joint's zero is its home
  value: the Hooke angles ``phi10``, ``phi21`` themselves, the stroke less
  its home value.
- Each ball joint: an ``equality/connect`` named ``LEG_ball`` that pulls the
  site ``LEG_tip`` (the ball centre on the piston or rod) onto the site
  ``LEG_ball`` (the ball centre on the platform). The two sites are placed
  independently, so that the loops close at home only if the geometry is
  right.
- Each actuator: a ``motor`` named after its leg, gear 1, on the leg's
  actuated joint (the piston's slide, the slider, the crank's hinge), with an
  unlimited control range: its control is paradyn's actuator force ``f`` (N;
  a crank's torque, N m). A leg's friction
  is its joint's: ``damping`` its viscous coefficient, ``frictionloss`` its
  Coulomb force (MuJoCo's dry friction, a constraint: the force opposing
  the motion, up to ``Fc`` when the joint is at rest, where paradyn's
  simulator smooths ``sign``), as stiff as the loop closures (below):
  MuJoCo's default softness would smooth it over 0.1 m/s.

Every body's frame has its origin at the body's reference point and, at
home, the base axes; its mass, centre of mass and full inertia tensor are
paradyn's model's, its defaults resolved (:func:`_bodies`). MuJoCo refuses a moving body without mass or with a zero principal
moment (the Hooke crosses, the chain's intermediate bodies, a leg without
axial inertia, a body that only translates): such a body gets a mass of
:data:`NEGLIGIBLE` times the robot's, and that times ``L_c^2`` (the
characteristic length) on each principal moment, at least
:data:`MUJOCO_SMALLEST` (the paper's robot: 1.8e-11 kg, 3.4e-12 kg m^2),
which changes M and the gravity terms by about 1e-11 of their largest entry.
The options are gravity, RK4 with a time step of :data:`TIMESTEP` and no
contacts; the geoms are for viewing only (no mass, no contact).

The loop closures are soft in MuJoCo: in the constraint space the solver
realises ``a = (1 - d) a0 + d (-b v - k r)``, with ``r`` the gap between the
two sites, ``v`` its rate, ``a0`` its acceleration without the constraint,
the impedance ``d`` from ``solimp`` and, from ``solref = (timeconst,
dampratio)``, ``b = 2 / (d timeconst)`` and ``k = 1 / (d timeconst^2
dampratio^2)``. A loop held at rest keeps the gap ``r = a0 (1 - d)
timeconst^2 dampratio^2``. :data:`SOLIMP` holds ``d`` at MuJoCo's largest
value, 0.9999, at every gap; :data:`SOLREF` sets the time constant to two
time steps, the smallest MuJoCo lets through (its ``refsafe`` raises a
smaller one), critically damped: the gap is 4e-12 m per m/s^2 of ``a0``,
2e-10 m along the paper's motion, where MuJoCo's defaults (0.9, 0.95; 0.02
s, 1) leave millimetres. Softer settings (``d`` = 0.99, or a time constant
of 2 ms) open the loops a hundred times wider and take MuJoCo a hundred
times further from paradyn's dynamics. A larger time step in the file makes
MuJoCo raise the time constant to two of its steps: softer loops.
"""

import xml.etree.ElementTree as ET

import numpy as np

from ..errors import ConfigError

TIMESTEP = 1e-4
"""s: MuJoCo's time step in the model's options."""

SOLREF = (2 * TIMESTEP, 1.0)
"""The loop closures' reference: time constant (s), damping ratio."""

SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)
"""The loop closures' impedance: constant, at MuJoCo's maximum."""

NEGLIGIBLE = 1e-12
"""Of the robot's mass (kg), and of its mass times L_c^2 (kg m^2), at least
:data:`MUJOCO_SMALLEST`: the mass and principal moments given to a moving
body that has none."""

MUJOCO_SMALLEST = 1e-12
"""A thousand times the smallest mass and moment MuJoCo takes (``mjMINVAL``)."""

_RADIUS = 0.02
"""Of L_c: the viewing geoms' radius."""


class _Body:
    """One body of MuJoCo's tree at home, in base axes.

    ``origin``: its reference point; ``joint`` ("hinge" or "slide") and its
    unit ``axis``, or None for a body fixed to its parent; ``mass``, ``com``
    (a point) and ``inertia`` (about the com): paradyn's; ``shape``: the
    segments drawn (pairs of points); ``sites``: (name, point).
    """

    def __init__(self, name, parent, origin, joint, axis, mass, com, inertia, shape=(), sites=()):
        self.name, self.parent = name, parent
        self.origin = np.asarray(origin, dtype=float)
        self.joint, self.axis = joint, axis
        self.mass, self.com = float(mass), np.asarray(com, dtype=float)
        self.inertia = np.zeros((3, 3)) if inertia is None else np.asarray(inertia, dtype=float)
        self.shape, self.sites = tuple(shape), tuple(sites)


def _axial_body(name, parent, origin, joint, axis, part, length, leg_axis, shape=(), sites=()):
    """A cylinder, piston or rod (the model's resolved :class:`AxialBody`,
    its com along the leg from `origin`): axisymmetric about the leg's axis."""
    along = np.outer(leg_axis, leg_axis)
    inertia = part.inertia_transverse * (np.eye(3) - along) + part.inertia_axial * along
    return _Body(name, parent, origin, joint, axis, part.mass, origin + part.com * leg_axis, inertia, shape, sites)


def _bodies(robot):
    """Every body of the cut-open tree, parents first, from the model's
    resolved parts (docs/mechanism.md): the chain's bodies and the platform
    apart, each leg's Hooke axes and bodies."""
    model = robot.model
    k = len(robot.coordinates)
    home = robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k))
    origin = np.asarray(model.platform_origin)
    bodies, parent = [], None
    for j in range(k):
        joint = model.joint(j)
        following = model.joint(j + 1).point if j + 1 < k else origin
        link = joint.link
        bodies.append(_Body(joint.name, parent, joint.point, "hinge" if joint.joint == "revolute" else "slide",
                            home["chain_axis"][j], link.mass, joint.point + link.com, link.inertia,
                            shape=[(joint.point, following)]))
        parent = joint.name
    legs = [model.leg(i) for i in range(k)]
    balls = [origin + leg.platform for leg in legs]  # on the platform, at home
    platform = model.platform
    bodies.append(_Body("platform", parent, origin, None, None, platform.mass, origin + platform.com,
                        platform.inertia, shape=[(origin, ball) for ball in balls],
                        sites=[(f"{leg.name}_ball", ball) for leg, ball in zip(legs, balls)]))
    for i, leg in enumerate(legs):
        bodies += LEG_BODIES[leg.kind](leg, leg.parameters, home["stroke"][i])
    return bodies


# Each kind's bodies, in its chain's order (Leg.bodies), from the leg's own
# geometry: the ball at the end of the leg of its home stroke, which the
# loop closure checks against the platform's.

def _ups_bodies(leg, own, stroke):
    name, base, n0, u, w0 = leg.name, leg.base, leg.home_axis, leg.hooke_axis, leg.hooke_second_axis
    ball = base + (own.closed_length + stroke) * n0
    lower = ball - own.piston_length * n0  # A3, the piston's reference point
    return [
        _Body(f"{name}_cross", None, base, "hinge", u, 0.0, base, None),
        _axial_body(f"{name}_cylinder", f"{name}_cross", base, "hinge", w0, own.cylinder,
                    own.cylinder_length, n0, shape=[(base, base + own.cylinder_length * n0)]),
        _axial_body(f"{name}_piston", f"{name}_cylinder", lower, "slide", n0, own.piston,
                    own.piston_length, n0, shape=[(lower, ball)], sites=[(f"{name}_tip", ball)]),
    ]


def _pus_bodies(leg, own, stroke):
    name, base, n0, u, w0 = leg.name, leg.base, leg.home_axis, leg.hooke_axis, leg.hooke_second_axis
    centre = base + stroke * own.slider_axis  # the Hooke centre at home
    ball = centre + own.rod_length * n0
    return [
        _Body(f"{name}_slider", None, centre, "slide", own.slider_axis, own.slider_mass, centre, None,
              shape=[(centre, centre)]),
        _Body(f"{name}_cross", f"{name}_slider", centre, "hinge", u, 0.0, centre, None),
        _axial_body(f"{name}_rod", f"{name}_cross", centre, "hinge", w0, own.rod, own.rod_length, n0,
                    shape=[(centre, ball)], sites=[(f"{name}_tip", ball)]),
    ]


def _turned(axis, angle, v):
    """`v` turned by `angle` about the unit `axis` (Rodrigues)."""
    axis, v = np.asarray(axis, dtype=float), np.asarray(v, dtype=float)
    return v * np.cos(angle) + np.cross(axis, v) * np.sin(angle) + axis * (axis @ v) * (1.0 - np.cos(angle))


def _rus_bodies(leg, own, stroke):
    name, base, n0, u, w0 = leg.name, leg.base, leg.home_axis, leg.hooke_axis, leg.hooke_second_axis
    tip = base + _turned(own.motor_axis, stroke, np.asarray(own.crank_tip) - base)  # the Hooke centre at home
    ball = tip + own.rod_length * n0
    crank = own.crank
    return [
        _Body(f"{name}_crank", None, base, "hinge", own.motor_axis, crank.mass, base + crank.com, crank.inertia,
              shape=[(base, tip)]),
        _Body(f"{name}_cross", f"{name}_crank", tip, "hinge", u, 0.0, tip, None),
        _axial_body(f"{name}_rod", f"{name}_cross", tip, "hinge", w0, own.rod, own.rod_length, n0,
                    shape=[(tip, ball)], sites=[(f"{name}_tip", ball)]),
    ]


LEG_BODIES = {"UPS": _ups_bodies, "PUS": _pus_bodies, "RUS": _rus_bodies}
"""Leg kind -> its bodies in MuJoCo's tree; one entry per kind of the core (tests/test_layout.py)."""


def _number(value):
    """The shortest text that reads back to the same double."""
    return repr(float(value))


def _numbers(values):
    return " ".join(_number(value) for value in np.ravel(values))


def _inertial(body, mass, moment):
    """The body's ``<inertial>``, relative to its origin; with a joint, at
    least `mass` and, if a principal moment is below `moment`, `moment`
    added to each."""
    inertia = body.inertia
    if np.linalg.eigvalsh(inertia)[0] < moment:
        inertia = inertia + moment * np.eye(3)
    full = (inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2])
    return {"pos": _numbers(body.com - body.origin), "mass": _number(max(body.mass, mass)),
            "fullinertia": _numbers(full)}


def mjcf(robot, *, title="paradyn") -> str:
    """The MJCF text of `robot`'s MuJoCo model (see the module's description).

    Parameters
    ----------
    robot : paradyn.Robot
        Any member of the family.
    title : str, optional
        The model's name.

    Raises
    ------
    ConfigError
        When two of MuJoCo's bodies would have the same name (a coordinate
        named ``platform`` or like a leg's body, ``A_piston``), or the robot
        has no mass at all.
    """
    bodies = _bodies(robot)
    names = [body.name for body in bodies]
    for name in names:
        if names.count(name) > 1:
            raise ConfigError(f"chain.{name}: MuJoCo's model has another body of this name (the platform or a "
                              "leg's body): rename the coordinate")
    total = sum(body.mass for body in bodies)
    if not total > 0.0:
        raise ConfigError("the robot has no mass: MuJoCo would have nothing to simulate")
    scale = robot.model.characteristic_length
    mass, moment = (max(NEGLIGIBLE * value, MUJOCO_SMALLEST) for value in (total, total * scale**2))
    radius = _RADIUS * scale

    root = ET.Element("mujoco", model=title)
    root.append(ET.Comment(
        " Written by paradyn. qpos = q - home for the chain's joints (named by the coordinates); every "
        "joint's zero is the home pose. Each actuator's control is its leg's force (N): UPS along the leg on the "
        "piston, PUS along the slider; RUS its torque (N m) about the motor axis on the crank. "))
    ET.SubElement(root, "compiler", angle="radian", inertiafromgeom="false")
    option = ET.SubElement(root, "option", timestep=_number(TIMESTEP), integrator="RK4",
                           gravity=_numbers((0.0, 0.0, -robot.model.gravity)))
    ET.SubElement(option, "flag", contact="disable")
    default = ET.SubElement(root, "default")
    ET.SubElement(default, "geom", contype="0", conaffinity="0", size=_number(radius), rgba="0.6 0.6 0.65 1")
    ET.SubElement(default, "site", size=_number(radius / 2))
    ET.SubElement(default, "equality", solref=_numbers(SOLREF), solimp=_numbers(SOLIMP))

    elements, origins, joints = {None: ET.SubElement(root, "worldbody")}, {None: np.zeros(3)}, {}
    for body in bodies:
        element = ET.SubElement(elements[body.parent], "body", name=body.name,
                                pos=_numbers(body.origin - origins[body.parent]))
        moving = body.joint is not None
        if moving:
            joints[body.name] = ET.SubElement(element, "joint", name=body.name, type=body.joint,
                                              axis=_numbers(body.axis))
        ET.SubElement(element, "inertial", _inertial(body, mass if moving else 0.0, moment if moving else 0.0))
        for start, end in body.shape:
            if np.linalg.norm(end - start) > radius:
                ET.SubElement(element, "geom", type="capsule",
                              fromto=_numbers((start - body.origin, end - body.origin)))
            else:
                ET.SubElement(element, "geom", type="sphere", pos=_numbers(start - body.origin))
        for name, point in body.sites:
            ET.SubElement(element, "site", name=name, pos=_numbers(point - body.origin))
        elements[body.name], origins[body.name] = element, body.origin

    equality, actuator = ET.SubElement(root, "equality"), ET.SubElement(root, "actuator")
    for i, leg in enumerate(robot.legs):
        ET.SubElement(equality, "connect", name=f"{leg}_ball", site1=f"{leg}_tip", site2=f"{leg}_ball")
        layout = robot.model.leg(i)
        actuated = f"{leg}_{layout.bodies[layout.actuated][0]}"  # the body its actuated joint moves
        ET.SubElement(actuator, "motor", name=leg, joint=actuated, gear="1", ctrllimited="false")
        friction = layout.friction
        if friction.viscous > 0.0:
            joints[actuated].set("damping", _number(friction.viscous))
        if friction.coulomb > 0.0:
            joints[actuated].set("frictionloss", _number(friction.coulomb))
            joints[actuated].set("solreffriction", _numbers(SOLREF))
            joints[actuated].set("solimpfriction", _numbers(SOLIMP))
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"
