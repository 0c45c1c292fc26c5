"""Every key of a paradyn config file (TOML), in one list.

Each :class:`Key` gives its dotted path, its type, its unit, its default or
how the model derives it, and its meaning. The config reader
(:mod:`paradyn.io.config`), the robot's parameter names
(:data:`ROBOT_KEYS`), the report's parameter table and the key tables of
docs/config.md and docs/mechanisms.md all come from here.

A config describes one of two forms of robot:

- **the paper's robot** (:data:`PAPER`): Zhang & Staicu's 3-DOF robot, in the
  tables ``geometry``, ``passive_link``, ``cylinder``, ``piston`` and
  ``platform``; every key is optional and a file that sets nothing is the
  paper's example (section 4);
- **any member of the mechanism family** (:data:`FAMILY`): a passive chain of
  ``[[chain]]`` joints whose coordinates are ``q``, and ``[[leg]]`` actuated
  legs of kind UPS, PUS or RUS ending in ball joints.

Both take ``gravity``, ``[trajectory]``, ``[limits]`` and ``[actuator]``, the
hydraulic legs' supply, cylinders and valves (docs/actuators.md); a family
member's ``[[leg]]`` may override some of the latter in its own ``actuator``
inline table. SI units, angles in radians. The keys, by form and table:
"""

import dataclasses
import functools
import math
import textwrap
import types
from dataclasses import dataclass

from . import _core

COORDINATES = ("z", "alpha1", "alpha2")
"""The paper's robot's coordinates ``q``: the height of G (m), the passive
leg's Hooke joint angles (rad)."""

LEGS = ("A", "B", "C")
"""The paper's robot's active legs (actuators), in the order of every axis of length 3 that is "leg"."""

MAX_COORDINATES = _core.MAX_COORDINATES
"""The most coordinates a motion may have, and chain joints and legs a mechanism (the core's)."""

def name_problem(name, coordinate=True):
    """Why `name` cannot name a coordinate (or a leg), or None if it can:
    an identifier (the core's rule, ``_core.is_identifier``); a coordinate's
    is not ``t`` (the time column) and does not end in ``_dot`` or ``_ddot``
    (the names of its rates' columns).

    Parameters
    ----------
    name : object
        The candidate name.
    coordinate : bool, optional
        A coordinate's name (the default), or a leg's: an identifier only.

    Returns
    -------
    str or None
        A phrase such as ``"expected an identifier ([A-Za-z_][A-Za-z0-9_]*)"``.
    """
    if not isinstance(name, str) or not _core.is_identifier(name):
        return "expected an identifier ([A-Za-z_][A-Za-z0-9_]*)"
    if coordinate and name == "t":
        return '"t" is the time column'
    if coordinate and name.endswith(("_dot", "_ddot")):
        return "must not end in _dot or _ddot (the names of its rates)"
    return None


