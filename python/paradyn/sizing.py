"""Sizing the hydraulic legs for their motions: cylinders of the ISO 3320
series, pressures, flows and powers, the valve and the pump; and the robot's
natural frequencies on its oil columns (docs/actuators.md has the formulas,
their sources and a worked example)::

    config = paradyn.load_config("robot.toml")          # with an [actuator] table
    robot = paradyn.Robot.from_config(config)
    runs = [robot.run(motion)]
    sizing = size_legs(robot, config, runs)
    vibration = natural_frequencies(robot, sizing.cylinders(), config.actuator.bulk_modulus, runs[0]["q"])

The catalogue's choice is here: the smallest standard bore, then the
smallest standard rod, that holds the peak forces with the margin and does
not buckle. The per-sample mechanics (the oil columns' stiffness ``k_i``,
``K = J^T diag(k) J`` and ``K v = omega^2 M v``) is the C++ core's.

Forces are positive when they push, extending the leg (the stroke grows);
the cap side then drives and the rod side returns.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _core
from .actuator import SIZE_IT, Actuator
from .arrays import ROUND_OFF, thread_count
from .errors import ConfigError, PoseError, from_status
from .schema import LEGS
from .unit_slips import diameter_slip, pressure_slip

ISO_3320_BORES = tuple(mm / 1000 for mm in (8, 10, 12, 16, 20, 25, 32, 40, 50, 63, 80, 90, 100, 110, 125, 140,
                                            160, 180, 200, 220, 250, 280, 320, 360, 400, 450, 500))
"""Cylinder bores of ISO 3320 (m), its second choices (90, 110, 140... mm) included."""

ISO_3320_RODS = tuple(mm / 1000 for mm in (4, 5, 6, 8, 10, 12, 14, 16, 18, 20, 22, 25, 28, 32, 36, 40, 45, 50,
                                           56, 63, 70, 80, 90, 100, 110, 125, 140, 160, 180, 200, 220, 250, 280,
                                           320, 360))
"""Piston rod diameters of ISO 3320 (m)."""

MAX_AREA_RATIO = 5.0
"""The largest area ratio ``phi = A1 / A2`` of ISO 3320: a sized rod leaves
at least a fifth of the piston's area as the annulus."""

END_CONDITION = "both ends pivoted (Euler's case 2, buckling length = the leg's length)"
"""How Euler's buckling load is taken: a UPS leg hangs between its Hooke and
ball joints; a PUS slider's rod between its cylinder and the slider."""


def circle_area(diameter):
    """``pi d^2 / 4`` (m^2)."""
    return math.pi * diameter * diameter / 4.0


def euler_load(rod, length, modulus):
    """Euler's buckling load ``pi^2 E I / L^2`` of a solid round rod,
    ``I = pi d^4 / 64``, both ends pivoted (N)."""
    return math.pi ** 2 * modulus * math.pi * rod ** 4 / 64.0 / length ** 2


@dataclass(frozen=True)
class Demand:
    """What the motions ask of one leg: its peak forces and its stroke.

    Attributes
    ----------
    push, pull : float
        Peak force extending and retracting the leg, both >= 0 (N).
    stroke_min, stroke_max : float
        The cylinder's ends (m): ``[limits]``'s when set, else the motions'.
    buckling_length : float
        The length of the extended leg that may buckle (m).
    """

    push: float
    pull: float
    stroke_min: float
    stroke_max: float
    buckling_length: float


