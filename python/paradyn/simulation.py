"""Forward dynamics in time: what the robot does under given forces or a
controller (:meth:`paradyn.Robot.simulate`).

The state is the coordinates ``q`` and their rates: the legs follow from
them exactly, so no loop can come apart or drift, whatever the integrator.
Two integrators:

- ``"rk4"``: the classical Runge-Kutta method at the fixed step of `t`, in
  the C++ core: the forces of an array linear over each step, a
  controller's held over each step (a digital controller's zero-order
  hold). Controllers run only with it, at that rate.
- ``"adaptive"``: scipy's ``solve_ivp`` (DOP853, ``rtol=1e-10``,
  ``atol=1e-12``) with the forces of a callable, or linear in time between
  the samples of an array.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from .arrays import check_finite, real_array, thread_count
from .control import CONTROLLERS, Sensor
from .errors import LimitError, MotionError, from_status

INTEGRATORS = ("rk4", "adaptive")


@dataclass(frozen=True)
class Simulation:
    """A simulated run: the states at the times asked, and the forces.

    Attributes
    ----------
    t : ndarray, shape (N,)
        s.
    q, qd, qdd : ndarray, shape (N, k)
        The coordinates, their rates and accelerations.
    force : ndarray, shape (N, n)
        The actuator forces at each time (N); under a controller, held over
        the step that starts there.
    energy : ndarray, shape (N,)
        Kinetic plus potential energy (J).
    kinetic_energy : ndarray, shape (N,)
        J.
    stopped : str or None
        Why the run stopped before the end (a singular pose, a joint limit),
        with ``on_stop="return"``; the arrays then end there.
    coordinates, legs : tuple of str
        The robot's.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    force: np.ndarray
    energy: np.ndarray
    kinetic_energy: np.ndarray
    stopped: str | None
    coordinates: tuple
    legs: tuple

    @property
    def energy_drift(self) -> float:
        """``energy[-1] - energy[0]`` (J): zero for an unforced frictionless
        run, but for the integrator's error."""
        return float(self.energy[-1] - self.energy[0])


def simulate(robot, t, force=None, *, q0=None, qd0=None, integrator="rk4", sensor=None, limits=None,
             on_stop="raise", threads=None) -> Simulation:
    """See :meth:`paradyn.Robot.simulate`."""
    t = real_array("t", t)
    if t.ndim != 1 or len(t) < 2:
        raise MotionError(f"t: expected shape (N,) with N >= 2, got {t.shape}")
    check_finite("t", t)
    if np.any(np.diff(t) <= 0):
        raise MotionError("t: times must be strictly increasing")
    if integrator not in INTEGRATORS:
        raise ValueError(f"integrator: expected one of {', '.join(INTEGRATORS)}, got {integrator!r}")
    if on_stop not in ("raise", "return"):
        raise ValueError(f'on_stop: expected "raise" or "return", got {on_stop!r}')
    k, n = len(robot.coordinates), len(robot.legs)
    controller = force if isinstance(force, CONTROLLERS) else None
    q0 = _vector("q0", controller.reference.q[0] if q0 is None and controller else robot.home if q0 is None else q0, k)
    qd0 = _vector("qd0", controller.reference.qd[0] if qd0 is None and controller else
                  np.zeros(k) if qd0 is None else qd0, k)
    if integrator == "rk4" or controller is not None:
        if integrator != "rk4":
            raise ValueError("integrator: a controller runs with the fixed-step \"rk4\" only")
        q, qd, applied, failure = _fixed_step(robot, t, force, controller, q0, qd0, sensor or Sensor(), n, k)
    else:
        if sensor is not None:
            raise ValueError("sensor: a sensor feeds a controller; give one of paradyn.control's")
        q, qd, applied, failure = _adaptive(robot, t, force, q0, qd0, n, k)
    steps = len(q)
    out = _core.dynamics_batch(robot.model, q, qd, np.ascontiguousarray(applied), thread_count(threads))
    qdd = out["qdd"]
    energy = robot.evaluate(q, qd, np.nan_to_num(qdd), t[:steps], outputs=("kinetic_energy", "potential_energy"),
                            check=False, threads=threads)
    status, stopped = failure or (None, None)  # the core's status of a failing step, and where
    if limits is not None and limits.checked:
        checked = robot.evaluate(q, qd, np.nan_to_num(qdd), t[:steps], limits=limits, outputs=("stroke",),
                                 check=False, threads=threads)
        records = checked.limit_report.records()
        if records:  # the first sample past a limit, if before the failure
            limit, leg, _, first, value, _, _ = min(records, key=lambda r: r[3])
            leg_name = None if limit == "platform_tilt_max" else robot.legs[leg]
            stopped = (f"t = {t[first]:.6g} s (sample {first})" + (f", leg {leg_name}" if leg_name else "")
                       + f": {limit.replace('_max', '').replace('_min', '').replace('_', ' ')} {value:.6g} past "
                       f"limits.{limit} = {getattr(limits, limit):g}")
            steps, status = first + 1, None
    if stopped is not None and on_stop == "raise":
        message = f"simulation stopped: {stopped}"
        raise LimitError(message) if status is None else from_status(status, message)
    kinetic = energy["kinetic_energy"][:steps]
    return Simulation(t=t[:steps], q=q[:steps], qd=qd[:steps], qdd=qdd[:steps], force=applied[:steps],
                      energy=kinetic + energy["potential_energy"][:steps], kinetic_energy=kinetic, stopped=stopped,
                      coordinates=robot.coordinates, legs=robot.legs)