@dataclass(frozen=True)
class Key:
    """One key of a config file.

    Attributes
    ----------
    path : str
        Dotted TOML key: ``"gravity"``, ``"geometry.platform_edge"``;
        ``"chain.axis"`` for the key of every ``[[chain]]`` entry,
        ``"leg.cylinder.mass"`` for a key of a leg's inline table.
    kind : str
        One of :data:`KINDS`: how the reader checks the value.
    unit : str
        SI unit; ``"—"`` for none.
    meaning : str
        One line; code in backticks.
    default : object
        The value taken when the key is absent, or None: the key is
        required, its default is derived (`derived`), or absent means "not
        checked" (`shown_default`).
    derived : str or None
        How the model derives the default from other keys.
    shown_default : str or None
        How the docs show the default when not by its value (``"π/12"``).
    choices : tuple of str
        The allowed strings of a ``"choice"`` key.
    constraint : str
        A bound the value must meet, as the docs show it (``"> 0"``).
    flat : str or None
        For the paper's robot: the keyword of :class:`paradyn.Robot` and of
        the C++ ``Parameters`` (``"platform_edge"``).
    symbol : str or None
        The paper's symbol (``"l"``, ``"m2"``).
    paper : bool
        The default is the paper's value (section 4).
    required : bool
        The key must be set.
    only_for : tuple of str or None
        For a key of a ``[[chain]]`` or ``[[leg]]`` entry: the joint types or
        leg kinds it belongs to (``("UPS",)``); None: every entry.
    required_for : tuple of str or None
        The joint types or leg kinds for which the key is required.
    """

    path: str
    kind: str
    unit: str
    meaning: str
    default: object = None
    derived: str | None = None
    shown_default: str | None = None
    choices: tuple = ()
    constraint: str = ""
    flat: str | None = None
    symbol: str | None = None
    paper: bool = False
    required: bool = False
    only_for: tuple[str, ...] | None = None
    required_for: tuple[str, ...] | None = None

    def applies_to(self, entry_type):
        """Whether the key belongs to an entry of that joint type or leg kind."""
        return self.only_for is None or entry_type in self.only_for

    def required_by(self, entry_type):
        """Whether an entry of that joint type or leg kind must set the key."""
        return self.required_for is not None and entry_type in self.required_for

    @functools.cached_property
    def table(self):
        """The dotted table the key is in (``""`` for the top level)."""
        return self.path.rpartition(".")[0]

    @functools.cached_property
    def name(self):
        """The key's name within its table."""
        return self.path.rpartition(".")[2]


KINDS = {
    "number": "number",
    "integer": "integer",
    "vector": "array of 3 numbers",
    "matrix": "3×3 array of numbers",
    "choice": "string",
    "name": "string, an identifier",
    "file": "string",
    "table": "inline table",
    "size": 'number, or "size"',
}
"""Key kind -> its type as the docs name it."""

_ZERO3 = (0.0, 0.0, 0.0)
_ZERO33 = (_ZERO3, _ZERO3, _ZERO3)


def _robot(path, symbol, unit, meaning, default=None, *, derived=None, paper=False, kind="number"):
    """A key of the paper's robot; its flat name joins its table and its name."""
    table, _, name = path.rpartition(".")
    flat = name if table in ("", "geometry") else f"{table}_{name}"
    return Key(path, kind, unit, meaning, default, derived=derived, flat=flat, symbol=symbol, paper=paper)


GRAVITY = Key("gravity", "number", "m/s²", "acceleration of gravity, along `−z0`", 9.81, flat="gravity",
              symbol="g")

_FRICTION = (
    Key("leg.friction.viscous", "number", "N s/m", "`Fv`, the actuator's viscous friction: `f = f_bodies + Fv λ̇ + "
        "Fc sign(λ̇)`; not negative", 0.0),
    Key("leg.friction.coulomb", "number", "N", "`Fc`, its Coulomb (dry) friction; not negative", 0.0),
    Key("leg.friction.velocity_scale", "number", "m/s", "`v_s`: forward dynamics and simulation smooth `sign(λ̇)` "
        "as `tanh(λ̇ / v_s)`; positive", 1e-3, shown_default="1e-3"),
)
"""The keys of an actuator's friction (docs/identification.md)."""