@dataclass(frozen=True)
class LegSizing:
    """One leg's cylinder and what it does over the motions (SI units).

    Attributes
    ----------
    leg : str
    bore, rod : float
        Diameters (m); `sized` says which were picked from ISO 3320.
    sized : tuple of str
        ``("bore", "rod")``, the part of it that was sized, or ``()``.
    area_cap, area_rod : float
        ``A1 = pi D^2 / 4``, ``A2 = pi (D^2 - d^2) / 4`` (m^2).
    demand : Demand
    stall_push, stall_pull : float
        ``p_s A1 - p_r A2`` and ``p_s A2 - p_r A1``, held still (N).
    cap_pressure, rod_pressure : float
        The driving chamber's pressure at the peak push and pull (Pa).
    buckling_load : float
        Euler's, of the rod over the buckling length (N).
    peak_speed : float
        Largest ``|stroke rate|`` (m/s).
    peak_cap_flow, mean_cap_flow, peak_rod_flow, mean_rod_flow : float
        ``A1 |v|`` and ``A2 |v|`` (m^3/s); means over the motions' time.
    peak_supply_flow, mean_supply_flow : float
        What the leg draws from the supply: ``A1 v`` extending, ``A2 |v|``
        retracting (m^3/s).
    peak_hydraulic_power, mean_hydraulic_power : float
        ``(p_s - p_r)`` times the supply flow (W).
    peak_mechanical_power, mean_mechanical_power : float
        Largest ``|f v|`` and the mean of ``f v`` (W; 0 when it is round-off
        beside the peak).
    valve_flow : float
        The rated flow (at ``valve_rated_drop``) of the smallest valve that
        passes the peak cap flow with ``p_v`` across it (m^3/s).
    valve_rated_flow : float or None
        The valve's, as set.
    dead_volume_cap, dead_volume_rod : float
        m^3, as the config sets them.
    stiffness_min, stiffness_max : float
        The oil column's ``k`` over the motions (N/m).
    problems : tuple of str
        What a given bore or rod, or the valve, fails to do.
    """

    leg: str
    bore: float
    rod: float
    sized: tuple
    area_cap: float
    area_rod: float
    demand: Demand
    stall_push: float
    stall_pull: float
    cap_pressure: float
    rod_pressure: float
    buckling_load: float
    peak_speed: float
    peak_cap_flow: float
    mean_cap_flow: float
    peak_rod_flow: float
    mean_rod_flow: float
    peak_supply_flow: float
    mean_supply_flow: float
    peak_hydraulic_power: float
    mean_hydraulic_power: float
    peak_mechanical_power: float
    mean_mechanical_power: float
    valve_flow: float
    valve_rated_flow: float | None
    dead_volume_cap: float
    dead_volume_rod: float
    stiffness_min: float
    stiffness_max: float
    problems: tuple


@dataclass(frozen=True)
class Sizing:
    """The legs' cylinders, the pump and the oil.

    Attributes
    ----------
    legs : tuple of LegSizing
        In the robot's order.
    actuator : paradyn.actuator.Actuator
        The ``[actuator]`` table sized with.
    pump_flow : float
        The peak of the legs' summed supply flow: the pump that covers it
        without an accumulator (m^3/s).
    pump_mean_flow : float
        Its mean over the motions' time: with an accumulator (m^3/s).
    pump_power : float
        ``p_s`` times `pump_flow` (W).
    strokes_from : str
        ``"limits"`` (``stroke_min`` and ``stroke_max`` set) or ``"motions"``.
    """

    legs: tuple
    actuator: Actuator
    pump_flow: float
    pump_mean_flow: float
    pump_power: float
    strokes_from: str

    def cylinders(self):
        """The legs' cylinders for the core (``_core.Cylinder``), in order."""
        return [_cylinder(leg.area_cap, leg.area_rod, leg.dead_volume_cap, leg.dead_volume_rod, leg.demand)
                for leg in self.legs]


def _cylinder(area_cap, area_rod, dead_volume_cap, dead_volume_rod, demand):
    c = _core.Cylinder()
    c.area_cap, c.area_rod = area_cap, area_rod
    c.dead_volume_cap, c.dead_volume_rod = dead_volume_cap, dead_volume_rod
    c.stroke_min, c.stroke_max = demand.stroke_min, demand.stroke_max
    return c


def leg_actuators(config):
    """Each leg's cylinder and valve in a config (:class:`paradyn.actuator.LegActuator`,
    no None but ``valve_rated_flow`` when unset): a family member's leg's own
    values, the rest the ``[actuator]`` table's."""
    if config.mechanism is None:
        return [config.actuator.for_leg()] * len(LEGS)
    return [config.actuator.for_leg(leg.actuator) for leg in config.mechanism.legs]


def require_cylinders(robot):
    """ConfigError naming the first leg without a hydraulic cylinder to size (a RUS leg's motor)."""
    for leg, kind in zip(robot.legs, robot.leg_kinds):
        if BUCKLING_LENGTH[kind] is None:
            raise ConfigError(f"leg {leg}: a {kind} leg has no hydraulic cylinder: give a [drive] table to size "
                              "its motor (docs/actuators.md)")


