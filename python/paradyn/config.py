"""Read a paradyn configuration file (TOML).

A configuration file describes the robot (geometry, masses, gravity) and the
trajectory to follow. Every key is optional; a file that sets nothing is the
paper's example (section 4 of Zhang & Staicu)::

    gravity = 9.81                # m/s^2, along -z
    [geometry]                    # m
    platform_edge = 0.75          # l
    passive_link_length = 0.65    # l1
    cylinder_length = 1.2         # l2
    piston_length = 1.25          # l3
    cylinder_offset = 0.25        # l5
    base_offset = 0.1             # l6
    # base_radius = ...           # l0; default from beta
    [passive_link]
    mass = 1.0                    # kg
    [cylinder]
    mass = 2.5                    # kg
    # com = 0.6                   # m, from A1 along the leg axis
    # inertia_transverse = ...    # kg m^2, about the centre of mass
    # inertia_axial = 0.0         # kg m^2
    [piston]
    mass = 1.5                    # com, inertias as for the cylinder; com from A3
    [platform]
    mass = 5.0                    # kg
    # com = [0.0, 0.0, 0.0]       # m, platform axes
    # inertia = [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]
    #                             # kg m^2, about the centre of mass, platform axes
    [trajectory]
    kind = "cosine"               # eq. (5) of the paper; or "csv"
    z_amplitude = 0.1             # m
    alpha1_amplitude = 0.2617993877991494   # rad (pi/12)
    alpha2_amplitude = 0.17453292519943295  # rad (pi/18)
    period = 3.0                  # s
    duration = 3.0                # s
    samples = 301                 # t = linspace(0, duration, samples)

Only types and structure are checked here: numbers are integers or floats
(not booleans or strings) and finite, ``platform.com`` is an array of 3
numbers, ``platform.inertia`` a 3x3 nested array. Values (positive lengths
and masses, a symmetric inertia, a reachable home pose) are checked by the
C++ ``Model``, which names the same dotted keys. Unknown keys and tables are
errors, so a misspelt key is never silently ignored.

The trajectory table depends on its ``kind``:

- ``kind = "cosine"`` (the default): the keys ``z_amplitude``,
  ``alpha1_amplitude``, ``alpha2_amplitude``, ``period``, ``duration`` and
  ``samples`` may be set; ``file`` is an error.
- ``kind = "csv"``: ``file`` is required (a path relative to the
  configuration file's folder, checked to exist); the motion file gives the
  samples, so the cosine keys are errors rather than silently ignored.
"""

import codecs
import datetime
import difflib
import json
import math
import os
import pathlib
import re
import tomllib
from dataclasses import dataclass, field, fields

from .errors import ConfigError
from .limits import Limits

ROBOT_KEYS: dict[str, str] = {
    "gravity": "gravity",
    "platform_edge": "geometry.platform_edge",
    "passive_link_length": "geometry.passive_link_length",
    "cylinder_length": "geometry.cylinder_length",
    "piston_length": "geometry.piston_length",
    "cylinder_offset": "geometry.cylinder_offset",
    "base_offset": "geometry.base_offset",
    "base_radius": "geometry.base_radius",
    "passive_link_mass": "passive_link.mass",
    "cylinder_mass": "cylinder.mass",
    "cylinder_com": "cylinder.com",
    "cylinder_inertia_transverse": "cylinder.inertia_transverse",
    "cylinder_inertia_axial": "cylinder.inertia_axial",
    "piston_mass": "piston.mass",
    "piston_com": "piston.com",
    "piston_inertia_transverse": "piston.inertia_transverse",
    "piston_inertia_axial": "piston.inertia_axial",
    "platform_mass": "platform.mass",
    "platform_com": "platform.com",
    "platform_inertia": "platform.inertia",
}
"""Flat robot keyword (as taken by the C++ ``Model``) -> dotted TOML key."""

_FLAT_BY_DOTTED = {dotted: flat for flat, dotted in ROBOT_KEYS.items()}
_TABLES = ("geometry", "passive_link", "cylinder", "piston", "platform", "trajectory", "limits")
_LIMIT_KEYS = tuple(f.name for f in fields(Limits))
_COSINE_KEYS = (
    "z_amplitude", "alpha1_amplitude", "alpha2_amplitude", "period", "duration", "samples",
)
_TRAJECTORY_KEYS = ("kind", *_COSINE_KEYS, "file")
# Runs are evaluated and written in chunks, so memory does not bound the
# samples; this keeps t = linspace(...) itself within a few GB.
_MAX_SAMPLES = 100_000_000


