"""Read a paradyn configuration file (TOML).

A configuration file describes the robot (geometry, masses, gravity), the
trajectory to follow and the joint limits. The keys, their types, units,
defaults and meanings are those of :mod:`paradyn.schema`
(``python -m pydoc paradyn.schema``). A file is one of two forms:

- the paper's robot, in the tables ``geometry``, ``passive_link``,
  ``cylinder``, ``piston`` and ``platform``: every key is optional, and a
  file that sets nothing is the paper's example (section 4 of Zhang &
  Staicu). :attr:`Config.robot` holds the keys it sets.
- a member of the mechanism family, with ``[[chain]]`` and ``[[leg]]``
  tables (and ``[platform]`` with ``origin``, ``mass``, ``com``,
  ``inertia``): :attr:`Config.mechanism` holds it, a
  :class:`paradyn.mechanism.Mechanism`. The paper's tables are errors there.

Either may have an ``[actuator]`` table, the hydraulic legs
(:attr:`Config.actuator`, docs/actuators.md), and a family member's legs
their own ``actuator`` inline tables; their values are checked here against
the schema's bounds, a rod below its bore and a return pressure below the
supply's included.

Only types and structure are checked here: numbers are integers or floats
(not booleans or strings) and finite, vectors are arrays of 3 numbers,
matrices 3x3 nested arrays, names are identifiers and unique, a joint type
or leg kind is one of its choices, required keys are set and keys of the
other leg kind are not. Values (positive lengths and masses, a symmetric
inertia, non-zero axes, as many legs as chain joints, a reachable home pose)
are checked by the C++ model, which names the same dotted keys. Unknown keys
and tables are errors, so a misspelt key is never silently ignored.

Keys of ``[[chain]]`` and ``[[leg]]`` entries are named by the entry's name
when it has a valid one (``chain.alpha1.axis``, ``leg.C.hooke_axis``), else
by its index (``chain[2].name``).

The trajectory table depends on its ``kind``:

- ``kind = "cosine"`` (the default): the amplitudes, ``period``,
  ``duration`` and ``samples`` may be set; ``file`` is an error.
- ``kind = "csv"``: ``file`` is required (a path relative to the
  configuration file's folder, checked to exist); the motion file gives the
  samples, so the cosine keys are errors rather than silently ignored.
"""

import codecs
import json
import os
import pathlib
import tomllib
from dataclasses import dataclass, field

from .. import schema
from ..actuator import SIZE_IT, Actuator, LegActuator
from ..drive import Drive, LegDrive
from ..errors import ConfigError
from ..limits import Limits
from ..mechanism import ChainJoint, Crank, Friction, Leg, Mechanism, Platform, Rod, Slider, Tube
from ..robot import Robot
from .toml_values import InvalidValue, checked_number, checked_table, describe, unknown_key

_LIMIT_KEYS = schema.keys_in(schema.LIMITS, "limits")
_TOP_LEVEL = ("gravity", *schema.tables_of(schema.PAPER), "chain", "leg")
_FAMILY_TOP_LEVEL = ("gravity", *(table for table in schema.tables_of(schema.FAMILY) if "." not in table))
_INLINE_TABLES = {"cylinder": Tube, "piston": Tube, "slider": Slider, "rod": Rod, "crank": Crank,
                  "friction": Friction, "actuator": LegActuator, "drive": LegDrive}
_ENTRY_NOUNS = {"chain": "joint", "leg": "leg"}  # what an entry of each array is


