"""The electric drives as a config describes them: the ``[drive]`` table and
a ``[[leg]]``'s own ``drive`` inline table (docs/actuators.md)::

    [drive]
    ratio = "size"             # RUS: a gearbox, motor turns per crank turn
    efficiency = 0.9
    rotor_inertia = 2e-4       # kg m^2, the motor's and the gearbox's input
    rated_torque = 1.3         # N m at the motor's shaft
    peak_torque = 3.9
    max_speed = 628.0          # rad/s

    [[leg]]
    name = "A"
    ...
    drive = { ratio = 30.0 }   # this leg's own, where it differs

A servo motor turns a RUS crank through a gearbox of ratio ``N`` (motor
turns per crank turn), or a UPS or PUS leg's screw of lead ``L`` (m per
motor turn: ``N = 2 pi / L`` motor radians per metre). Plain, frozen data,
checked by the config reader (:func:`paradyn.load_config`) against
:data:`paradyn.schema.DRIVE`; field names are its keys, SI units.
:mod:`paradyn.drive_sizing` evaluates it along the motions.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

from .actuator import SIZE_IT

__all__ = ["SIZE_IT", "Drive", "LegDrive"]


@dataclass(frozen=True)
class LegDrive:
    """One leg's drive where it differs from ``[drive]``: a field that is
    None takes the ``[drive]`` table's value.

    Attributes
    ----------
    ratio : float, "size" or None
        RUS: the gearbox's ratio ``N``, motor turns per crank turn, or
        :data:`SIZE_IT`: the ratio of least RMS motor torque within
        ``max_speed``.
    lead : float, "size" or None
        UPS, PUS: the screw's lead ``L``, m per motor turn, or :data:`SIZE_IT`.
    efficiency : float or None
        ``eta`` of the gearbox or screw, in (0, 1]: the motor gives
        ``f / (N eta)`` when it drives the load and takes ``f eta / N`` back
        when the load drives it.
    rotor_inertia : float or None
        ``J_m``, kg m^2 about the motor's shaft, the gearbox's or screw's
        input included; not already in a RUS leg's ``crank.inertia``.
    rated_torque, peak_torque : float or None
        The motor's continuous and peak torques (N m).
    rated_speed, max_speed : float or None
        The motor's rated and largest speeds (rad/s).
    """

    ratio: float | str | None = None
    lead: float | str | None = None
    efficiency: float | None = None
    rotor_inertia: float | None = None
    rated_torque: float | None = None
    peak_torque: float | None = None
    rated_speed: float | None = None
    max_speed: float | None = None


@dataclass(frozen=True)
class Drive(LegDrive):
    """The ``[drive]`` table: every leg's motor and transmission unless the
    leg sets its own (:class:`LegDrive`); the same fields, ``ratio`` and
    ``lead`` None where no leg of that kind takes them."""

    def for_leg(self, own: LegDrive | None = None) -> LegDrive:
        """A leg's drive: its `own` values, the rest this table's."""
        own = own or LegDrive()
        return replace(own, **{f.name: getattr(self, f.name) for f in fields(LegDrive) if getattr(own, f.name) is None})