def demands(robot, runs, limits):
    """Each leg's :class:`Demand` over the motions' results.

    Parameters
    ----------
    robot : Robot
    runs : sequence of Results
        Of :meth:`paradyn.Robot.run`, one per motion.
    limits : paradyn.Limits
        Its ``stroke_min`` and ``stroke_max``, when both set, are the
        cylinders' ends; else each leg's range over the motions.

    Returns
    -------
    list of Demand
    """
    require_cylinders(robot)
    force = np.concatenate([r["force"] for r in runs])
    stroke = np.concatenate([r["stroke"] for r in runs])
    from_limits = limits.stroke_min is not None and limits.stroke_max is not None
    out = []
    for i, (leg, kind) in enumerate(zip(robot.legs, robot.leg_kinds)):
        low, high = (limits.stroke_min, limits.stroke_max) if from_limits else (stroke[:, i].min(), stroke[:, i].max())
        if not high > low:
            raise ConfigError(f"leg {leg}: its stroke does not change over the motions: set limits.stroke_min and "
                              "limits.stroke_max, the cylinder's ends")
        length = BUCKLING_LENGTH[kind](robot.model.leg(i).parameters, low, high)
        out.append(Demand(push=max(float(force[:, i].max()), 0.0), pull=max(float(-force[:, i].min()), 0.0),
                          stroke_min=float(low), stroke_max=float(high), buckling_length=float(length)))
    return out


def cylinder_problems(actuator, own, demand, bore, rod):
    """What the cylinder (bore, rod) fails to do for `demand`, as phrases; () if nothing."""
    p_s, p_r, p_v = actuator.supply_pressure, actuator.return_pressure, actuator.valve_pressure_used
    a1, a2 = circle_area(bore), circle_area(bore) - circle_area(rod)
    want = 1.0 + own.margin
    stall_push, stall_pull = p_s * a1 - p_r * a2, p_s * a2 - p_r * a1
    problems = []
    if stall_push < want * demand.push:
        problems.append(f"stall push {stall_push:.4g} N < (1 + margin) x peak push {want * demand.push:.4g} N")
    if stall_pull < want * demand.pull:
        problems.append(f"stall pull {stall_pull:.4g} N < (1 + margin) x peak pull {want * demand.pull:.4g} N")
    if (demand.push + p_r * a2) / a1 > p_s - p_v:
        problems.append(f"the peak push needs {(demand.push + p_r * a2) / a1:.4g} Pa on the cap side, above "
                        f"p_s - p_v = {p_s - p_v:.4g} Pa")
    if (demand.pull + p_r * a1) / a2 > p_s - p_v:
        problems.append(f"the peak pull needs {(demand.pull + p_r * a1) / a2:.4g} Pa on the rod side, above "
                        f"p_s - p_v = {p_s - p_v:.4g} Pa")
    load = euler_load(rod, demand.buckling_length, actuator.rod_modulus)
    if load < actuator.buckling_safety * max(stall_push, 0.0):
        problems.append(f"Euler's buckling load {load:.4g} N < buckling_safety x stall push "
                        f"{actuator.buckling_safety * stall_push:.4g} N")
    return tuple(problems)


def choose_cylinder(actuator, own, demand, leg="A"):
    """The bore and rod: as given, else the smallest ISO 3320 bore, then the
    smallest ISO 3320 rod (with an area ratio up to :data:`MAX_AREA_RATIO`),
    with no problem (:func:`cylinder_problems`).

    Returns
    -------
    bore, rod : float
        m.
    sized : tuple of str
        Which of ``"bore"``, ``"rod"`` were picked.

    Raises
    ------
    ConfigError
        When no standard size does, naming the leg and the key to change.
    """
    bores = ISO_3320_BORES if own.bore == SIZE_IT else (own.bore,)
    sized = tuple(name for name in ("bore", "rod") if getattr(own, name) == SIZE_IT)
    if not sized:
        return own.bore, own.rod, sized
    for bore in bores:
        if own.rod != SIZE_IT:
            rods = [own.rod] if own.rod < bore else []
        else:
            rods = [d for d in ISO_3320_RODS if bore * bore <= MAX_AREA_RATIO * (bore * bore - d * d)]
        for rod in rods:
            if not cylinder_problems(actuator, own, demand, bore, rod):
                return bore, rod, sized
    given = f" with the bore {own.bore:g} m" if own.bore != SIZE_IT else ""
    raise ConfigError(f"actuator.{sized[0]}: leg {leg}: no ISO 3320 size{given} holds the peak push "
                      f"{demand.push:.4g} N and pull {demand.pull:.4g} N with the margin and without buckling "
                      f"over {demand.buckling_length:.4g} m (raise actuator.supply_pressure)")