@dataclass(frozen=True)
class Trajectory:
    """The trajectory to follow, as set in the ``[trajectory]`` table.

    Attributes
    ----------
    kind : {"cosine", "csv"}
        ``"cosine"``: eq. (5) of the paper sampled at
        ``t = linspace(0, duration, samples)``; ``"csv"``: samples read
        from `file`.
    amplitudes : dict of str to float
        Coordinate name -> its amplitude in eq. (5) (``NAME_amplitude``),
        m or rad, for every coordinate in order. The paper's robot:
        ``z``, ``alpha1``, ``alpha2`` (``z*``, ``alpha1*``, ``alpha2*``),
        each the paper's value unless set.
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
    amplitudes: dict = field(default_factory=lambda: dict(schema.PAPER_AMPLITUDES))
    period: float = schema.PERIOD
    duration: float = schema.DURATION
    samples: int = schema.SAMPLES
    file: pathlib.Path | None = None


@dataclass(frozen=True)
class Config:
    """A parsed configuration file.

    Attributes
    ----------
    robot : dict
        Only the robot keys the file sets, by their flat names (see
        :data:`paradyn.schema.ROBOT_KEYS`): a float, a list of 3 floats (``platform_com``) or a
        3x3 nested list of floats (``platform_inertia``). Absent keys are
        absent; the C++ ``Model`` fills the defaults, derived ones included.
        Empty for a family member.
    trajectory : Trajectory
    limits : Limits
        The ``[limits]`` table (see :mod:`paradyn.limits`).
    source : pathlib.Path or None
        Absolute path of the file read, None for the built-in example.
    mechanism : paradyn.mechanism.Mechanism or None
        A family member's gravity, platform, chain and legs; None for the
        paper's robot.
    label : str or None
        The path as given, which messages about the file start with; None
        for the built-in example.
    actuator : paradyn.actuator.Actuator or None
        The ``[actuator]`` table; None when the file has none.
    drive : paradyn.drive.Drive or None
        The ``[drive]`` table; None when the file has none.
    document : dict
        The document as read (empty for the built-in example): what a config
        written from this one keeps of it (:mod:`paradyn.io.config_writer`).
    """

    robot: dict = field(default_factory=dict)
    trajectory: Trajectory = Trajectory()
    limits: Limits = Limits()
    source: pathlib.Path | None = None
    mechanism: Mechanism | None = None
    label: str | None = None
    actuator: Actuator | None = None
    drive: Drive | None = None
    document: dict = field(default_factory=dict, compare=False, repr=False)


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
        keys), or has an unknown key, a value of the wrong type or a
        structure the schema does not allow. The one-line message starts
        with the file path, e.g.
        ``config.toml: cylinder.mass: expected a number, got string "abc"``
        or ``config.toml: leg.C.axis: expected an array of 3 numbers, got integer 1``.
    """
    if path is None:
        return Config()
    label = os.fspath(path)
    source = pathlib.Path(path).absolute()
    return config_from_document(read_toml(source, label), label=label, source=source)


Robot.config_reader = staticmethod(load_config)  # Robot.from_config(path) reads the file here


def config_from_document(document, *, label="document", source=None):
    """Check a parsed configuration document, as :func:`load_config` does a file.

    Parameters
    ----------
    document : dict
        What ``tomllib`` gives for a config file: tables as dicts, arrays
        of tables (``[[chain]]``, ``[[leg]]``) as lists of dicts.
    label : str, optional
        What messages start with.
    source : pathlib.Path, optional
        The file it came from; a CSV motion's ``file`` is relative to its
        folder (default the current folder).

    Returns
    -------
    Config

    Raises
    ------
    ConfigError
        As :func:`load_config`, starting with `label`.
    """
    source = None if source is None else pathlib.Path(source)
    base = source.parent if source is not None else pathlib.Path.cwd()
    try:
        if "chain" in document or "leg" in document:
            mechanism, trajectory, limits = _parse_family(document, base)
            robot = {}
        else:
            robot, trajectory, limits = _parse(document, base)
            mechanism = None
        actuator = _actuator(document, mechanism)
        drive = _drive(document, mechanism)
    except InvalidValue as problem:
        raise ConfigError(f"{label}: {problem}") from None
    return Config(robot=robot, trajectory=trajectory, limits=limits, source=source, mechanism=mechanism,
                  label=label, actuator=actuator, drive=drive, document=document)


def read_toml(source, label):
    """Return the TOML document in the file `source` (a pathlib.Path) as a
    dict, or raise ConfigError starting with `label`: a file that cannot be
    read, starts with a byte-order mark, is not UTF-8 or not valid TOML."""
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
    """Split a TOML document of the paper's robot into flat robot keys, a Trajectory and Limits."""
    robot = {}
    trajectory = Trajectory()
    limits = Limits()
    for name, value in document.items():
        if name == "gravity":
            robot["gravity"] = checked_number(name, value)
        elif name not in _TOP_LEVEL:
            raise InvalidValue(unknown_key("", name, value, _TOP_LEVEL))
        elif not isinstance(value, dict):
            raise InvalidValue(f"{name}: expected a table, got {describe(value)}")
        elif name == "trajectory":
            trajectory = _trajectory(value, base_dir, schema.PAPER_AMPLITUDES)
        elif name == "limits":
            limits = _limits(value)
        elif name in ("actuator", "drive"):
            continue  # read by _actuator, _drive
        else:
            keys = schema.keys_in(schema.PAPER_ROBOT, name)
            for key, item in value.items():
                if key not in keys:
                    raise InvalidValue(unknown_key(name, key, item, keys))
                robot[keys[key].flat] = _value(keys[key], item)
    return robot, trajectory, limits


