"""Each leg's electric drive along the motions (the config's ``[drive]``,
docs/actuators.md): the motor's torque, speed and power through its gearbox
(a RUS crank) or screw (a UPS or PUS leg), and the ratio or lead of least RMS
torque when asked.

At the motor, for a leg of force (or crank torque) ``f``, stroke rate ``λ̇``
and acceleration ``λ̈``, through a transmission of ratio ``N`` (motor radians
per crank radian, or ``2π / L`` per metre of a screw of lead ``L``) and
efficiency ``η``:

    ω_m = N λ̇
    τ_m = f / (N η) + J_m N λ̈    while the motor drives the load (f λ̇ ≥ 0)
    τ_m = f η / N  + J_m N λ̈     while the load drives the motor (f λ̇ < 0)

``τ_m²`` averaged over the motions' time is ``A / N² + 2 B + C N²`` with
``A``, ``B``, ``C`` the means of the load's and the rotor's terms, least at
``N = (A / C)^(1/4)``: the sized ratio is that, or the largest within
``max_speed`` if smaller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .drive import SIZE_IT, LegDrive
from .errors import ConfigError
from .sizing import time_integral, time_mean

TRANSMISSION = {"revolute": ("ratio", "a gearbox"), "prismatic": ("lead", "a screw")}
"""The key that sets a leg's transmission, by the joint its actuator drives:
a RUS crank's gearbox ratio, a UPS or PUS leg's screw lead."""


def ratio_of(key, value):
    """``N`` (motor rad per rad, or per m) of a ratio or a lead (m per motor turn)."""
    return value if key == "ratio" else 2.0 * math.pi / value


@dataclass(frozen=True)
class DriveSizing:
    """One leg's drive over the motions.

    Attributes
    ----------
    leg : str
    drive : paradyn.drive.LegDrive
        Its drive, ``[drive]``'s values where the leg sets none; the sized
        ratio or lead in place of ``"size"``.
    ratio : float
        ``N``: motor rad per crank rad, or per m of stroke.
    sized : bool
        Whether the ratio or lead was picked here.
    peak_torque, rms_torque : float
        The motor's torque (N m): its largest ``|τ_m|``, and its RMS over time.
    peak_speed, rms_speed : float
        The motor's speed (rad/s).
    peak_power : float
        The largest power the motor gives, ``τ_m ω_m`` (W).
    peak_regenerated_power : float
        The largest power the load gives back to the motor (W, >= 0).
    regenerated_energy : float
        What the load gives back over the motions (J, >= 0).
    """

    leg: str
    drive: LegDrive
    ratio: float
    sized: bool
    peak_torque: float
    rms_torque: float
    peak_speed: float
    rms_speed: float
    peak_power: float
    peak_regenerated_power: float
    regenerated_energy: float

    @property
    def margins(self) -> dict[str, float]:
        """Each rating over what the motions ask, less 1 (``rms_torque``:
        rated torque over RMS torque...); negative: the motor falls short."""
        d = self.drive
        rated_speed = d.max_speed if d.rated_speed is None else d.rated_speed
        return {"rms_torque": d.rated_torque / self.rms_torque - 1.0 if self.rms_torque else math.inf,
                "peak_torque": d.peak_torque / self.peak_torque - 1.0 if self.peak_torque else math.inf,
                "rms_speed": rated_speed / self.rms_speed - 1.0 if self.rms_speed else math.inf,
                "peak_speed": d.max_speed / self.peak_speed - 1.0 if self.peak_speed else math.inf}

    @property
    def problems(self) -> tuple[str, ...]:
        """What the motor falls short of, as phrases; () if nothing."""
        words = {"rms_torque": "RMS torque", "peak_torque": "peak torque", "rms_speed": "RMS speed",
                 "peak_speed": "peak speed"}
        return tuple(f"{words[name]} beyond the motor's rating ({margin:+.1%})"
                     for name, margin in self.margins.items() if margin < 0.0)


def load_torque(force, rate, efficiency):
    """``N`` times the load's share of ``τ_m``: ``f / η`` while the motor
    drives the load, ``f η`` while the load drives it (module docstring)."""
    return np.where(force * rate >= 0.0, force / efficiency, force * efficiency)


def motor_torque(ratio, efficiency, rotor_inertia, force, rate, accel):
    """``τ_m`` (module docstring) of per-sample arrays."""
    return load_torque(force, rate, efficiency) / ratio + rotor_inertia * ratio * accel


def size_drives(robot, drive, runs, own=None) -> list[DriveSizing]:
    """Every leg's drive over the motions.

    Parameters
    ----------
    robot : Robot
    drive : paradyn.drive.Drive
        The config's ``[drive]`` table.
    runs : sequence of Results
        Of :meth:`paradyn.Robot.run` (``t``, ``force``, ``stroke_rate``, ``stroke_accel``).
    own : sequence of paradyn.drive.LegDrive, optional
        Each leg's own ``drive`` table (a family member's).

    Raises
    ------
    ConfigError
        Naming the key a leg's transmission lacks, or a leg whose motion
        gives no ratio to size.
    """
    own = own or [LegDrive()] * len(robot.legs)
    out = []
    for i, (leg, joint) in enumerate(zip(robot.legs, robot.actuator_joints)):
        resolved = drive.for_leg(own[i])
        key, what = TRANSMISSION[joint]
        value = getattr(resolved, key)
        if value is None:
            raise ConfigError(f"drive.{key}: required for leg {leg}, whose motor turns {what} (or "
                              f"leg.{leg}.drive.{key})")
        force, rate, accel = ([r[name][:, i] for r in runs] for name in ("force", "stroke_rate", "stroke_accel"))
        eta, inertia = resolved.efficiency, resolved.rotor_inertia
        sized = value == SIZE_IT
        if sized:
            n = _least_rms_ratio(runs, force, rate, accel, eta, inertia, resolved.max_speed)
            if not math.isfinite(n):
                raise ConfigError(f"leg {leg}: drive.{key} = \"{SIZE_IT}\": its motions neither move it nor accelerate "
                                  "the rotor, which sets no ratio")
            resolved = replace(resolved, **{key: float(n if key == "ratio" else 2.0 * math.pi / n)})
        else:
            n = ratio_of(key, value)
        torque = [motor_torque(n, eta, inertia, f, v, a) for f, v, a in zip(force, rate, accel)]
        speed = [n * v for v in rate]
        power = [t * w for t, w in zip(torque, speed)]
        given = [np.minimum(p, 0.0) for p in power]
        out.append(DriveSizing(
            leg=leg, drive=resolved, ratio=n, sized=sized,
            peak_torque=float(max(np.abs(t).max() for t in torque)),
            rms_torque=math.sqrt(time_mean(runs, [t * t for t in torque])),
            peak_speed=float(max(np.abs(w).max() for w in speed)),
            rms_speed=math.sqrt(time_mean(runs, [w * w for w in speed])),
            peak_power=float(max(max(p.max(), 0.0) for p in power)),
            peak_regenerated_power=float(max(-g.min() for g in given)),
            regenerated_energy=-time_integral(runs, given)))
    return out


def _least_rms_ratio(runs, force, rate, accel, efficiency, inertia, max_speed):
    """``N`` of least RMS motor torque, at most ``max_speed / max |λ̇|`` (module docstring)."""
    load = [load_torque(f, v, efficiency) for f, v in zip(force, rate)]
    rotor = [inertia * a for a in accel]
    a, c = time_mean(runs, [x * x for x in load]), time_mean(runs, [x * x for x in rotor])
    best = (a / c) ** 0.25 if c > 0.0 else math.inf
    fastest = max(np.abs(v).max() for v in rate)
    return min(best, max_speed / fastest if fastest > 0.0 else math.inf)