@dataclass(frozen=True)
class Trajectory:
    """The trajectory to follow, as set in the ``[trajectory]`` table.

    Attributes
    ----------
    kind : {"cosine", "csv"}
        ``"cosine"``: eq. (5) of the paper sampled at
        ``t = linspace(0, duration, samples)``; ``"csv"``: samples read
        from `file`.
    z_amplitude : float
        ``z*`` of eq. (5), m.
    alpha1_amplitude, alpha2_amplitude : float
        ``alpha1*``, ``alpha2*`` of eq. (5), rad.
    period : float
        ``T`` of eq. (5), s.
    duration : float
        End time of the samples, s.
    samples : int
        Number of samples, from 2 to 100,000,000.
    file : pathlib.Path or None
        Motion CSV file (absolute path) when ``kind == "csv"``, else None.

    The cosine fields keep their defaults, unused, when ``kind == "csv"``.
    """

    kind: str = "cosine"
    z_amplitude: float = 0.1
    alpha1_amplitude: float = math.pi / 12
    alpha2_amplitude: float = math.pi / 18
    period: float = 3.0
    duration: float = 3.0
    samples: int = 301
    file: pathlib.Path | None = None


@dataclass(frozen=True)
class Config:
    """A parsed configuration file.

    Attributes
    ----------
    robot : dict
        Only the robot keys the file sets, by their flat names (see
        `ROBOT_KEYS`): a float, a list of 3 floats (``platform_com``) or a
        3x3 nested list of floats (``platform_inertia``). Absent keys are
        absent; the C++ ``Model`` fills the defaults, derived ones included.
    trajectory : Trajectory
    limits : Limits
        The ``[limits]`` table (see :mod:`paradyn.limits`).
    source : pathlib.Path or None
        Absolute path of the file read, None for the built-in example.
    """

    robot: dict = field(default_factory=dict)
    trajectory: Trajectory = Trajectory()
    limits: Limits = Limits()
    source: pathlib.Path | None = None


class _Invalid(Exception):
    """A problem in the parsed document; load_config prefixes the file path."""


def load_config(path=None):
    """Read and check a configuration file.

    Parameters
    ----------
    path : str or os.PathLike, optional
        TOML file (UTF-8, without byte-order mark). None gives the paper's
        example: every key at its default.

    Returns
    -------
    Config

    Raises
    ------
    ConfigError
        If the file cannot be read, is not valid TOML (including duplicated
        keys), or has an unknown key or a value of the wrong type. The
        one-line message starts with the file path, e.g.
        ``config.toml: cylinder.mass: expected a number, got string "abc"``.
    """
    if path is None:
        return Config()
    label = os.fspath(path)
    source = pathlib.Path(path).absolute()
    document = _read_toml(source, label)
    try:
        robot, trajectory, limits = _parse(document, source.parent)
    except _Invalid as problem:
        raise ConfigError(f"{label}: {problem}") from None
    return Config(robot=robot, trajectory=trajectory, limits=limits, source=source)


def _read_toml(source, label):
    """Return the TOML document in `source` as a dict, or raise ConfigError."""
    try:
        data = source.read_bytes()
    except OSError as err:
        raise ConfigError(f"{label}: cannot read: {err.strerror or err}") from None
    if data.startswith(codecs.BOM_UTF8):
        raise ConfigError(
            f"{label}: starts with a byte-order mark (BOM); save it as UTF-8 without BOM"
        )
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ConfigError(
            f"{label}: not UTF-8 text (byte 0x{data[err.start]:02x} at offset {err.start})"
        ) from None
    try:
        return tomllib.loads(text)
    # tomllib raises plain ValueError for integers over 4300 digits and
    # RecursionError for deeply nested arrays or inline tables.
    except RecursionError:
        raise ConfigError(f"{label}: invalid TOML: nested too deeply") from None
    except ValueError as err:
        message = " ".join(str(err).split())
        raise ConfigError(f"{label}: invalid TOML: {message}") from None


def _parse(document, base_dir):
    """Split a TOML document into flat robot keys, a Trajectory and Limits."""
    robot = {}
    trajectory = Trajectory()
    limits = Limits()
    for name, value in document.items():
        if name == "gravity":
            robot["gravity"] = _number(name, value)
        elif name not in _TABLES:
            raise _Invalid(_unknown("", name, value))
        elif not isinstance(value, dict):
            raise _Invalid(f"{name}: expected a table, got {_describe(value)}")
        elif name == "trajectory":
            trajectory = _trajectory(value, base_dir)
        elif name == "limits":
            limits = _limits(value)
        else:
            for key, item in value.items():
                dotted = f"{name}.{key}"
                if dotted not in _FLAT_BY_DOTTED:
                    raise _Invalid(_unknown(name, key, item))
                robot[_FLAT_BY_DOTTED[dotted]] = _robot_value(dotted, item)
    return robot, trajectory, limits


def _robot_value(dotted, value):
    if dotted == "platform.com":
        return _vector3(dotted, value)
    if dotted == "platform.inertia":
        return _matrix3(dotted, value)
    return _number(dotted, value)


