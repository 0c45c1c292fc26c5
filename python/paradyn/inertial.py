"""The parameters the actuator forces are linear in, and back.

``force = Y(q, qd, qdd) @ pi`` (:meth:`paradyn.Robot.regressor`): ``pi``
holds, group by group, every body's mass properties about its reference
point and every actuator's friction, in the config's own terms
(docs/identification.md):

- the platform (``platform.*``) and each chain body with mass
  (``chain.NAME.*``): ``m``, ``mx, my, mz`` (``m c``, ``c`` from the
  reference point: G in platform axes, the joint's point in base axes at
  home), ``Ixx, Ixy, Ixz, Iyy, Iyz, Izz`` (the inertia about the reference
  point, same axes);
- each leg's axisymmetric body (``leg.X.cylinder``, ``.piston``, ``.rod``):
  ``m``, ``mc`` (``c`` as the config's ``com``: the piston's from the ball
  joint back along the leg), ``I_transverse`` (about the reference point
  on the axis), ``I_axial``; a PUS slider's ``m``; a RUS crank's ten, as
  a chain body's, about the leg's ``base`` on the motor axis;
- each leg's actuator friction: ``leg.X.friction.viscous``, ``.coulomb``.

:func:`mechanism_with` turns a ``pi`` back into a description the model
builds: centres of mass ``c = m c / m`` and inertias about them by parallel
axes.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import _core
from .errors import ConfigError


class InertialParameters(NamedTuple):
    """``pi``: each parameter's name (``"leg.A.piston.mc"``) and value (SI units)."""

    names: tuple[str, ...]
    values: np.ndarray


def parameters_of(model) -> InertialParameters:
    """The model's own ``pi``."""
    values = np.array(model.inertial_parameters)
    values.setflags(write=False)
    return InertialParameters(tuple(model.parameter_names), values)


def mechanism_with(model, values) -> _core.Mechanism:
    """The model's description (its family form) with the mass properties
    and friction of ``pi = values`` (shape (p,), in :func:`parameters_of`'s
    order).

    Raises
    ------
    ConfigError
        For a wrong length, a value that is not finite, or a body with a
        first moment but no mass, naming the parameter.
    """
    values = np.asarray(values, dtype=np.float64)
    names = model.parameter_names
    if values.shape != (len(names),):
        raise ConfigError(f"inertial parameters: expected shape ({len(names)},), got {values.shape}")
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        raise ConfigError(f"{names[bad[0]]}: expected a finite number, got {values[bad[0]]!r}")
    mechanism = model.mechanism
    chain, legs = mechanism.chain, mechanism.legs
    joints = {joint.name: j for j, joint in enumerate(chain)}
    by_leg = {leg.name: i for i, leg in enumerate(legs)}
    for group, kind, first, count in model.inertial_groups:
        own = values[first:first + count]
        where, _, what = group.partition(".")
        if kind == "rigid":
            mass, com, inertia = _rigid(group, own)
            if where == "platform":
                platform = mechanism.platform
                platform.mass, platform.com, platform.inertia = mass, com, inertia
                mechanism.platform = platform
            elif where == "leg":  # a RUS crank, about the leg's base point
                leg_name, _, body = what.partition(".")
                leg = legs[by_leg[leg_name]]
                part = _core.RigidBodyParameters()
                part.mass, part.com, part.inertia = mass, np.asarray(leg.base) + com, inertia
                setattr(leg, body, part)
            else:
                j = joints[what]
                point = np.asarray(model.joint(j).point)
                chain[j].mass, chain[j].com, chain[j].inertia = mass, point + com, inertia
            continue
        leg_name, _, body = what.partition(".")
        leg = legs[by_leg[leg_name]]
        if kind == "friction":
            friction = leg.friction
            friction.viscous, friction.coulomb = own
            leg.friction = friction
        elif kind == "point_mass":
            setattr(leg, f"{body}_mass", float(own[0]))
        else:
            part = getattr(leg, body)
            mass, first_moment, transverse, axial = own
            com = _centre(group, mass, first_moment)
            part.mass, part.com = float(mass), com
            part.inertia_transverse = float(transverse - mass * (com or 0.0) ** 2)
            part.inertia_axial = float(axial)
            setattr(leg, body, part)
    mechanism.chain, mechanism.legs = chain, legs
    return mechanism


def _centre(group, mass, first_moment):
    """c = m c / m; None (the default) for a massless body without one."""
    if mass == 0.0:
        if np.any(first_moment != 0.0):
            raise ConfigError(f"{group}: a first moment (m c) without mass")
        return None
    return first_moment / mass


def _rigid(group, own):
    """(m, c, I about the centre of mass) of a rigid body's ten parameters."""
    mass = float(own[0])
    c = _centre(group, mass, own[1:4])
    c = np.zeros(3) if c is None else c
    xx, xy, xz, yy, yz, zz = own[4:]
    about = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    shift = mass * (c @ c * np.eye(3) - np.outer(c, c))
    inertia = about - shift
    # The subtraction leaves round-off of the shift's size: a body whose
    # inertia about its centre is zero (a point mass) may come out with a
    # principal moment of -1e-18. Such moments are zero.
    moments, axes = np.linalg.eigh(inertia)
    if moments[0] < 0.0 and moments[0] > -1e-12 * np.abs(shift).max():
        inertia = axes @ np.diag(np.maximum(moments, 0.0)) @ axes.T
    return mass, c, inertia
