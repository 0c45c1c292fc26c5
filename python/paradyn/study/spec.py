"""Read and check a study file (TOML): the base config, the parameters to
vary, what to evaluate and measure, the constraints, and the output.

Every problem is one :class:`~paradyn.ConfigError` line that starts with the
study file's path and names the key, e.g. ``study.toml: parameter[1].range:
expected [low, high] with low < high, got [2.0, 1.0]``; a problem of the base
config names that file too. The keys (docs/studies.md)::

    base = "paper.toml"                   # the base config, relative to this file
    output = "study-out"                  # the output folder, relative to this file
    objectives = ["peak_power", "peak_force", "worst_singularity"]   # recorded per design
    goal = "peak_power"                   # the best design is best in it; [optimise] optimises it
    pareto = ["peak_power", "worst_singularity"]                     # their Pareto front

    [sample]                              # or [optimise]
    method = "lhs"                        # "grid" (default), "random" or "lhs"
    designs = 200                         # random and lhs
    seed = 1                              # random and lhs

    [[parameter]]
    key = "platform.mass"                 # a number of the base config, by its dotted key
    range = [2.0, 12.0]                   # or values = [2.0, 5.0, 8.0]
    points = 6                            # grid only

    [[constraint]]
    objective = "peak_force"
    max = 400.0                           # and/or min

    [workspace]                           # the grid of workspace_volume
    z = [0.5, 1.2, 15]                    # from, to, points, for each coordinate
    alpha1 = [-0.8, 0.8, 17]
    alpha2 = [-0.8, 0.8, 17]

    [optimise]                            # differential evolution instead of [sample]
    population = 10                       # designs per generation per parameter
    generations = 30
    seed = 1
    tolerance = 0.01
"""

from __future__ import annotations

import difflib
import hashlib
import json
import math
import os
import pathlib
import re
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError
from ..io.config import config_from_document, read_toml
from ..io.toml_values import InvalidValue, checked_number, checked_table, describe, unknown_key
from ..robot import Robot, actuator_unit
from ..workspace import MAX_POSES, volume_unit
from .objectives import OBJECTIVES

_TOP_LEVEL = ("base", "output", "objectives", "goal", "pareto", "sample", "optimise", "parameter", "constraint",
              "workspace")
_PARAMETER_KEYS = ("key", "range", "values", "points")
_CONSTRAINT_KEYS = ("objective", "min", "max")
_SAMPLE_KEYS = ("method", "designs", "seed")
_OPTIMISE_KEYS = ("population", "generations", "seed", "tolerance")
SAMPLE_METHODS = ("grid", "random", "lhs")
"""How ``[sample]`` picks the designs: every combination of the parameters'
grids, a uniform random sample, or a Latin hypercube (scipy.stats.qmc)."""

_KEY = re.compile(r"(?P<parts>(?:[A-Za-z_][A-Za-z0-9_]*|\*)(?:\.(?:[A-Za-z_][A-Za-z0-9_]*|\*))*)(?:\[(?P<index>\d+)\])?")
_ENTRY_ARRAYS = ("chain", "leg")  # arrays of tables, whose entries a key names by their name (or * for all)


@dataclass(frozen=True)
class Parameter:
    """One varied number of the base config.

    Attributes
    ----------
    key : str
        As the study file writes it (``"platform.mass"``, ``"leg.*.piston.mass"``,
        ``"leg.A.base[2]"``): the name of its column in the results.
    targets : tuple of tuple
        Where it is set in the base document: one path of table names and
        entry indices per ``[[chain]]``/``[[leg]]`` entry it stands for.
    low, high : float or None
        Its range, or None for a list.
    points : int or None
        Values of the range in a grid.
    values : tuple of float or None
        Its list, or None for a range.
    """

    key: str
    targets: tuple
    low: float | None = None
    high: float | None = None
    points: int | None = None
    values: tuple | None = None

    def grid(self) -> np.ndarray:
        """Its values in a grid: the list, or `points` values across the range."""
        if self.values is not None:
            return np.array(self.values, dtype=np.float64)
        return np.linspace(self.low, self.high, self.points)

    def scaled(self, unit: np.ndarray) -> np.ndarray:
        """Values for numbers in [0, 1): across the range, or an item of the list each."""
        if self.values is not None:
            items = np.array(self.values, dtype=np.float64)
            return items[np.minimum((unit * len(items)).astype(np.int64), len(items) - 1)]
        return self.low + unit * (self.high - self.low)