PAPER_ROBOT = (
    GRAVITY,
    _robot("geometry.platform_edge", "l", "m",
           "edge of the platform triangle `A4 B4 C4`; the ball joints are at `l4 = l/√3` from `G`", 0.75,
           paper=True),
    _robot("geometry.passive_link_length", "l1", "m", "link 1 `D1 D2` of the passive leg D", 0.65, paper=True),
    _robot("geometry.cylinder_length", "l2", "m", "cylinder of each active leg, from `A1` along the leg", 1.2,
           paper=True),
    _robot("geometry.piston_length", "l3", "m", "piston `A3 A4` of each active leg", 1.25, paper=True),
    _robot("geometry.cylinder_offset", "l5", "m", "from `A1` to the piston's lower end `A3` at zero stroke",
           0.25, paper=True),
    _robot("geometry.base_offset", "l6", "m",
           "height of `D1` above the base at the home pose (`z = l1 + l6` there)", 0.1, paper=True),
    _robot("geometry.base_radius", "l0", "m",
           "radius `O A1` of the base joints; when set, `β_i = atan2(l1 + l6, l0 − l4)`",
           derived="(l3 + l5) cos β + l4, sin β = (l1 + l6) / (l3 + l5)"),
    _robot("passive_link.mass", "m1", "kg", "link 1 of the passive leg; it only translates, so nothing else "
           "of it matters", 1.0, paper=True),
    _robot("cylinder.mass", "m2", "kg", "each cylinder", 2.5, paper=True),
    _robot("cylinder.com", "c2", "m", "the cylinder's centre of mass, from `A1` along the leg axis `n`",
           derived="l2 / 2"),
    _robot("cylinder.inertia_transverse", "J2t", "kg m²",
           "the cylinder's moment of inertia about its centre of mass, across the leg axis",
           derived="m2 l2² / 12, slender rod"),
    _robot("cylinder.inertia_axial", "J2a", "kg m²",
           "the cylinder's moment of inertia about the leg axis (the leg spins about it at `φ̇10 (e_i · n)`)",
           0.0),
    _robot("piston.mass", "m3", "kg", "each piston", 1.5, paper=True),
    _robot("piston.com", "c3", "m", "the piston's centre of mass, from `A3` along the leg axis `n`",
           derived="l3 / 2"),
    _robot("piston.inertia_transverse", "J3t", "kg m²",
           "the piston's moment of inertia about its centre of mass, across the leg axis",
           derived="m3 l3² / 12, slender rod"),
    _robot("piston.inertia_axial", "J3a", "kg m²", "the piston's moment of inertia about the leg axis", 0.0),
    _robot("platform.mass", "m4", "kg", "the platform", 5.0, paper=True),
    _robot("platform.com", "c4", "m", "the platform's centre of mass from `G`, in platform axes", _ZERO3,
           kind="vector"),
    _robot("platform.inertia", "J4", "kg m²",
           "the platform's inertia tensor about its centre of mass, in platform axes, symmetric",
           derived="thin plate diag(m4 l²/24, m4 l²/24, m4 l²/12)", kind="matrix"),
    *(dataclasses.replace(key, path=f"friction.{key.name}", flat=f"friction_{key.name}",
                          meaning=key.meaning + "; each of legs A, B, C")
      for key in _FRICTION),
)
"""The paper's robot's parameters, in the order of a report."""

ROBOT_KEYS = {key.flat: key.path for key in PAPER_ROBOT}
"""Flat robot keyword (as taken by :class:`paradyn.Robot` and the C++ ``Parameters``) -> dotted TOML key."""

PAPER_AMPLITUDES = {"z": 0.1, "alpha1": math.pi / 12, "alpha2": math.pi / 18}
"""The amplitudes ``z*, alpha1*, alpha2*`` of the paper's trajectory, eq. (5) (m, rad, rad)."""

PERIOD, DURATION, SAMPLES = 3.0, 3.0, 301
"""The paper's trajectory: period ``T`` (s), last sample time (s), number of samples."""

MAX_SAMPLES = 100_000_000
"""The most samples of a cosine trajectory (runs are evaluated in chunks, so
memory does not bound them; this keeps ``t`` itself within a few GB)."""

_COSINE_ONLY = "; cosine only"
_AMPLITUDE_UNITS = {"z": "m", "alpha1": "rad", "alpha2": "rad"}
_AMPLITUDE_MEANINGS = {"z": "`z*` (the platform rises by `2 z*`)", "alpha1": "`α1*`", "alpha2": "`α2*`"}
_AMPLITUDE_SHOWN = {"z": None, "alpha1": "π/12", "alpha2": "π/18"}