def _refuse_unit_slips(robot, config, owns, needs):
    """A ConfigError for a value far outside the robot's scale (:mod:`paradyn.unit_slips`):
    a pressure below a bar, a bore or rod wider than the leg is long."""
    actuator = config.actuator
    pressures = [("actuator.supply_pressure", actuator.supply_pressure), ("actuator.bulk_modulus", actuator.bulk_modulus)]
    if actuator.valve_pressure is not None:
        pressures.append(("actuator.valve_pressure", actuator.valve_pressure))
    own_tables = [None] * len(owns) if config.mechanism is None else [leg.actuator for leg in config.mechanism.legs]
    for leg, own, own_table, demand in zip(robot.legs, owns, own_tables, needs):
        def key(name):
            return f"leg.{leg}.actuator.{name}" if getattr(own_table, name, None) is not None else f"actuator.{name}"

        pressures.append((key("valve_rated_drop"), own.valve_rated_drop))
        reach = max(demand.buckling_length, robot.model.characteristic_length)
        for name in ("bore", "rod"):
            value = getattr(own, name)
            problem = None if value == SIZE_IT else diameter_slip(key(name), value, reach)
            if problem:
                raise ConfigError(problem)
    for name, value in pressures:
        problem = pressure_slip(name, value)
        if problem:
            raise ConfigError(problem)


def _net(mean, peak):
    """A mean power, 0 when it is round-off beside the peak (a motion that
    returns to its start gives back what it took)."""
    return 0.0 if abs(mean) <= ROUND_OFF * float(peak) else mean


def time_integral(runs, values):
    """The integral over the motions' time of per-sample `values` (one array
    per run), by the trapezoidal rule."""
    return sum(float(np.sum((v[1:] + v[:-1]) * np.diff(r["t"]))) / 2 for r, v in zip(runs, values))


def time_mean(runs, values):
    """The mean over the motions' total time of per-sample `values` (one
    array per run), by the trapezoidal rule; the plain mean if no time passes."""
    total = sum(float(r["t"][-1] - r["t"][0]) for r in runs)
    if total > 0:
        return time_integral(runs, values) / total
    return float(np.mean(np.concatenate(values)))


def size_legs(robot, config, runs, *, labels=None, threads=None) -> Sizing:
    """Size every leg's cylinder and valve, and the pump, for the motions.

    Parameters
    ----------
    robot : Robot
        The config's.
    config : paradyn.Config
        With an ``[actuator]`` table (and the legs' own ``actuator`` tables);
        its ``[limits]`` stroke limits, when both set, are the cylinders' ends.
    runs : sequence of Results
        Of :meth:`paradyn.Robot.run`, one per motion (uses ``t``, ``q``,
        ``force``, ``stroke``, ``stroke_rate``, ``power``).
    labels : sequence of str, optional
        The motions' names, which a PoseError about a sample starts with.
    threads : int, optional
        For the natural frequencies (default all cores).

    Returns
    -------
    Sizing

    Raises
    ------
    ConfigError
        When no standard size holds a leg's forces, or a stroke does not change.
    PoseError
        When a motion's sample leaves a cylinder's stroke (naming both).
    """
    actuator, limits = config.actuator, config.limits
    p_s, p_r = actuator.supply_pressure, actuator.return_pressure
    owns, needs = leg_actuators(config), demands(robot, runs, limits)
    _refuse_unit_slips(robot, config, owns, needs)
    picked = [choose_cylinder(actuator, own, demand, leg) for leg, own, demand in zip(robot.legs, owns, needs)]
    cylinders = [_cylinder(circle_area(bore), circle_area(bore) - circle_area(rod), own.dead_volume_cap,
                           own.dead_volume_rod, demand) for (bore, rod, _), own, demand in zip(picked, owns, needs)]
    stiffness = []
    for m, r in enumerate(runs):
        try:
            stiffness.append(natural_frequencies(robot, cylinders, actuator.bulk_modulus, r["q"],
                                                 threads=threads)["leg_stiffness"])
        except PoseError as error:
            raise type(error)(f"{labels[m]}: {error}" if labels else str(error)) from None
    stiffness = np.concatenate(stiffness)
    legs = []
    supply = [np.zeros(len(r["t"])) for r in runs]  # the pump's flow, summed over the legs
    for i, (leg, own, demand, (bore, rod, sized), cylinder) in enumerate(zip(robot.legs, owns, needs, picked,
                                                                             cylinders)):
        a1, a2 = cylinder.area_cap, cylinder.area_rod
        speed = [np.abs(r["stroke_rate"][:, i]) for r in runs]
        drawn = [np.where(r["stroke_rate"][:, i] > 0, a1, a2) * v for r, v in zip(runs, speed)]
        for total, flow in zip(supply, drawn):
            total += flow
        power = [r["power"][:, i] for r in runs]
        peak_speed = float(max(v.max() for v in speed))
        legs.append(LegSizing(
            leg=leg, bore=bore, rod=rod, sized=sized, area_cap=a1, area_rod=a2, demand=demand,
            stall_push=p_s * a1 - p_r * a2, stall_pull=p_s * a2 - p_r * a1,
            cap_pressure=(demand.push + p_r * a2) / a1, rod_pressure=(demand.pull + p_r * a1) / a2,
            buckling_load=euler_load(rod, demand.buckling_length, actuator.rod_modulus),
            peak_speed=peak_speed,
            peak_cap_flow=a1 * peak_speed, mean_cap_flow=a1 * time_mean(runs, speed),
            peak_rod_flow=a2 * peak_speed, mean_rod_flow=a2 * time_mean(runs, speed),
            peak_supply_flow=float(max(f.max() for f in drawn)), mean_supply_flow=time_mean(runs, drawn),
            peak_hydraulic_power=(p_s - p_r) * float(max(f.max() for f in drawn)),
            mean_hydraulic_power=(p_s - p_r) * time_mean(runs, drawn),
            peak_mechanical_power=float(max(np.abs(p).max() for p in power)),
            mean_mechanical_power=_net(time_mean(runs, power), max(np.abs(p).max() for p in power)),
            valve_flow=a1 * peak_speed * math.sqrt(own.valve_rated_drop / actuator.valve_pressure_used),
            valve_rated_flow=own.valve_rated_flow, dead_volume_cap=own.dead_volume_cap,
            dead_volume_rod=own.dead_volume_rod,
            stiffness_min=float(stiffness[:, i].min()), stiffness_max=float(stiffness[:, i].max()),
            problems=cylinder_problems(actuator, own, demand, bore, rod) + _valve_problem(own, a1 * peak_speed, actuator),
        ))
    pump_flow = float(max(f.max() for f in supply))
    strokes_from = "limits" if limits.stroke_min is not None and limits.stroke_max is not None else "motions"
    return Sizing(tuple(legs), actuator, pump_flow, time_mean(runs, supply), p_s * pump_flow, strokes_from)