@dataclass(frozen=True)
class Constraint:
    """``min <= objective <= max`` (either bound may be None)."""

    objective: str
    min: float | None
    max: float | None

    def violation(self, value: float) -> float:
        """How far `value` is outside, relative to the bound's size (0 inside; inf for NaN)."""
        if math.isnan(value):
            return math.inf
        excess = 0.0
        for bound, beyond in ((self.min, self.min is not None and value < self.min),
                              (self.max, self.max is not None and value > self.max)):
            if beyond:
                excess += abs(value - bound) / max(abs(bound), 1.0)
        return excess


@dataclass(frozen=True)
class Sample:
    """``[sample]``: how the designs are picked (:data:`SAMPLE_METHODS`)."""

    method: str = "grid"
    designs: int | None = None
    seed: int = 0


@dataclass(frozen=True)
class Optimise:
    """``[optimise]``: scipy's differential evolution (``popsize``, ``maxiter``, ``rng``, ``tol``)."""

    population: int = 15
    generations: int = 100
    seed: int = 0
    tolerance: float = 0.01


@dataclass(frozen=True)
class Study:
    """A checked study file.

    Attributes
    ----------
    label : str
        The path as given, which messages start with.
    base : pathlib.Path
        The base config (absolute).
    base_label : str
        The base config's path as messages name it.
    base_document : dict
        The base config as parsed TOML; each design sets its parameters in a copy.
    base_config : paradyn.Config
    base_robot : paradyn.Robot
    parameters : tuple of Parameter
    objectives : tuple of str
        The measures recorded per design (:data:`~paradyn.study.objectives.OBJECTIVES`):
        those listed, then those of the constraints, goal and Pareto front.
    constraints : tuple of Constraint
    goal : str or None
    pareto : tuple of str or None
    sample : Sample or None
        None with ``[optimise]``.
    optimise : Optimise or None
    workspace : tuple of ndarray or None
        The axes of the ``[workspace]`` grid, in the robot's coordinate order
        (an axis of one value holds its coordinate there).
    output : pathlib.Path
    fingerprint : str
        A hash of the study and base documents (and a CSV motion file): what
        ``--resume`` checks that it continues the same study.
    """

    label: str
    base: pathlib.Path
    base_label: str
    base_document: dict
    base_config: object
    base_robot: Robot
    parameters: tuple
    objectives: tuple
    constraints: tuple
    goal: str | None
    pareto: tuple | None
    sample: Sample | None
    optimise: Optimise | None
    workspace: tuple | None
    output: pathlib.Path
    fingerprint: str

    @property
    def keys(self) -> tuple:
        """The parameters' keys, in order."""
        return tuple(parameter.key for parameter in self.parameters)

    def unit(self, name) -> str:
        """The unit of the objective `name`; ``workspace_volume``'s that of
        the ``[workspace]`` grid's mapped coordinates (m^3 for positions)."""
        if name == "workspace_volume" and self.workspace is not None:
            return volume_unit(self.base_robot.joint_types, self.workspace)
        objective = OBJECTIVES[name]
        if objective.actuator_output:  # in the actuators' own units: N or N m, m or rad
            return actuator_unit(self.base_robot.actuator_joints, objective.actuator_output)
        return objective.unit


def load_study(path) -> Study:
    """Read and check the study file at `path` and its base config.

    Raises
    ------
    ConfigError
        One line starting with the study file's path and naming the key; for a
        problem of the base config, naming that file too.
    """
    label = os.fspath(path)
    source = pathlib.Path(path).absolute()
    document = read_toml(source, label)
    try:
        return _study(document, label, source)
    except InvalidValue as problem:
        raise ConfigError(f"{label}: {problem}") from None