def _trajectory(amplitudes):
    """The ``[trajectory]`` keys, with the given amplitude keys."""
    return (
        Key("trajectory.kind", "choice", "—",
            '`"cosine"`: eq. (5), `q = q_home + amplitude (1 − cos 2πt/T)`; `"csv"`: samples read from `file`',
            "cosine", choices=("cosine", "csv")),
        *amplitudes,
        Key("trajectory.period", "number", "s", "`T`" + _COSINE_ONLY, PERIOD, constraint="> 0"),
        Key("trajectory.duration", "number", "s", "time of the last sample" + _COSINE_ONLY, DURATION,
            constraint="> 0"),
        Key("trajectory.samples", "integer", "—", "samples at `t = linspace(0, duration, samples)`" + _COSINE_ONLY,
            SAMPLES, constraint="≥ 2"),
        Key("trajectory.file", "file", "—", "the motion CSV file, relative to the config file's folder; required "
            'with `kind = "csv"`, an error otherwise', shown_default="—"),
    )


PAPER_TRAJECTORY = _trajectory(
    Key(f"trajectory.{name}_amplitude", "number", _AMPLITUDE_UNITS[name], _AMPLITUDE_MEANINGS[name] + _COSINE_ONLY,
        value, shown_default=_AMPLITUDE_SHOWN[name])
    for name, value in PAPER_AMPLITUDES.items()
)
"""The ``[trajectory]`` keys of the paper's robot."""

FAMILY_TRAJECTORY = _trajectory((
    Key("trajectory.NAME_amplitude", "number", "m or rad",
        "amplitude of the chain coordinate NAME: `q_NAME = home + amplitude (1 − cos 2πt/T)`" + _COSINE_ONLY, 0.0),
))
"""The ``[trajectory]`` keys of a family member: ``NAME_amplitude`` for each ``[[chain]]`` name."""

_NOT_CHECKED = "not checked"

LIMITS = (
    Key("limits.stroke_min", "number", "m", "lower bound of each actuator's stroke `λ`", shown_default=_NOT_CHECKED),
    Key("limits.stroke_max", "number", "m", "upper bound of each actuator's stroke; above `stroke_min`",
        shown_default=_NOT_CHECKED),
    Key("limits.force_max", "number", "N", "bound of each actuator's `|f|`", shown_default=_NOT_CHECKED,
        constraint="> 0"),
    Key("limits.hooke_angle_max", "number", "rad", "tilt of each leg axis from its home axis",
        shown_default=_NOT_CHECKED, constraint="> 0"),
    Key("limits.ball_angle_max", "number", "rad", "angle between each leg axis and its ball joint's axis (the "
        "paper's robot: the platform normal)",
        shown_default=_NOT_CHECKED, constraint="> 0"),
    Key("limits.platform_tilt_max", "number", "rad", "angle between the platform normal and `z0`",
        shown_default=_NOT_CHECKED, constraint="> 0"),
    Key("limits.on_limit", "choice", "—", '`"error"`: a sample past a limit stops the run; `"warn"`: the run goes '
        "on, each limit passed is reported, samples are flagged in `results.csv` (`limit_violated`)", "error",
        choices=("error", "warn")),
    Key("limits.singularity_condition", "number", "—", "the singularity measure (of the Jacobian or of a leg's "
        "eq. (14) matrix) above which a pose is singular: an error whatever `on_limit` says", _core.SINGULARITY_CONDITION,
        shown_default=f"{_core.SINGULARITY_CONDITION:.0e}".replace("+0", ""), constraint="> 1"),
)
"""The ``[limits]`` keys (see :class:`paradyn.limits.Limits`)."""

_SIZE_IT = "size"
_PER_LEG = ("bore", "rod", "dead_volume_cap", "dead_volume_rod", "valve_rated_flow", "valve_rated_drop", "margin")