def _value(key, value, path=None):
    """`value` checked to be of the kind of the schema's `key` (a number, a
    vector, a 3x3 matrix, or a number or "size") and within its bounds, named
    `path` (default the key's own)."""
    read = {"number": checked_number, "vector": _vector3, "matrix": _matrix3, "size": _size}[key.kind]
    path = path or key.path
    value = read(path, value)
    problem = schema.bound_problem(key, value) if key.kind in ("number", "size") and value != SIZE_IT else None
    if problem:
        raise InvalidValue(f"{path}: {problem}")
    return value


def _size(dotted, value):
    """A diameter: a positive number, or "size"."""
    if value == SIZE_IT:
        return value
    if isinstance(value, str):
        raise InvalidValue(f'{dotted}: expected a number or "{SIZE_IT}", got {describe(value)}')
    return checked_number(dotted, value)


def _leg_tables(legs, table, empty):
    """(key, values) of the robot-wide `table` (as `empty`: nothing of its own)
    and of each leg's own inline table of that name, for the checks of both."""
    return [(table, empty), *((f"leg.{leg.name}.{table}", getattr(leg, table)) for leg in legs)]


def _refuse_leg_tables(legs, table, empty, what):
    """A leg's own `table` is an error without the robot-wide one (`what`)."""
    for key, own in _leg_tables(legs, table, empty)[1:]:
        if own != empty:
            raise InvalidValue(f"{key}: set without {what}")


def _actuator(document, mechanism):
    """The ``[actuator]`` table, or None; checked with the legs' own
    ``actuator`` tables (`mechanism`'s, None for the paper's robot)."""
    legs = mechanism.legs if mechanism is not None else ()
    if "actuator" not in document:
        _refuse_leg_tables(legs, "actuator", LegActuator(), "an [actuator] table (the supply pressure and the dead "
                                                             "volumes)")
        return None
    keys = schema.keys_in(schema.ACTUATOR, "actuator")
    actuator = Actuator(**_table_values("actuator", checked_table("actuator", document["actuator"]), keys))
    supply, back = actuator.supply_pressure, actuator.return_pressure
    if not back < supply:
        raise InvalidValue(f"actuator.return_pressure: must be below actuator.supply_pressure ({supply!r}), got {back!r}")
    if actuator.valve_pressure is not None and not actuator.valve_pressure < supply - back:
        raise InvalidValue(f"actuator.valve_pressure: must be below supply_pressure - return_pressure "
                       f"({supply - back!r}), got {actuator.valve_pressure!r}")
    for prefix, own in _leg_tables(legs, "actuator", LegActuator()):
        leg = actuator.for_leg(own)
        bore, rod = leg.bore, leg.rod
        if SIZE_IT in (bore, rod) or rod < bore:
            continue
        if own.rod is None and own.bore is not None:  # the leg's own bore is the one too small
            raise InvalidValue(f"{prefix}.bore: must be above the rod ({rod!r} m), got {bore!r}")
        where = prefix if own.rod is not None else "actuator"
        raise InvalidValue(f"{where}.rod: must be below the bore ({bore!r} m), got {rod!r}")
    return actuator


def _drive(document, mechanism):
    """The ``[drive]`` table, or None; checked with the legs' own ``drive``
    tables (`mechanism`'s, None for the paper's robot): every leg's
    efficiency at most 1 and its rated speed at most its largest."""
    legs = mechanism.legs if mechanism is not None else ()
    if "drive" not in document:
        _refuse_leg_tables(legs, "drive", LegDrive(), "a [drive] table (the motor's torques and speed)")
        return None
    drive = Drive(**_table_values("drive", checked_table("drive", document["drive"]),
                                  schema.keys_in(schema.DRIVE, "drive")))
    for prefix, own in _leg_tables(legs, "drive", LegDrive()):
        resolved = drive.for_leg(own)
        where = prefix if own.efficiency is not None else "drive"
        if resolved.efficiency > 1.0:
            raise InvalidValue(f"{where}.efficiency: must be at most 1, got {resolved.efficiency!r}")
        if resolved.rated_speed is not None and resolved.rated_speed > resolved.max_speed:
            where = prefix if own.rated_speed is not None or own.max_speed is not None else "drive"
            raise InvalidValue(f"{where}.rated_speed: must be at most max_speed ({resolved.max_speed!r}), got "
                               f"{resolved.rated_speed!r}")
    return drive