def _study(document, label, source):
    for name, value in document.items():
        if name not in _TOP_LEVEL:
            raise InvalidValue(unknown_key("", name, value, _TOP_LEVEL))
    if "base" not in document:
        raise InvalidValue("base: required (the config file whose numbers the study varies)")
    base_name = _string("base", document["base"])
    base = source.parent / base_name
    base_label = os.fspath(pathlib.Path(label).parent / base_name)
    try:
        base_document = read_toml(base, base_label)
        base_config = config_from_document(base_document, label=base_label, source=base)
        base_robot = Robot.from_config(base_config)
    except ConfigError as error:  # it names the base config
        raise InvalidValue(f"base: {error}") from None

    optimise = _optimise(checked_table("optimise", document["optimise"])) if "optimise" in document else None
    if optimise is not None and "sample" in document:
        raise InvalidValue("sample: not with [optimise] (the optimiser picks the designs)")
    sample = None if optimise else _sample(checked_table("sample", document.get("sample", {})))
    grid = sample is not None and sample.method == "grid"
    parameters = _parameters(document.get("parameter"), base_document, base_label, base, grid, optimise is not None)

    workspace = None
    if "workspace" in document:
        workspace = _workspace(checked_table("workspace", document["workspace"]), base_robot)
    constraints = _constraints(document.get("constraint", []))
    goal = _objective("goal", document["goal"]) if "goal" in document else None
    if optimise is not None and goal is None:
        raise InvalidValue("goal: required with [optimise] (the objective it optimises)")
    pareto = None
    if "pareto" in document:
        pareto = tuple(_objective_list("pareto", document["pareto"]))
        if len(pareto) != 2 or pareto[0] == pareto[1]:
            raise InvalidValue(f"pareto: expected two different objectives, got {describe(document['pareto'])}")
    if "objectives" in document:
        listed = _objective_list("objectives", document["objectives"])
    else:  # everything it can measure
        listed = [name for name, o in OBJECTIVES.items() if not o.workspace or workspace is not None]
    named = (*listed, *(c.objective for c in constraints), *([goal] if goal else []), *(pareto or ()))
    objectives = tuple(dict.fromkeys(named))
    for name in objectives:
        if OBJECTIVES[name].workspace and workspace is None:
            raise InvalidValue(f"objectives: {name} needs a [workspace] table (the grid of poses to map)")

    folder = pathlib.Path(label).parent  # as the user named it, for messages
    output = folder / (_string("output", document["output"]) if "output" in document else f"{source.stem}-out")
    return Study(label=label, base=base, base_label=base_label, base_document=base_document,
                 base_config=base_config, base_robot=base_robot,
                 parameters=parameters, objectives=objectives, constraints=constraints, goal=goal, pareto=pareto,
                 sample=sample, optimise=optimise, workspace=workspace, output=output,
                 fingerprint=_fingerprint(document, base_document, base_config))


def _parameters(value, base_document, base_label, base, grid, optimise):
    if value is None:
        raise InvalidValue("parameter: required: the numbers to vary, as [[parameter]] tables")
    if not isinstance(value, list) or not value:
        raise InvalidValue(f"parameter: expected [[parameter]] tables, got {describe(value)}")
    parameters = []
    for i, entry in enumerate(value):
        path = f"parameter[{i}]"
        entry = checked_table(path, entry)
        for name, item in entry.items():
            if name not in _PARAMETER_KEYS:
                raise InvalidValue(unknown_key(path, name, item, _PARAMETER_KEYS))
        if "key" not in entry:
            raise InvalidValue(f"{path}.key: required (the dotted key of a number of the base config)")
        key = _string(f"{path}.key", entry["key"])
        if key in (p.key for p in parameters):
            raise InvalidValue(f"{path}.key: {key} is also an earlier parameter's")
        targets = _targets(f"{path}.key", key, base_document, base_label)
        if ("range" in entry) == ("values" in entry):
            raise InvalidValue(f"{path}: expected one of range = [low, high] or values = [...]")
        if "values" in entry:
            if optimise:
                raise InvalidValue(f"{path}.values: [optimise] varies ranges only")
            if "points" in entry:
                raise InvalidValue(f"{path}.points: only with a range (the list gives the values)")
            items = entry["values"]
            if not isinstance(items, list) or not items:
                raise InvalidValue(f"{path}.values: expected a non-empty array of numbers, got {describe(items)}")
            parameter = Parameter(key, targets, values=tuple(checked_number(f"{path}.values[{j}]", v)
                                                             for j, v in enumerate(items)))
        else:
            bounds = entry["range"]
            if not (isinstance(bounds, list) and len(bounds) == 2):
                raise InvalidValue(f"{path}.range: expected [low, high], got {describe(bounds)}")
            low, high = (checked_number(f"{path}.range[{j}]", v) for j, v in enumerate(bounds))
            if not low < high:
                raise InvalidValue(f"{path}.range: expected [low, high] with low < high, got [{low!r}, {high!r}]")
            points = None
            if grid:
                if "points" not in entry:
                    raise InvalidValue(f"{path}.points: required for a range in a grid")
                points = _integer(f"{path}.points", entry["points"], 2)
            elif "points" in entry:
                raise InvalidValue(f"{path}.points: only in a grid (sample.method = \"grid\")")
            parameter = Parameter(key, targets, low=low, high=high, points=points)
        first = parameter.values[0] if parameter.values else parameter.low
        try:  # the key names a number of the config: its reader says so or names what is wrong
            config_from_document(with_values(base_document, [(parameter, first)]), label=base_label, source=base)
        except ConfigError as error:
            raise InvalidValue(f"{path}.key: {key} = {first!r}: {error}") from None
        parameters.append(parameter)
    return tuple(parameters)