def _vector(name, value, k):
    array = real_array(name, value).reshape(-1)
    if array.shape != (k,):
        raise MotionError(f"{name}: expected shape ({k},), got {np.shape(value)}")
    check_finite(name, array)
    return array


def _forces_at(robot, t, force, n):
    """The forces of an array (N, n) or a callable at each of `t`; None: zero."""
    if force is None:
        return np.zeros((len(t), n))
    if callable(force):
        return None
    forces = real_array("force", force)
    if forces.shape != (len(t), n):
        raise MotionError(f"force: expected shape ({len(t)}, {n}) (one force per leg at each time), got "
                          f"{forces.shape}")
    check_finite("force", forces)
    return forces


def _fixed_step(robot, t, force, controller, q0, qd0, sensor, n, k):
    steps = np.diff(t)
    dt = float(steps[0])
    if np.abs(steps - dt).max() > 1e-9 * max(1.0, abs(t[-1])):
        raise MotionError("t: \"rk4\" needs equally spaced times (the step of a fixed-step integrator)")
    kinds = robot.joint_types
    position_noise = np.array([sensor.angle_noise if kind == "revolute" else sensor.position_noise
                               for kind in kinds])
    velocity_noise = np.array([sensor.angular_velocity_noise if kind == "revolute" else sensor.velocity_noise
                               for kind in kinds])
    delay = int(round(sensor.delay / dt))
    empty = np.zeros((0, k))
    if controller is not None:
        reference = controller.reference
        if reference.names != robot.coordinates:
            raise MotionError(f"reference: its coordinates ({', '.join(reference.names)}) are not the robot's")
        if len(reference.t) != len(t) or np.abs(reference.t - t).max() > 1e-12 * max(1.0, abs(t[-1])):
            raise MotionError("reference: expected samples at the simulation's times t")
        model = (controller.model or robot).model
        gains = _core.ControlGains(controller.bandwidth, controller.damping)
        out = _core.simulate(robot.model, model, controller.kind, gains, dt, np.zeros((0, n)), reference.q[:-1].copy(),
                             reference.qd[:-1].copy(), reference.qdd[:-1].copy(), q0, qd0, position_noise,
                             velocity_noise, delay, sensor.seed)
    elif callable(force):
        return _fixed_step_callable(robot, t, force, q0, qd0, dt, n, k)
    else:
        forces = _forces_at(robot, t, force, n)
        gains = _core.ControlGains(1.0, 1.0)
        out = _core.simulate(robot.model, robot.model, "open_loop", gains, dt, np.ascontiguousarray(forces),
                             empty, empty, empty, q0, qd0, position_noise, velocity_noise, delay, sensor.seed)
    q, qd, applied = out["q"], out["qd"], out["force"]
    failure = None
    if out["failed_step"] >= 0:
        s = int(out["failed_step"])
        leg = f", leg {out['leg']}" if out["leg"] else ""
        failure = (out["status"], f"t = {t[s]:.6g} s (sample {s}){leg}: {_core.describe_status(out['status'])}")
        q, qd, applied = q[:s + 1], qd[:s + 1], applied[:s]
    if controller is None:
        # Open loop: the forces given (linear over each step), up to the failure.
        return q, qd, forces[:len(q)], failure
    # Under a controller: held over each step; at the last sample, the one
    # that would start the next step.
    last = applied[-1:] if len(applied) else np.zeros((1, n))
    return q, qd, np.concatenate([applied, last]), failure