ACTUATOR = (
    Key("actuator.supply_pressure", "number", "Pa", "`p_s`, the supply's pressure at the valves", required=True,
        constraint="> 0"),
    Key("actuator.return_pressure", "number", "Pa", "`p_r`, the return line's pressure at the valves; below "
        "`supply_pressure`", 0.0, constraint="≥ 0"),
    Key("actuator.valve_pressure", "number", "Pa", "`p_v`, the pressure left for the valve at the peak force: the "
        "driving chamber gets at most `p_s − p_v`; below `p_s − p_r`",
        derived="(p_s − p_r) / 3: the load takes 2/3, as at a servo-valve's most power", constraint="> 0"),
    Key("actuator.bulk_modulus", "number", "Pa", "`β`, the oil's effective bulk modulus, hoses and entrained air "
        "included (pure mineral oil: 1.6–1.9 GPa)", 1.4e9, shown_default="1.4e9", constraint="> 0"),
    Key("actuator.bore", "size", "m", '`D`, the piston\'s diameter; `"size"`: the smallest ISO 3320 bore that '
        "does the motions", _SIZE_IT, constraint="> 0"),
    Key("actuator.rod", "size", "m", '`d`, the piston rod\'s diameter, below the bore; `"size"`: the smallest '
        "ISO 3320 rod that pulls and does not buckle", _SIZE_IT, constraint="> 0"),
    Key("actuator.dead_volume_cap", "number", "m³", "`V01`, the cap side's oil with the piston at `stroke_min`, "
        "its ports and line to the valve included", required=True, constraint="> 0"),
    Key("actuator.dead_volume_rod", "number", "m³", "`V02`, the rod side's oil with the piston at `stroke_max`, "
        "its ports and line included", required=True, constraint="> 0"),
    Key("actuator.valve_rated_flow", "number", "m³/s", "`Q_N`, the valve's rated flow at `valve_rated_drop`: "
        "checked against the flow the motions need", shown_default="not checked", constraint="> 0"),
    Key("actuator.valve_rated_drop", "number", "Pa", "`Δp_N`, the pressure drop at which the valve's flow is "
        "rated (servo-valves: 7 MPa, 3.5 MPa per control edge)", 7e6, shown_default="7e6", constraint="> 0"),
    Key("actuator.margin", "number", "—", "stall-force margin: the stall force is at least `(1 + margin)` times "
        "the peak force, pushing and pulling", 0.3, constraint="≥ 0"),
    Key("actuator.rod_modulus", "number", "Pa", "`E`, Young's modulus of the rod (steel), for Euler's buckling "
        "load", 2.1e11, shown_default="2.1e11", constraint="> 0"),
    Key("actuator.buckling_safety", "number", "—", "`S`, Euler's buckling load of the extended leg over the stall "
        "push force, at least", 3.5, constraint="≥ 1"),
    Key("actuator.bandwidth_factor", "number", "—", "a warning when the lowest natural frequency is below this "
        "factor times the motion's bandwidth", 3.0, constraint="> 1"),
)
"""The ``[actuator]`` keys: the hydraulic supply, the oil, and every leg's
cylinder and valve (docs/actuators.md)."""

LEG_ACTUATOR = (
    Key("leg.actuator", "table", "—", "this leg's cylinder and valve where they differ from `[actuator]`",
        shown_default="the `[actuator]` values"),
    *(dataclasses.replace(key, path=f"leg.actuator.{key.name}", default=None, required=False, derived=None,
                          shown_default="the `[actuator]` value")
      for key in ACTUATOR if key.name in _PER_LEG),
)
"""A ``[[leg]]``'s ``actuator`` inline table: the ``[actuator]`` keys a leg may
set for itself; absent ones take the ``[actuator]`` table's."""