def design_warnings(sizing, lowest_frequency, bandwidth):
    """What the design does not do, as lines: each leg's problems (a given
    bore, rod or valve too small) and a lowest natural frequency below
    ``bandwidth_factor`` times the motions' bandwidth (Hz)."""
    lines = [f"leg {leg.leg}: {problem}" for leg in sizing.legs for problem in leg.problems]
    factor = sizing.actuator.bandwidth_factor
    if lowest_frequency < factor * bandwidth:
        lines.append(f"the lowest natural frequency {lowest_frequency:.4g} Hz is within a factor {factor:g} of the "
                     f"motions' bandwidth {bandwidth:.4g} Hz (actuator.bandwidth_factor)")
    return lines


def _valve_problem(own, peak_flow, actuator):
    """The valve's problem, when it is set and passes less than `peak_flow` with ``p_v`` across it."""
    if own.valve_rated_flow is None:
        return ()
    passes = own.valve_rated_flow * math.sqrt(actuator.valve_pressure_used / own.valve_rated_drop)
    if passes >= peak_flow:
        return ()
    return (f"the valve passes {passes:.4g} m^3/s with p_v across it, below the peak cap flow {peak_flow:.4g} m^3/s",)


def natural_frequencies(robot, cylinders, bulk_modulus, q, *, check=True, threads=None):
    """The oil columns' stiffness, ``K`` and the natural frequencies and
    modes of N poses (the C++ core's, docs/actuators.md).

    Parameters
    ----------
    robot : Robot
    cylinders : sequence of _core.Cylinder
        One per leg (:meth:`Sizing.cylinders`).
    bulk_modulus : float
        Pa.
    q : array_like, shape (N, k)
        The poses.
    check : bool, optional
        True: a pose that cannot be evaluated (a stroke outside its
        cylinder, a singular pose) raises; False: its values are NaN.
    threads : int, optional
        Default all cores.

    Returns
    -------
    dict of str to numpy.ndarray
        ``leg_stiffness`` (N, n) N/m; ``stiffness`` (N, k, k), ``K`` in
        q's units; ``frequency`` (N, k) Hz, ascending; ``modes`` (N, k, k),
        column j the mode of frequency j, ``v^T M v = 1``.

    Raises
    ------
    PoseError, SingularityError
        With `check`, naming the first sample that fails (and its leg).
    """
    q = np.ascontiguousarray(q, dtype=np.float64).reshape(-1, len(robot.coordinates))
    out = _core.vibration_batch(robot.model, q, float(bulk_modulus), list(cylinders), thread_count(threads))
    failed = np.flatnonzero(out["status"] != 0)
    if check and failed.size:
        s = int(failed[0])
        status, leg = int(out["status"][s]), int(out["leg"][s])
        where = f"sample {s}" + (f", leg {robot.legs[leg]}" if leg >= 0 else "")
        reason = _core.describe_status(status)
        raise from_status(status, f"{where}: {reason}")
    return {key: out[key] for key in ("leg_stiffness", "stiffness", "frequency", "modes")}