def _parse_family(document, base_dir):
    """Split a TOML document of a family member into a Mechanism, a Trajectory and Limits."""
    for name, value in document.items():
        if name in schema.PAPER_TABLES:
            raise InvalidValue(f"{name}: a table of the paper's robot, not allowed with [[chain]] and [[leg]]")
        if name not in _FAMILY_TOP_LEVEL:
            raise InvalidValue(unknown_key("", name, value, _FAMILY_TOP_LEVEL))
    for name, other, what in (("chain", "leg", "the passive chain"), ("leg", "chain", "the actuated legs")):
        if name not in document:
            raise InvalidValue(f"{name}: required with [[{other}]]: {what}, as [[{name}]] tables")
    chain = tuple(ChainJoint(**_entry_values(path, entry, "chain"))
                  for path, entry in _entries(document["chain"], "chain"))
    legs = tuple(Leg(**_entry_values(path, entry, "leg")) for path, entry in _entries(document["leg"], "leg"))
    gravity = checked_number("gravity", document["gravity"]) if "gravity" in document else schema.GRAVITY.default
    platform = Platform(**_table_values("platform", checked_table("platform", document.get("platform", {})),
                                        schema.keys_in(schema.FAMILY, "platform")))
    mechanism = Mechanism(gravity=gravity, platform=platform, chain=chain, legs=legs)
    amplitudes = dict.fromkeys(mechanism.coordinates, 0.0)
    trajectory = _trajectory(checked_table("trajectory", document.get("trajectory", {})), base_dir, amplitudes)
    limits = _limits(checked_table("limits", document.get("limits", {})))
    return mechanism, trajectory, limits


def _entries(value, array):
    """[(path, table)] of the ``[[chain]]`` or ``[[leg]]`` tables: each named
    ``array.NAME`` by its name, checked to be an identifier and unique."""
    if not isinstance(value, list):
        raise InvalidValue(f"{array}: expected an array of tables ([[{array}]]), got {describe(value)}")
    if not 1 <= len(value) <= schema.MAX_COORDINATES:
        raise InvalidValue(f"{array}: expected 1 to {schema.MAX_COORDINATES} [[{array}]] tables, got {len(value)}")
    seen = {}
    entries = []
    for i, entry in enumerate(value):
        entry = checked_table(f"{array}[{i}]", entry)
        if "name" not in entry:
            raise InvalidValue(f"{array}[{i}].name: required")
        name = entry["name"]
        problem = schema.name_problem(name, coordinate=array == "chain")
        if problem:
            raise InvalidValue(f"{array}[{i}].name: {problem}, got {describe(name)}")
        if name in seen:
            raise InvalidValue(f"{array}.{name}: duplicate {_ENTRY_NOUNS[array]} name ({array}[{seen[name]}] and "
                           f"{array}[{i}])")
        seen[name] = i
        entries.append((f"{array}.{name}", entry))
    return entries


def _entry_values(path, entry, array):
    """The fields of one ``[[chain]]`` or ``[[leg]]`` entry at `path`: every
    key of its type (joint or leg kind), the absent ones at their default."""
    keys = schema.keys_in(schema.FAMILY, array)
    selector = schema.ENTRY_TYPES[array]  # "joint" or "kind"
    choices = keys[selector].choices
    if selector not in entry:
        raise InvalidValue(f"{path}.{selector}: required ({' or '.join(map(json.dumps, choices))})")
    chosen = _choice(f"{path}.{selector}", entry[selector], choices)
    for name, value in entry.items():
        if name not in keys:
            raise InvalidValue(unknown_key(path, name, value, keys))
        if not keys[name].applies_to(chosen):
            raise InvalidValue(f"{path}.{name}: a key of a {' or '.join(keys[name].only_for)} "
                               f"{_ENTRY_NOUNS[array]}, not of this {chosen} one")
    applying = {name: key for name, key in keys.items() if key.applies_to(chosen)}
    values = dict.fromkeys(keys)  # the other kind's keys stay None
    values.update(_table_values(path, entry, applying, chosen))
    for name, key in applying.items():
        if key.kind == "table":
            inline = checked_table(f"{path}.{name}", entry.get(name, {}))
            nested = schema.keys_in(schema.FAMILY, key.path)
            values[name] = _INLINE_TABLES[name](**_table_values(f"{path}.{name}", inline, nested, chosen))
    return values


def _table_values(path, table, keys, chosen=None):
    """The values of the (non-table) `keys` of `table` at `path`: given ones
    checked, absent ones at their default; unknown and missing required
    keys are errors. `chosen` is the entry's joint type or leg kind."""
    values = {}
    for name, value in table.items():
        if name not in keys:
            raise InvalidValue(unknown_key(path, name, value, keys))
    for name, key in keys.items():
        if key.kind == "table":
            continue
        if name not in table:
            if key.required:
                raise InvalidValue(f"{path}.{name}: required")
            if key.required_by(chosen):
                raise InvalidValue(f"{path}.{name}: required for a {chosen} {_ENTRY_NOUNS[key.table]}")
            values[name] = key.default
        elif key.kind in ("name", "choice"):
            values[name] = table[name]  # checked with the entry's name and type
        else:
            values[name] = _frozen(_value(key, table[name], f"{path}.{name}"))
    return values