DRIVE = (
    Key("drive.ratio", "size", "—", "RUS: the gearbox's ratio `N`, motor turns per crank turn; `\"size\"`: the "
        "ratio of least RMS motor torque within `max_speed`", shown_default="required for RUS legs",
        constraint="> 0"),
    Key("drive.lead", "size", "m", "UPS, PUS: the screw's lead `L`, travel per motor turn (`N = 2π / L` rad/m); "
        "`\"size\"`: the lead of least RMS motor torque within `max_speed`", shown_default="required for UPS and "
        "PUS legs", constraint="> 0"),
    Key("drive.efficiency", "number", "—", "`η` of the gearbox or screw, at most 1: the motor gives `f / (N η)` "
        "driving the load, takes back `f η / N` driven by it", 0.9, constraint="> 0"),
    Key("drive.rotor_inertia", "number", "kg m²", "`J_m`, the rotor's inertia, the transmission's input included, "
        "not already in a RUS leg's `crank.inertia`", 0.0, constraint="≥ 0"),
    Key("drive.rated_torque", "number", "N m", "the motor's continuous torque: at least the RMS torque of the "
        "motions", required=True, constraint="> 0"),
    Key("drive.peak_torque", "number", "N m", "the motor's peak torque: at least the motions' peak", required=True,
        constraint="> 0"),
    Key("drive.rated_speed", "number", "rad/s", "the motor's rated speed: at least the RMS speed of the motions",
        derived="max_speed", constraint="> 0"),
    Key("drive.max_speed", "number", "rad/s", "the motor's largest speed: at least the motions' peak; the bound of "
        "a sized ratio or lead", required=True, constraint="> 0"),
)
"""The ``[drive]`` keys: every leg's servo motor and gearbox or screw (docs/actuators.md)."""

LEG_DRIVE = (
    Key("leg.drive", "table", "—", "this leg's motor and transmission where they differ from `[drive]`",
        shown_default="the `[drive]` values"),
    *(dataclasses.replace(key, path=f"leg.drive.{key.name}", default=None, required=False, derived=None,
                          shown_default="the `[drive]` value") for key in DRIVE),
)
"""A ``[[leg]]``'s ``drive`` inline table: the ``[drive]`` keys a leg may set
for itself; absent ones take the ``[drive]`` table's."""

PAPER = (*PAPER_ROBOT, *PAPER_TRAJECTORY, *LIMITS, *ACTUATOR, *DRIVE)
"""Every key of a config of the paper's robot."""

_UPS, _PUS, _RUS = ("UPS",), ("PUS",), ("RUS",)


def _inline(table, meaning, kinds):
    """A leg's inline table of some leg kinds; its keys are ``leg.<table>.*``."""
    return Key(f"leg.{table}", "table", "—", meaning, shown_default="every key at its default", only_for=kinds)


def _tube(table, com):
    """The keys of a leg's cylinder or piston, a tube along the UPS leg."""
    return (
        Key(f"leg.{table}.mass", "number", "kg", f"the {table}'s mass", 0.0),
        Key(f"leg.{table}.com", "number", "m", f"its centre of mass, {com}", derived="length / 2"),
        Key(f"leg.{table}.inertia_transverse", "number", "kg m²", "about its centre of mass, across the leg",
            derived="mass length² / 12, slender rod"),
        Key(f"leg.{table}.inertia_axial", "number", "kg m²", "about the leg axis", 0.0),
        Key(f"leg.{table}.length", "number", "m", f"the {table}'s length", derived="closed_length"),
    )