BUCKLING_LENGTH = {
    "UPS": lambda own, low, high: own.closed_length + high,  # Hooke joint to ball joint at full extension
    "PUS": lambda own, low, high: high - low,                 # the rod out of its cylinder
    "RUS": None,                                              # a motor turning a crank: no cylinder
}
"""Leg kind -> the length its cylinder buckles over, from its parameters and
stroke range, or None for a kind without a cylinder; one entry per kind of
the core (tests/test_layout.py)."""


def motion_bandwidth(t, stroke_accel, energy=0.99):
    """The frequency below which `energy` of the motion's stroke
    accelerations lies (Hz): their power spectrum, summed over the legs,
    after removing each leg's mean, the samples resampled at their median
    step. 0 for a motion that does not accelerate.

    Parameters
    ----------
    t : array_like, shape (N,)
        s, increasing.
    stroke_accel : array_like, shape (N, n)
        m/s^2.
    energy : float, optional
        The fraction of the spectrum's energy, in (0, 1].
    """
    t = np.asarray(t, dtype=np.float64)
    accel = np.asarray(stroke_accel, dtype=np.float64).reshape(len(t), -1)
    if len(t) < 3:
        return 0.0
    step = float(np.median(np.diff(t)))
    grid = t[0] + step * np.arange(int(round((t[-1] - t[0]) / step)) + 1)
    sampled = np.column_stack([np.interp(grid, t, accel[:, i]) for i in range(accel.shape[1])])
    spectrum = (np.abs(np.fft.rfft(sampled - sampled.mean(axis=0), axis=0)) ** 2).sum(axis=1)
    if not spectrum.sum() > 0:
        return 0.0
    cumulative = np.cumsum(spectrum) / spectrum.sum()
    return float(np.fft.rfftfreq(len(grid), step)[np.searchsorted(cumulative, energy)])


@dataclass(frozen=True)
class FrequencyMap:
    """The lowest natural frequency over a grid of one or two coordinates,
    the others at home.

    Attributes
    ----------
    names : tuple of str
        The coordinates mapped.
    units : tuple of str
        Theirs, ``"m"`` or ``"rad"``.
    axes : tuple of numpy.ndarray
        Their values, one array per name.
    lowest : numpy.ndarray
        Shape of the axes' lengths: Hz; NaN where a stroke leaves its
        cylinder or the pose cannot be taken.
    at_home : tuple of str
        The coordinates not mapped, at home.
    """

    names: tuple
    units: tuple
    axes: tuple
    lowest: np.ndarray
    at_home: tuple


def frequency_map(robot, cylinders, bulk_modulus, axes, *, threads=None) -> FrequencyMap:
    """The lowest natural frequency over a grid.

    Parameters
    ----------
    robot : Robot
    cylinders : sequence of _core.Cylinder
    bulk_modulus : float
    axes : dict of str to array_like
        One or two coordinates by name -> their values; the others stay at
        :attr:`paradyn.Robot.home`.

    Returns
    -------
    FrequencyMap
    """
    names = tuple(axes)
    values = tuple(np.asarray(axes[name], dtype=np.float64) for name in names)
    mesh = np.meshgrid(*values, indexing="ij")
    q = np.tile(robot.home, (mesh[0].size, 1))
    for name, grid in zip(names, mesh):
        q[:, robot.coordinates.index(name)] = grid.ravel()
    lowest = natural_frequencies(robot, cylinders, bulk_modulus, q, check=False, threads=threads)["frequency"][:, 0]
    units = tuple("rad" if robot.joint_types[robot.coordinates.index(name)] == "revolute" else "m" for name in names)
    return FrequencyMap(names, units, values, lowest.reshape(mesh[0].shape),
                        tuple(name for name in robot.coordinates if name not in names))