def _frozen(value):
    """A checked vector or matrix as tuples (a Mechanism is frozen); a number as is."""
    return tuple(map(_frozen, value)) if isinstance(value, list) else value


def _choice(path, value, choices):
    """`value`, checked to be one of the strings `choices`."""
    if not isinstance(value, str) or value not in choices:
        expected = " or ".join(map(json.dumps, choices))
        raise InvalidValue(f"{path}: expected {expected}, got {describe(value)}")
    return value


def _trajectory(table, base_dir, defaults):
    """The ``[trajectory]`` table, with one ``NAME_amplitude`` per coordinate
    NAME of `defaults` (name -> default amplitude)."""
    cosine_keys = (*(f"{name}_amplitude" for name in defaults), "period", "duration", "samples")
    known = ("kind", *cosine_keys, "file")
    for key, value in table.items():
        if key not in known:
            raise InvalidValue(unknown_key("trajectory", key, value, known))
    kind = table.get("kind", "cosine")
    if kind not in ("cosine", "csv"):
        raise InvalidValue(f'trajectory.kind: expected "cosine" or "csv", got {describe(kind)}')
    if kind == "csv":
        return Trajectory(kind="csv", amplitudes=dict(defaults), file=_motion_file(table, base_dir, cosine_keys))
    if "file" in table:
        raise InvalidValue('trajectory.file: only allowed with kind = "csv"')
    values = {"amplitudes": {
        name: checked_number(f"trajectory.{name}_amplitude", table[f"{name}_amplitude"])
        if f"{name}_amplitude" in table else default for name, default in defaults.items()
    }}
    for key in ("period", "duration"):
        if key in table:
            values[key] = checked_number(f"trajectory.{key}", table[key])
            if values[key] <= 0:
                raise InvalidValue(f"trajectory.{key}: must be positive, got {values[key]!r}")
    if "samples" in table:
        samples = table["samples"]
        if isinstance(samples, bool) or not isinstance(samples, int):
            raise InvalidValue(f"trajectory.samples: expected an integer, got {describe(samples)}")
        if samples < 2:
            raise InvalidValue(f"trajectory.samples: must be at least 2, got {samples}")
        if samples > schema.MAX_SAMPLES:
            raise InvalidValue(f"trajectory.samples: must be at most {schema.MAX_SAMPLES}, got {samples}")
        values["samples"] = samples
    return Trajectory(kind="cosine", **values)


def _limits(table):
    values = {}
    for key, value in table.items():
        if key not in _LIMIT_KEYS:
            raise InvalidValue(unknown_key("limits", key, value, _LIMIT_KEYS))
        if key == "on_limit":
            if not isinstance(value, str):
                raise InvalidValue(f'limits.on_limit: expected "error" or "warn", got {describe(value)}')
            values[key] = value
        else:
            values[key] = checked_number(f"limits.{key}", value)
    try:
        return Limits(**values)
    except ValueError as problem:  # its message names the key
        raise InvalidValue(str(problem)) from None


def _motion_file(table, base_dir, cosine_keys):
    """Return the absolute path of the motion file of a ``kind = "csv"`` table."""
    for key in cosine_keys:
        if key in table:
            raise InvalidValue(
                f'trajectory.{key}: not allowed with kind = "csv"'
                " (the motion file gives the samples)"
            )
    if "file" not in table:
        raise InvalidValue('trajectory.file: required with kind = "csv"')
    name = table["file"]
    if not isinstance(name, str) or not name:
        raise InvalidValue(f"trajectory.file: expected a file name, got {describe(name)}")
    file = base_dir / name
    if not file.is_file():
        raise InvalidValue(f"trajectory.file: no such file: {file}")
    return file


def _vector3(dotted, value):
    if not isinstance(value, list) or len(value) != 3:
        raise InvalidValue(f"{dotted}: expected an array of 3 numbers, got {describe(value)}")
    return [checked_number(f"{dotted}[{i}]", item) for i, item in enumerate(value)]


def _matrix3(dotted, value):
    if not isinstance(value, list) or len(value) != 3:
        raise InvalidValue(
            f"{dotted}: expected a 3x3 array (3 arrays of 3 numbers), got {describe(value)}"
        )
    return [_vector3(f"{dotted}[{i}]", row) for i, row in enumerate(value)]