FAMILY = (
    GRAVITY,
    Key("platform.origin", "vector", "m", "the platform's frame origin `G` at home, base frame", _ZERO3),
    Key("platform.mass", "number", "kg", "the platform's mass", 0.0),
    Key("platform.com", "vector", "m", "its centre of mass, from `G` in platform axes", _ZERO3),
    Key("platform.inertia", "matrix", "kg m²", "its inertia tensor about the centre of mass, platform axes",
        derived="zero when mass = 0; required when mass > 0"),
    Key("chain.name", "name", "—", "the coordinate's name, unique: results and motion columns, "
        "`trajectory.NAME_amplitude`", required=True),
    Key("chain.joint", "choice", "—", '`"revolute"` or `"prismatic"`', choices=("revolute", "prismatic"),
        required=True),
    Key("chain.axis", "vector", "—", "the joint's axis, base frame at home (normalised; not zero)", required=True),
    Key("chain.point", "vector", "m", "a point on the axis, base frame at home: the reference point of the body "
        "the joint moves", required_for=("revolute",),
        derived="for a prismatic joint, the previous joint's point (the base origin for the first)"),
    Key("chain.home", "number", "m or rad", "the coordinate at the home pose", 0.0),
    Key("chain.mass", "number", "kg", "the mass of the body the joint moves", 0.0),
    Key("chain.com", "vector", "m", "its centre of mass, base frame at home", derived="the joint's point"),
    Key("chain.inertia", "matrix", "kg m²", "its inertia tensor about the centre of mass, base axes at home",
        _ZERO33),
    Key("leg.name", "name", "—", "the leg's name, unique: results columns (`stroke_NAME`, `force_NAME`...)",
        required=True),
    Key("leg.kind", "choice", "—", '`"UPS"`: Hooke joint, actuated prismatic joint, ball joint; `"PUS"`: actuated '
        'slider, Hooke joint, rod of fixed length, ball joint; `"RUS"`: motor turning a crank, Hooke joint at its '
        "tip, rod of fixed length, ball joint", choices=(*_UPS, *_PUS, *_RUS), required=True),
    Key("leg.base", "vector", "m", "the Hooke joint's centre (PUS: at zero stroke; RUS: a point on the motor axis), "
        "base frame", required=True),
    Key("leg.platform", "vector", "m", "the ball joint's centre, from `G` in platform axes", required=True),
    Key("leg.hooke_axis", "vector", "—", "the Hooke joint's first axis at home: fixed in the base (UPS), the slider "
        "(PUS) or the crank (RUS); not along the leg", required=True),
    Key("leg.ball_axis", "vector", "—", "platform axes; only for the ball joint's angle", (0.0, 0.0, 1.0)),
    Key("leg.closed_length", "number", "m", "the leg's length at zero stroke: stroke = length − closed_length",
        derived="the length at home", only_for=_UPS),
    _inline("cylinder", "the cylinder, from `base` along the leg", _UPS),
    *_tube("cylinder", "from `base` along the leg"),
    _inline("piston", "the piston, ending in the ball joint", _UPS),
    *_tube("piston", "from the ball joint back along the leg"),
    Key("leg.axis", "vector", "—", "PUS: the slider's direction; RUS: the motor axis (the stroke, the crank angle, "
        "turns about it, right hand); fixed in the base", only_for=(*_PUS, *_RUS), required_for=(*_PUS, *_RUS)),
    Key("leg.rod_length", "number", "m", "the rod's length, Hooke centre to ball joint",
        derived="the distance from `base` (RUS: `crank_tip`) to the ball joint at home (zero stroke there)",
        only_for=(*_PUS, *_RUS)),
    _inline("slider", "the slider (it translates along `axis`)", _PUS),
    Key("leg.slider.mass", "number", "kg", "the slider's mass", 0.0),
    _inline("rod", "the rod, of fixed length, from the Hooke centre to the ball joint", (*_PUS, *_RUS)),
    Key("leg.rod.mass", "number", "kg", "the rod's mass", 0.0),
    Key("leg.rod.com", "number", "m", "its centre of mass, from the Hooke centre along the rod",
        derived="rod length / 2"),
    Key("leg.rod.inertia_transverse", "number", "kg m²", "about its centre of mass, across the rod",
        derived="mass rod length² / 12, slender rod"),
    Key("leg.rod.inertia_axial", "number", "kg m²", "about the rod's axis", 0.0),
    Key("leg.crank_tip", "vector", "m", "the Hooke joint's centre at the crank's tip at zero stroke (at home unless "
        "`rod_length` is set), base frame; not on the motor axis", only_for=_RUS, required_for=_RUS),
    _inline("crank", "the crank, turning with the motor (rotor and gearbox inertia about the axis included)", _RUS),
    Key("leg.crank.mass", "number", "kg", "the crank's mass", 0.0),
    Key("leg.crank.com", "vector", "m", "its centre of mass, base frame at home", derived="`base`, on the motor axis"),
    Key("leg.crank.inertia", "matrix", "kg m²", "its inertia tensor about the centre of mass, base axes at home",
        _ZERO33),
    Key("leg.friction", "table", "—", "the actuator's friction, `{ viscous = Fv, coulomb = Fc }`",
        shown_default="none"),
    *_FRICTION,
    *LEG_ACTUATOR,
    *LEG_DRIVE,
    *FAMILY_TRAJECTORY,
    *LIMITS,
    *ACTUATOR,
    *DRIVE,
)
"""Every key of a config of a family member (``[[chain]]`` and ``[[leg]]``)."""