def _targets(path, key, document, base_label):
    """The paths in `document` that `key` sets: ``*`` and entry names expanded to entry indices."""
    match = _KEY.fullmatch(key)
    if not match:
        raise InvalidValue(f"{path}: expected a dotted config key (platform.mass, leg.A.cylinder.mass, "
                       f"leg.*.base[2]), got {describe(key)}")
    parts = match["parts"].split(".")
    if parts[0] in _ENTRY_ARRAYS and not isinstance(document.get(parts[0]), list):
        raise InvalidValue(f"{path}: {base_label} has no [[{parts[0]}]] tables")
    targets = [()]
    node_of = {(): document}
    for i, part in enumerate(parts):
        dotted = ".".join(parts[: i + 1])
        expanded = []
        for target in targets:
            node = node_of[target]
            if i == 1 and parts[0] in _ENTRY_ARRAYS:
                names = [entry.get("name") if isinstance(entry, dict) else None for entry in node]
                if part == "*":
                    chosen = range(len(node))
                elif part in names:
                    chosen = [names.index(part)]
                else:
                    known = ", ".join(str(n) for n in names)
                    raise InvalidValue(f"{path}: {dotted}: no [[{parts[i - 1]}]] named {part} in {base_label} "
                                   f"(its {parts[i - 1]} names: {known})")
                for j in chosen:
                    expanded.append(target + (j,))
                    node_of[target + (j,)] = node[j]
                continue
            if part == "*":
                raise InvalidValue(f"{path}: {dotted}: * stands for every entry of [[chain]] or [[leg]]")
            if node is not None and not isinstance(node, dict):
                raise InvalidValue(f"{path}: {'.'.join(parts[:i])} is not a table in {base_label}")
            expanded.append(target + (part,))
            node_of[target + (part,)] = None if node is None else node.get(part)
        targets = expanded
    if parts[-1] in _ENTRY_ARRAYS or any(isinstance(node_of[t], list) and match["index"] is None for t in targets):
        raise InvalidValue(f"{path}: {key} is not a number (an array: name a component, {key}[0])")
    if match["index"] is not None:
        index = int(match["index"])
        for target in targets:
            vector = node_of[target]
            if not isinstance(vector, list):
                raise InvalidValue(f"{path}: {match['parts']} is not an array in {base_label} (set it there to vary "
                               "one of its components)")
            if index >= len(vector):
                raise InvalidValue(f"{path}: {match['parts']} has {len(vector)} components in {base_label}, "
                               f"not [{index}]")
        targets = [target + (index,) for target in targets]
    return tuple(targets)


def with_values(document, assignments):
    """A copy of `document` with each ``(parameter, value)`` of `assignments`
    set at the parameter's targets. Only the tables and arrays on the way are
    copied; `document` is left as it was."""
    root = dict(document)
    copied = {id(root)}
    for parameter, value in assignments:
        for target in parameter.targets:
            node = root
            for part in target[:-1]:
                child = node[part] if isinstance(part, int) or part in node else {}
                if id(child) not in copied:
                    child = list(child) if isinstance(child, list) else dict(child)
                    copied.add(id(child))
                    node[part] = child
                node = child
            node[target[-1]] = value
    return root


def _sample(table):
    _known("sample", table, _SAMPLE_KEYS)
    method = table.get("method", "grid")
    if method not in SAMPLE_METHODS:
        raise InvalidValue(f"sample.method: expected {' or '.join(map(json.dumps, SAMPLE_METHODS))}, "
                       f"got {describe(method)}")
    if method == "grid":
        for key in ("designs", "seed"):
            if key in table:
                raise InvalidValue(f"sample.{key}: not with method = \"grid\" (every combination of the grids)")
        return Sample()
    if "designs" not in table:
        raise InvalidValue(f"sample.designs: required with method = \"{method}\"")
    return Sample(method, _integer("sample.designs", table["designs"], 1),
                  _integer("sample.seed", table.get("seed", 0), 0))