def _trajectory(table, base_dir):
    for key, value in table.items():
        if key not in _TRAJECTORY_KEYS:
            raise _Invalid(_unknown("trajectory", key, value))
    kind = table.get("kind", "cosine")
    if kind not in ("cosine", "csv"):
        raise _Invalid(f'trajectory.kind: expected "cosine" or "csv", got {_describe(kind)}')
    if kind == "csv":
        return Trajectory(kind="csv", file=_motion_file(table, base_dir))
    if "file" in table:
        raise _Invalid('trajectory.file: only allowed with kind = "csv"')
    values = {}
    for key in ("z_amplitude", "alpha1_amplitude", "alpha2_amplitude"):
        if key in table:
            values[key] = _number(f"trajectory.{key}", table[key])
    for key in ("period", "duration"):
        if key in table:
            values[key] = _number(f"trajectory.{key}", table[key])
            if values[key] <= 0:
                raise _Invalid(f"trajectory.{key}: must be positive, got {values[key]!r}")
    if "samples" in table:
        samples = table["samples"]
        if isinstance(samples, bool) or not isinstance(samples, int):
            raise _Invalid(f"trajectory.samples: expected an integer, got {_describe(samples)}")
        if samples < 2:
            raise _Invalid(f"trajectory.samples: must be at least 2, got {samples}")
        if samples > _MAX_SAMPLES:
            raise _Invalid(f"trajectory.samples: must be at most {_MAX_SAMPLES}, got {samples}")
        values["samples"] = samples
    return Trajectory(kind="cosine", **values)


def _limits(table):
    values = {}
    for key, value in table.items():
        if key not in _LIMIT_KEYS:
            raise _Invalid(_unknown("limits", key, value))
        if key == "on_limit":
            if not isinstance(value, str):
                raise _Invalid(f'limits.on_limit: expected "error" or "warn", got {_describe(value)}')
            values[key] = value
        else:
            values[key] = _number(f"limits.{key}", value)
    try:
        return Limits(**values)
    except ValueError as problem:  # its message names the key
        raise _Invalid(str(problem)) from None


def _motion_file(table, base_dir):
    """Return the absolute path of the motion file of a ``kind = "csv"`` table."""
    for key in _COSINE_KEYS:
        if key in table:
            raise _Invalid(
                f'trajectory.{key}: not allowed with kind = "csv"'
                " (the motion file gives the samples)"
            )
    if "file" not in table:
        raise _Invalid('trajectory.file: required with kind = "csv"')
    name = table["file"]
    if not isinstance(name, str) or not name:
        raise _Invalid(f"trajectory.file: expected a file name, got {_describe(name)}")
    file = base_dir / name
    if not file.is_file():
        raise _Invalid(f"trajectory.file: no such file: {file}")
    return file


def _number(dotted, value):
    """Return `value` as a finite float, or raise _Invalid naming `dotted`."""
    # bool is a subclass of int, but `mass = true` is a mistake, not 1 kg.
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _Invalid(f"{dotted}: expected a number, got {_describe(value)}")
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise _Invalid(f"{dotted}: expected a finite number, got {_describe(value)}")
    return number


def _vector3(dotted, value):
    if not isinstance(value, list) or len(value) != 3:
        raise _Invalid(f"{dotted}: expected an array of 3 numbers, got {_describe(value)}")
    return [_number(f"{dotted}[{i}]", item) for i, item in enumerate(value)]


def _matrix3(dotted, value):
    if not isinstance(value, list) or len(value) != 3:
        raise _Invalid(
            f"{dotted}: expected a 3x3 array (3 arrays of 3 numbers), got {_describe(value)}"
        )
    return [_vector3(f"{dotted}[{i}]", row) for i, row in enumerate(value)]


def _unknown(table, key, value):
    """Message for an unknown `key` in `table` ("" for the top level)."""
    # A quoted TOML key may hold any character, newlines included.
    if not re.fullmatch(r"[A-Za-z0-9_-]+", key):
        key = json.dumps(key, ensure_ascii=False)
    dotted = f"{table}.{key}" if table else key
    what = "table" if isinstance(value, dict) else "key"
    close = difflib.get_close_matches(key, _known_names(table), n=1)
    hint = f" (did you mean {table + '.' if table else ''}{close[0]}?)" if close else ""
    return f"{dotted}: unknown {what}{hint}"


def _known_names(table):
    """The names allowed in `table` ("" for the top level)."""
    if table == "trajectory":
        return _TRAJECTORY_KEYS
    if table == "limits":
        return _LIMIT_KEYS
    if not table:
        return ("gravity", *_TABLES)
    prefix = table + "."
    return tuple(
        dotted.removeprefix(prefix) for dotted in ROBOT_KEYS.values() if dotted.startswith(prefix)
    )


def _describe(value):
    """Name the TOML type of `value`, with the value itself when short."""
    if isinstance(value, bool):
        return f"boolean {str(value).lower()}"
    if isinstance(value, (int, float)):
        kind, text = ("integer" if isinstance(value, int) else "float"), repr(value)
    elif isinstance(value, str):
        kind, text = "string", json.dumps(value, ensure_ascii=False)
    elif isinstance(value, list):
        return f"array of {len(value)} item{'' if len(value) == 1 else 's'}"
    elif isinstance(value, dict):
        return "table"
    elif isinstance(value, datetime.datetime):
        kind, text = "date-time", value.isoformat()
    elif isinstance(value, datetime.date):
        kind, text = "date", value.isoformat()
    else:
        kind, text = "time", value.isoformat()
    return f"{kind} {text if len(text) <= 40 else text[:37] + '...'}"