ENTRY_TYPES = {"chain": "joint", "leg": "kind"}
"""Array of tables -> the key of each entry that says which of its keys apply (`Key.only_for`)."""


def bound_problem(key, value):
    """Why the number `value` breaks `key.constraint` (``"> 0"``, ``"≥ 1"``), or None.

    Returns
    -------
    str or None
        A phrase such as ``"must be positive, got -1.0"``.
    """
    if not key.constraint:
        return None
    relation, bound = key.constraint.split()
    bound = float(bound)
    if (value > bound) if relation == ">" else (value >= bound):
        return None
    wording = {(">", 0.0): "must be positive", ("≥", 0.0): "must not be negative"}.get(
        (relation, bound), f"must be {'above' if relation == '>' else 'at least'} {bound:g}")
    return f"{wording}, got {value!r}"


def keys_in(keys, table):
    """{name: Key} of the keys of `keys` directly in `table` (``""``: the top
    level), read-only; made once per list and table, as a study reads a
    config for each of its designs."""
    made = _KEYS_IN.get((id(keys), table))
    if made is None or made[0] is not keys:
        made = _KEYS_IN[id(keys), table] = (keys, types.MappingProxyType(
            {key.name: key for key in keys if key.table == table}))
    return made[1]


_KEYS_IN = {}  # (id of a list of keys, table) -> (the list, its keys_in)


def tables_of(keys):
    """The dotted tables of `keys`, in order, nested ones included."""
    return tuple(dict.fromkeys(key.table for key in keys if key.table))


PAPER_TABLES = tuple(table for table in tables_of(PAPER) if table not in tables_of(FAMILY))
"""The tables of the paper's robot (``geometry``, ``passive_link``, ``cylinder``,
``piston``), which a family member's config may not have."""


def _listing():
    """The keys as text, for this module's docstring (``python -m pydoc paradyn.schema``)."""
    lines = []
    for title, keys in (("The paper's robot", PAPER), ("A family member ([[chain]] and [[leg]])", FAMILY)):
        lines += ["", f"{title}:", ""]
        for k in keys:
            default = k.shown_default or (f"derived: {k.derived}" if k.derived else None)
            if default in (None, "—"):
                default = "required" if k.required else ("" if k.default is None else repr(k.default))
            if k.required_for:
                default = f"required for {' and '.join(k.required_for)}" + (f"; {default}" if k.derived else "")
            extras = [k.unit if k.unit != "—" else "", f"default {default}" if default else ""]
            if k.only_for:
                extras.append(f"{' and '.join(k.only_for)} only")
            lines.append(f"    {k.path} ({KINDS[k.kind]}{', ' + k.constraint if k.constraint else ''}"
                         f"{''.join(f'; {e}' for e in extras if e)})")
            lines += textwrap.wrap(k.meaning.replace("`", ""), 79, initial_indent=" " * 8,
                                   subsequent_indent=" " * 8)
    return "\n".join(lines) + "\n"


if __doc__:  # None under python -OO
    __doc__ += _listing()