def _fixed_step_callable(robot, t, force, q0, qd0, dt, n, k):
    q = np.empty((len(t), k))
    qd = np.empty((len(t), k))
    applied = np.empty((len(t), n))
    q[0], qd[0] = q0, qd0
    gains = _core.ControlGains(1.0, 1.0)
    empty = np.zeros((0, k))
    zeros = np.zeros(k)
    for s in range(len(t)):
        applied[s] = _callable_force(force, t[s], q[s], qd[s], n)
        if s + 1 == len(t):
            break
        out = _core.simulate(robot.model, robot.model, "open_loop", gains, dt, applied[[s, s]], empty, empty,
                             empty, q[s], qd[s], zeros, zeros, 0, 0)
        if out["failed_step"] >= 0:
            leg = f", leg {out['leg']}" if out["leg"] else ""
            return q[:s + 1], qd[:s + 1], applied[:s + 1], (f"t = {t[s]:.6g} s (sample {s}){leg}: "
                                                           f"{_core.describe_status(out['status'])}")
        q[s + 1], qd[s + 1] = out["q"][1], out["qd"][1]
    return q, qd, applied, None


def _callable_force(force, t, q, qd, n):
    value = np.asarray(force(t, q.copy(), qd.copy()), dtype=np.float64).reshape(-1)
    if value.shape != (n,) or not np.isfinite(value).all():
        raise MotionError(f"force({t:.6g} s, q, qd): expected {n} finite forces, got {value!r}")
    return value


def _adaptive(robot, t, force, q0, qd0, n, k):
    from scipy.integrate import solve_ivp

    forces = _forces_at(robot, t, force, n)

    def applied(time, q, qd):
        if forces is None:
            return _callable_force(force, time, q, qd, n)
        return np.array([np.interp(time, t, forces[:, i]) for i in range(n)])

    failure = []

    def slope(time, state):
        q, qd = state[:k], state[k:]
        qdd, status = _core.forward_dynamics_one(robot.model, np.ascontiguousarray(q), np.ascontiguousarray(qd),
                                                 np.ascontiguousarray(applied(time, q, qd)))
        if status != 0:
            failure.append((status, f"t = {time:.6g} s: {_core.describe_status(status)}"))
            raise _Stop
        return np.concatenate([qd, qdd])

    try:
        solution = solve_ivp(slope, (t[0], t[-1]), np.concatenate([q0, qd0]), method="DOP853", t_eval=t,
                             rtol=1e-10, atol=1e-12)
        states = solution.y.T
    except _Stop:
        # The samples up to the failure, from a run that stops just before it.
        states = _up_to_failure(slope, t, q0, qd0, k)
    q, qd = states[:, :k].copy(), states[:, k:].copy()
    forces_out = np.array([applied(time, q[s], qd[s]) for s, time in enumerate(t[:len(q)])])
    return q, qd, forces_out, (failure[0] if failure else None)


class _Stop(Exception):
    """The forward dynamics failed inside solve_ivp."""


def _up_to_failure(slope, t, q0, qd0, k):
    from scipy.integrate import solve_ivp

    states = [np.concatenate([q0, qd0])]
    for s in range(len(t) - 1):
        try:
            step = solve_ivp(slope, (t[s], t[s + 1]), states[-1], method="DOP853", rtol=1e-10, atol=1e-12)
        except _Stop:
            break
        states.append(step.y[:, -1])
    return np.array(states)