def _optimise(table):
    _known("optimise", table, _OPTIMISE_KEYS)
    values = {}
    for key, least in (("population", 1), ("generations", 1), ("seed", 0)):
        if key in table:
            values[key] = _integer(f"optimise.{key}", table[key], least)
    if "tolerance" in table:
        values["tolerance"] = checked_number("optimise.tolerance", table["tolerance"])
        if not values["tolerance"] > 0:
            raise InvalidValue(f"optimise.tolerance: must be positive, got {values['tolerance']!r}")
    return Optimise(**values)


def _workspace(table, robot):
    names = robot.coordinates
    _known("workspace", table, names)
    axes = []
    for name in names:
        if name not in table:
            raise InvalidValue(f"workspace.{name}: required: [from, to, points], or one value to hold it at (the "
                               f"base robot's coordinates are {', '.join(names)})")
        value = table[name]
        if not isinstance(value, list):
            axes.append(np.array([checked_number(f"workspace.{name}", value)]))
            continue
        if len(value) != 3:
            raise InvalidValue(f"workspace.{name}: expected [from, to, points] or a number, got {describe(value)}")
        low, high = checked_number(f"workspace.{name}[0]", value[0]), checked_number(f"workspace.{name}[1]", value[1])
        points = _integer(f"workspace.{name}[2]", value[2], 2)
        if not low < high:
            raise InvalidValue(f"workspace.{name}: expected from < to, got {low!r} and {high!r}")
        axes.append(np.linspace(low, high, points))
    if all(len(axis) == 1 for axis in axes):
        raise InvalidValue("workspace: every coordinate held at one value; give at least one [from, to, points]")
    if math.prod(len(axis) for axis in axes) > MAX_POSES:
        raise InvalidValue(f"workspace: {math.prod(len(axis) for axis in axes)} poses: at most {MAX_POSES}")
    return tuple(axes)


def _constraints(value):
    if not isinstance(value, list):
        raise InvalidValue(f"constraint: expected [[constraint]] tables, got {describe(value)}")
    constraints = []
    for i, entry in enumerate(value):
        path = f"constraint[{i}]"
        entry = checked_table(path, entry)
        _known(path, entry, _CONSTRAINT_KEYS)
        if "objective" not in entry:
            raise InvalidValue(f"{path}.objective: required")
        objective = _objective(f"{path}.objective", entry["objective"])
        bounds = {key: checked_number(f"{path}.{key}", entry[key]) if key in entry else None for key in ("min", "max")}
        if bounds["min"] is None and bounds["max"] is None:
            raise InvalidValue(f"{path}: expected min, max or both")
        if None not in bounds.values() and bounds["min"] > bounds["max"]:
            raise InvalidValue(f"{path}: min {bounds['min']!r} above max {bounds['max']!r}")
        constraints.append(Constraint(objective, **bounds))
    return tuple(constraints)


def _objective(path, value):
    if not isinstance(value, str) or value not in OBJECTIVES:
        close = difflib.get_close_matches(str(value), list(OBJECTIVES), n=1)
        hint = f" (did you mean {close[0]}?)" if close else ""
        raise InvalidValue(f"{path}: expected an objective ({', '.join(OBJECTIVES)}), got {describe(value)}{hint}")
    return value


def _objective_list(path, value):
    if not isinstance(value, list) or not value:
        raise InvalidValue(f"{path}: expected a non-empty array of objectives, got {describe(value)}")
    return [_objective(f"{path}[{i}]", item) for i, item in enumerate(value)]


def _fingerprint(document, base_document, base_config):
    """A hash of what the results depend on: the study (less its output), the base config, a CSV motion."""
    kept = {key: value for key, value in document.items() if key != "output"}
    digest = hashlib.sha256(json.dumps([kept, base_document], sort_keys=True, default=str).encode())
    if base_config.trajectory.file is not None:
        digest.update(base_config.trajectory.file.read_bytes())
    return digest.hexdigest()


def _known(path, table, keys):
    for name, value in table.items():
        if name not in keys:
            raise InvalidValue(unknown_key(path, name, value, keys))


def _string(path, value):
    if not isinstance(value, str) or not value:
        raise InvalidValue(f"{path}: expected a non-empty string, got {describe(value)}")
    return value


def _integer(path, value, least):
    if isinstance(value, bool) or not isinstance(value, int):
        raise InvalidValue(f"{path}: expected an integer, got {describe(value)}")
    if value < least:
        raise InvalidValue(f"{path}: must be at least {least}, got {value}")
    return value
