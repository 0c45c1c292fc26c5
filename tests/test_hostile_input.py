"""Hostile input: paradyn never gives a wrong number silently.

Property-based tests (hypothesis, derandomized so that every run tries the
same examples) over the four ways in: the config parser, the CSV motion
reader, the Python API and the command line. Every input either gives
finite, self-consistent numbers or a :class:`paradyn.ParadynError` whose
``str()`` is one line naming a key, a file line or a sample's time; never
another exception type, a NaN or an infinity in an output, a traceback or a
half-written results.csv.
"""

import codecs
import contextlib
import json
import math
import pathlib
import re
import subprocess
import sys
import tempfile
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import paradyn
from paradyn import schema
from paradyn.cli import main
from paradyn.errors import LimitError
from paradyn.io.config import Trajectory
from paradyn.limits import LimitMonitor, Limits
from paradyn.runner import MotionSource
from paradyn.schema import ROBOT_KEYS

# Reproducible in CI: the same examples on every run, no example database.
HOSTILE = settings(
    derandomize=True,
    database=None,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)

DOTTED_KEYS = tuple(ROBOT_KEYS.values())
NUMBER_KEYS = tuple(key for key in DOTTED_KEYS if key not in ("platform.com", "platform.inertia"))
SAMPLE_WHERE = re.compile(r"t = \S+ s \(sample \d+\)(, leg [ABC])?")
LINE_WHERE = re.compile(r": line \d+")


def one_line(error):
    """str(error), checked to be a single non-empty line."""
    text = str(error)
    assert text.strip(), repr(error)
    assert "\n" not in text and "\r" not in text, repr(text)
    return text


def note(what):
    """hypothesis.event() (coverage statistics) when inside a hypothesis test."""
    with contextlib.suppress(Exception):
        event(what)


@contextlib.contextmanager
def scratch():
    """A fresh folder per hypothesis example (tmp_path is shared by all)."""
    with tempfile.TemporaryDirectory(prefix="paradyn-hostile-") as folder:
        yield pathlib.Path(folder)


# --------------------------------------------------------------------------
# TOML writing

def toml_value(value):
    """`value` as TOML text: floats by repr (exact), nested arrays inline."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(value)


def toml_document(doc, *, dotted_top=False):
    """A {table: {key: value}} (plus top-level "gravity") document as TOML.

    With `dotted_top`, tables are written as dotted keys at the top level
    (``geometry.platform_edge = 0.7``), which TOML reads the same."""
    lines = []
    if "gravity" in doc:
        lines.append(f"gravity = {toml_value(doc['gravity'])}")
    for table, keys in doc.items():
        if table == "gravity":
            continue
        if dotted_top:
            lines += [f"{table}.{key} = {toml_value(value)}" for key, value in keys.items()]
        else:
            lines.append(f"[{table}]")
            lines += [f"{key} = {toml_value(value)}  # {table}" for key, value in keys.items()]
    return "\n".join(lines) + "\n"


def encode(text, *, crlf=False):
    return (text.replace("\n", "\r\n") if crlf else text).encode("utf-8")


# --------------------------------------------------------------------------
# Valid configurations: every key of the schema, sane physical ranges

def number(lo, hi):
    """A float in [lo, hi], or sometimes an integer (TOML ints are numbers too)."""
    floats = st.floats(lo, hi, allow_nan=False, allow_infinity=False)
    ints = st.integers(math.ceil(lo), math.floor(hi)) if math.floor(hi) >= math.ceil(lo) else floats
    return st.one_of(floats, floats, floats, ints)


RANGES = {
    "gravity": (-20.0, 20.0),
    "geometry.platform_edge": (0.3, 1.2),
    "geometry.passive_link_length": (0.3, 1.0),
    "geometry.cylinder_length": (0.5, 2.0),
    "geometry.piston_length": (0.8, 2.0),
    "geometry.cylinder_offset": (0.05, 0.5),
    "geometry.base_offset": (0.02, 0.3),
    "geometry.base_radius": (0.8, 3.0),
    "passive_link.mass": (0.1, 20.0),
    "friction.viscous": (0.0, 500.0),
    "friction.coulomb": (0.0, 100.0),
    "friction.velocity_scale": (1e-4, 0.1),
    "cylinder.mass": (0.1, 20.0),
    "cylinder.com": (0.0, 2.0),
    "cylinder.inertia_transverse": (0.01, 2.0),
    "cylinder.inertia_axial": (0.0, 0.6),
    "piston.mass": (0.1, 20.0),
    "piston.com": (0.0, 2.0),
    "piston.inertia_transverse": (0.01, 2.0),
    "piston.inertia_axial": (0.0, 0.6),
    "platform.mass": (0.1, 20.0),
}
LIMIT_RANGES = {
    "stroke_min": (-0.6, 0.0),
    "stroke_max": (0.01, 0.8),
    "force_max": (1.0, 1e4),
    "hooke_angle_max": (0.05, 1.5),
    "ball_angle_max": (0.05, 3.0),
    "platform_tilt_max": (0.05, 1.5),
    "singularity_condition": (10.0, 1e12),
}
COSINE_RANGES = {
    "z_amplitude": (-0.3, 0.3),
    "alpha1_amplitude": (-0.5, 0.5),
    "alpha2_amplitude": (-0.5, 0.5),
    "period": (0.5, 10.0),
    "duration": (0.1, 10.0),
}


def test_ranges_cover_the_schema():
    """Every robot key of the schema has a generator (platform.com and
    platform.inertia below), so no key goes untested."""
    assert set(RANGES) | {"platform.com", "platform.inertia"} == set(DOTTED_KEYS)
    assert set(LIMIT_RANGES) | {"on_limit"} == {f for f in Limits.__dataclass_fields__}
    assert set(COSINE_RANGES) | {"samples"} | {"kind", "file"} == set(schema.keys_in(schema.PAPER, "trajectory"))


@st.composite
def valid_documents(draw):
    """A random valid config as {table: {key: value}}, any subset of keys."""
    doc = {}
    for dotted, (lo, hi) in RANGES.items():
        if draw(st.booleans()):
            table, _, key = dotted.rpartition(".")
            value = draw(number(lo, hi))
            if table:
                doc.setdefault(table, {})[key] = value
            else:
                doc[key] = value
    if draw(st.booleans()):
        doc.setdefault("platform", {})["com"] = draw(st.lists(number(-0.2, 0.2), min_size=3, max_size=3))
    if draw(st.booleans()):
        a = np.array(draw(st.lists(st.floats(-1, 1), min_size=9, max_size=9))).reshape(3, 3)
        inertia = 0.2 * (a @ a.T + 0.05 * np.eye(3))
        inertia = (inertia + inertia.T) / 2
        doc.setdefault("platform", {})["inertia"] = inertia.tolist()
    trajectory = {}
    for key, (lo, hi) in COSINE_RANGES.items():
        if draw(st.booleans()):
            trajectory[key] = draw(number(lo, hi))
            if key in ("period", "duration") and trajectory[key] == 0:
                trajectory[key] = hi
    # Short runs: the properties are about every sample, not about many.
    trajectory["samples"] = draw(st.integers(2, 40))
    if draw(st.booleans()):
        trajectory["kind"] = "cosine"
    doc["trajectory"] = trajectory
    limits = {}
    for key, (lo, hi) in LIMIT_RANGES.items():
        if draw(st.integers(0, 2)) == 0:
            limits[key] = draw(st.floats(lo, hi))
    if "stroke_min" in limits and "stroke_max" in limits and limits["stroke_min"] >= limits["stroke_max"]:
        del limits["stroke_min"]
    if draw(st.booleans()):
        limits["on_limit"] = draw(st.sampled_from(["error", "warn"]))
    if limits:
        doc["limits"] = limits
    return doc


def flat_robot(doc):
    """The Config.robot that `doc` should give."""
    robot = {}
    for flat, dotted in ROBOT_KEYS.items():
        table, _, key = dotted.rpartition(".")
        source = doc.get(table, {}) if table else doc
        if key in source:
            value = source[key]
            robot[flat] = (np.asarray(value, dtype=float).tolist() if isinstance(value, list) else float(value))
    return robot


def check_run(robot, config, method):
    """Run the config's trajectory; finite results or a one-line domain error
    naming a sample. Returns the Results or None."""
    try:
        motion = MotionSource(config.trajectory, robot).whole()
        results = robot.run(motion, method=method, limits=config.limits if config.limits.checked else None)
    except paradyn.ParadynError as error:
        assert isinstance(error, (paradyn.MotionError, paradyn.PoseError)), repr(error)
        text = one_line(error)
        # A pose names its sample; eq. (5) names its sample or its parameter.
        assert SAMPLE_WHERE.search(text) or (
            isinstance(error, paradyn.MotionError) and re.match(r"(period|\w+_amplitude|home_height): ", text)
        ), text
        note(f"run: {type(error).__name__}")
        return None
    note("run: finite results")
    assert_finite_results(results, len(motion.t))
    assert_consistent(robot, results)
    if not config.limits.checked:
        return results
    try:
        flags = LimitMonitor(config.limits, robot.legs).update(results)
    except (paradyn.PoseError, LimitError) as error:
        assert SAMPLE_WHERE.search(one_line(error)), str(error)
        assert "limits." in str(error), str(error)
        note(f"limits: {type(error).__name__}")
        return results
    assert flags.shape == (len(motion.t),) and flags.dtype == bool
    if config.limits.on_limit == "error":
        assert not flags.any()
    return results


def assert_finite_results(results, n):
    """Every array of the Results is finite and has N samples."""
    assert len(results) > 40
    for name, array in results.items():
        array = np.asarray(array)
        assert array.dtype == (bool if name == "limit_violated" else np.float64), name
        assert array.shape[:1] == (n,), (name, array.shape)
        assert np.isfinite(array).all(), f"{name} not finite: {array}"


def assert_consistent(robot, results):
    """Identities every correct evaluation satisfies, so that a finite but
    wrong number would not pass either."""
    if len(results["t"]) == 0:
        return
    model = robot.model
    l3_l5 = model.paper.parameters.piston_length + model.paper.parameters.cylinder_offset
    leg = results["ball_joint"] - results["base_joint"]
    length = np.linalg.norm(leg, axis=-1)
    scale = 1 + np.abs(length)
    np.testing.assert_array_less(np.abs(length - l3_l5 - results["stroke"]) / scale, 1e-9)
    np.testing.assert_array_less(np.abs(np.linalg.norm(results["leg_axis"], axis=-1) - 1), 1e-9)
    np.testing.assert_array_less(np.abs(results["power"] - results["force"] * results["stroke_rate"]),
                                 1e-9 * (1 + np.abs(results["power"])))
    cond = np.maximum(results["jacobian_cond"], results["leg_cond"].max(axis=1))
    well = cond < 1e8
    # Energy balance: d/dt (kinetic + potential) equals the actuators' power less the friction's.
    friction = results["friction"] * results["stroke_rate"] if "friction" in results else 0.0
    total = (results["power"] - friction).sum(axis=1)
    gap = np.abs(total - results["mechanical_power"])
    size = 1 + np.abs(results["power"]).sum(axis=1) + np.abs(results["mechanical_power"])
    bound = 1e-10 + 1e-12 * cond
    assert (gap[well] <= bound[well] * size[well]).all(), (gap / size)[well].max()


@settings(HOSTILE, max_examples=150)
@given(doc=valid_documents(), dotted_top=st.booleans(), crlf=st.booleans(),
       method=st.sampled_from(paradyn.METHODS),
       motion=st.one_of(st.none(), st.none(), st.deferred(lambda: valid_motions())))
def test_valid_config_gives_a_robot_and_finite_results(doc, dotted_top, crlf, method, motion):
    """Any valid config, with a cosine or (a third of the time) a CSV
    trajectory: it reads back as written, and its robot is made and run, or
    refused with a one-line error naming a key, or a sample's time."""
    with scratch() as folder:
        if motion is not None:
            (folder / "motion.csv").write_text(csv_text(*motion))
            doc["trajectory"] = {"kind": "csv", "file": "motion.csv"}
        path = folder / "robot.toml"
        path.write_bytes(encode(toml_document(doc, dotted_top=dotted_top), crlf=crlf))
        config = paradyn.load_config(path)
        assert config.robot == flat_robot(doc)
        for key, value in doc["trajectory"].items():
            expected = folder / value if key == "file" else value
            if key.endswith("_amplitude"):
                assert config.trajectory.amplitudes[key.removesuffix("_amplitude")] == expected
            else:
                assert getattr(config.trajectory, key) == expected
        for key, value in doc.get("limits", {}).items():
            assert getattr(config.limits, key) == value
        try:
            robot = paradyn.Robot(**config.robot)
        except paradyn.ConfigError as error:
            text = one_line(error)
            assert any(key in text for key in DOTTED_KEYS), text
            note(f"Robot: ConfigError {text.split(' ')[0]}")
            return
        note(f"trajectory: {config.trajectory.kind}")
        check_run(robot, config, method)


EXTREMES = [1e308, -1e308, 1.7976931348623157e308, 1e-308, -1e-308, 5e-324, 0.0, -0.0, 2**70, -(2**70),
            2**64, 10**400, 1e-300, 1e300]


@settings(HOSTILE, max_examples=200)
@given(dotted=st.sampled_from(NUMBER_KEYS + tuple(f"trajectory.{k}" for k in COSINE_RANGES)
                              + tuple(f"limits.{k}" for k in LIMIT_RANGES)),
       value=st.sampled_from(EXTREMES), method=st.sampled_from(paradyn.METHODS))
def test_huge_and_tiny_numbers(dotted, value, method):
    """1e308, 1e-308, -0.0, 2**70, ... in any numeric key: a one-line
    ConfigError naming the key, or a Robot whose run is finite or fails with
    a one-line error naming a sample. Never an overflowed number."""
    table, _, key = dotted.rpartition(".")
    doc = {"trajectory": {"samples": 11}}
    if table:
        doc.setdefault(table, {})[key] = value
    else:
        doc[key] = value
    with scratch() as folder:
        path = folder / "extreme.toml"
        path.write_bytes(encode(toml_document(doc)))
        try:
            config = paradyn.load_config(path)
        except paradyn.ConfigError as error:
            text = one_line(error)
            assert text.startswith(f"{path}: {dotted}"), text
            return
    try:
        robot = paradyn.Robot(**config.robot)
    except paradyn.ConfigError as error:
        text = one_line(error)
        assert any(k in text for k in DOTTED_KEYS), text
        return
    check_run(robot, config, method)


@pytest.mark.parametrize("key, value", [
    ("geometry.platform_edge", 1e308),
    ("geometry.platform_edge", 1e-308),
    ("geometry.cylinder_length", 1e-200),
])
def test_derived_default_errors_name_the_key_set(tmp_path, key, value):
    table, _, name = key.partition(".")
    path = tmp_path / "derived.toml"
    path.write_text(f"[{table}]\n{name} = {value!r}\n")
    with pytest.raises(paradyn.ConfigError) as caught:
        paradyn.Robot(**paradyn.load_config(path).robot)
    assert key in str(caught.value), str(caught.value)


# --------------------------------------------------------------------------
# Malformed configurations: always a one-line ConfigError naming the file

TEXT = st.text(st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=12)
WRONG_FOR_NUMBER = st.one_of(
    TEXT,
    st.sampled_from(["nan", "inf", "1.0", "-0.0", "1e308", ""]),
    st.booleans(),
    st.lists(st.floats(-10, 10), max_size=4),
    st.fixed_dictionaries({"a": st.floats(-1, 1)}),
    st.sampled_from([math.nan, math.inf, -math.inf, 10**400, -(10**400)]),
)


CONFIG_FAULTS = ("wrong type", "wrong shape", "unknown key", "unknown table", "duplicate", "bom", "binary",
                 "bad trajectory", "bad limits", "syntax")


def finite_number(x):
    """Whether the config parser takes `x` as a number."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return False
    try:
        return math.isfinite(float(x))
    except OverflowError:
        return False


@st.composite
def malformed_configs(draw, kind=None):
    """(bytes, kind) of a config that load_config must refuse: a random
    valid config with one fault of `kind` (default: any)."""
    doc = draw(valid_documents())
    kind = kind or draw(st.sampled_from(CONFIG_FAULTS))
    crlf = draw(st.booleans())
    if kind == "wrong type":
        dotted = draw(st.sampled_from(NUMBER_KEYS + tuple(f"trajectory.{k}" for k in COSINE_RANGES)
                                      + tuple(f"limits.{k}" for k in LIMIT_RANGES)))
        table, _, key = dotted.rpartition(".")
        value = draw(WRONG_FOR_NUMBER)
        (doc.setdefault(table, {}) if table else doc)[key] = value
    elif kind == "wrong shape":
        key = draw(st.sampled_from(["com", "inertia"]))
        value = draw(st.one_of(
            st.floats(-1, 1),
            st.lists(st.floats(-1, 1), max_size=5).filter(lambda v: key == "inertia" or len(v) != 3),
            st.lists(st.lists(st.floats(-1, 1), max_size=4), max_size=4).filter(
                lambda v: key == "com" or len(v) != 3 or any(len(r) != 3 for r in v)),
            st.lists(WRONG_FOR_NUMBER, min_size=3, max_size=3).filter(lambda v: not all(map(finite_number, v))),
            TEXT, st.booleans(),
        ))
        doc.setdefault("platform", {})[key] = value
    elif kind == "unknown key":
        table = draw(st.sampled_from(["geometry", "passive_link", "cylinder", "piston", "platform",
                                      "trajectory", "limits"]))
        known = {key.name for key in schema.PAPER}
        key = draw(st.from_regex(r"[a-z_]{1,12}", fullmatch=True).filter(lambda k: k not in known))
        doc.setdefault(table, {})[key] = draw(st.floats(0.1, 1))
    elif kind == "unknown table":
        name = draw(st.from_regex(r"[a-z]{1,10}", fullmatch=True).filter(
            lambda k: k not in ("geometry", "cylinder", "piston", "platform", "trajectory", "limits", "gravity")))
        doc[name] = {"mass": 1.0}
    elif kind == "bad trajectory":
        trajectory = doc["trajectory"]
        choice = draw(st.sampled_from(["samples", "period", "duration", "kind", "file"]))
        if choice == "samples":
            trajectory["samples"] = draw(st.one_of(st.integers(max_value=1), st.integers(min_value=10**8 + 1),
                                                   st.floats(2, 100), st.booleans(), TEXT))
        elif choice in ("period", "duration"):
            trajectory[choice] = draw(st.floats(-1e3, 0.0))
        elif choice == "kind":
            trajectory["kind"] = draw(TEXT.filter(lambda k: k not in ("cosine", "csv")))
        else:
            trajectory.update(kind="csv", file=draw(st.sampled_from(["no-such-file.csv", "", "."])))
            for key in COSINE_RANGES:
                trajectory.pop(key, None)
            trajectory.pop("samples", None)
    elif kind == "bad limits":
        limits = doc.setdefault("limits", {})
        choice = draw(st.sampled_from(["positive", "order", "on_limit", "condition"]))
        if choice == "positive":
            limits[draw(st.sampled_from(["force_max", "hooke_angle_max", "ball_angle_max",
                                         "platform_tilt_max"]))] = draw(st.floats(-10, 0))
        elif choice == "order":
            limits["stroke_min"] = draw(st.floats(0, 1))
            limits["stroke_max"] = limits["stroke_min"] - draw(st.floats(0, 1))
        elif choice == "on_limit":
            limits["on_limit"] = draw(st.one_of(TEXT.filter(lambda k: k not in ("error", "warn")),
                                                st.booleans(), st.floats(0, 1)))
        else:
            limits["singularity_condition"] = draw(st.floats(-10, 1))
    text = toml_document(doc)
    if kind == "duplicate":
        lines = [line for line in text.splitlines() if " = " in line]
        line = draw(st.sampled_from(lines))
        text = text.replace(line + "\n", line + "\n" + line + "\n", 1)
    elif kind == "syntax":
        text += draw(st.sampled_from(["[geometry\n", "x = \n", "= 1\n", "[trajectory]\n", "a = [1,\n",
                                      "gravity = 1.0\n", "b = 1 2\n", "'unterminated = 1\n"]))
    data = encode(text, crlf=crlf)
    if kind == "bom":
        data = codecs.BOM_UTF8 + data
    elif kind == "binary":
        junk = draw(st.binary(min_size=1, max_size=64))
        data = draw(st.sampled_from([b"\xff", b"\x80\x00", b"\xc3\x28"])) + junk + data
    return data, kind


@pytest.mark.parametrize("kind", CONFIG_FAULTS)
@settings(HOSTILE, max_examples=40)
@given(data=st.data())
def test_malformed_config_is_one_line_config_error(kind, data):
    data, kind = data.draw(malformed_configs(kind), label="case")
    with scratch() as folder:
        path = folder / "bad.toml"
        path.write_bytes(data)
        with pytest.raises(paradyn.ConfigError) as caught:
            paradyn.load_config(path)
    text = one_line(caught.value)
    assert text.startswith(f"{path}: "), text


@pytest.mark.parametrize("data", [
    b"", b"\n\n", b"   \n", b"# only a comment\n", b"\r\n", b"[geometry]\n[platform]\n",
], ids=repr)
def test_empty_config_is_the_papers_example(tmp_path, data):
    """An empty file is valid by design (paradyn.schema: every key is optional)."""
    path = tmp_path / "empty.toml"
    path.write_bytes(data)
    config = paradyn.load_config(path)
    assert config.robot == {} and config.trajectory == Trajectory() and config.limits == Limits()


@settings(HOSTILE, max_examples=30)
@given(doc=valid_documents())
def test_crlf_reads_like_lf(doc):
    """CRLF line ends are valid TOML: the same Config as with LF."""
    with scratch() as folder:
        lf, crlf = folder / "lf.toml", folder / "crlf.toml"
        lf.write_bytes(encode(toml_document(doc)))
        crlf.write_bytes(encode(toml_document(doc), crlf=True))
        a, b = paradyn.load_config(lf), paradyn.load_config(crlf)
    assert (a.robot, a.trajectory, a.limits) == (b.robot, b.trajectory, b.limits)


@pytest.mark.parametrize("value", [
    "1e308", "1e-308", "-0.0", str(2**70), "0", "-1.0",
])
def test_robot_rejects_or_accepts_every_extreme_mass(tmp_path, value):
    """A mass of 0 or -0.0 is refused naming the key; 1e-308 kg works."""
    path = tmp_path / "mass.toml"
    path.write_text(f"[cylinder]\nmass = {value}\n[trajectory]\nsamples = 5\n")
    config = paradyn.load_config(path)
    if float(value) <= 0:
        with pytest.raises(paradyn.ConfigError, match=r"^cylinder\.mass must be positive"):
            paradyn.Robot(**config.robot)
    else:
        check_run(paradyn.Robot(**config.robot), config, "virtual_powers")


# --------------------------------------------------------------------------
# CSV motions

COLUMNS = ("t", "z", "alpha1", "alpha2")
DERIVATIVES = ("z_dot", "alpha1_dot", "alpha2_dot", "z_ddot", "alpha1_ddot", "alpha2_ddot")


@st.composite
def valid_motions(draw):
    """(header, rows of floats) of a valid motion CSV, columns in any order."""
    n = draw(st.integers(6, 30))
    t0 = draw(st.floats(-100, 100))
    steps = draw(st.lists(st.floats(1e-3, 10), min_size=n - 1, max_size=n - 1))
    t = np.concatenate([[t0], t0 + np.cumsum(steps)])
    assume(np.all(np.diff(t) > 0))
    names = list(COLUMNS) + (list(DERIVATIVES) if draw(st.booleans()) else [])
    names = draw(st.permutations(names))
    values = {name: draw(st.lists(st.floats(-10, 10), min_size=n, max_size=n)) for name in names if name != "t"}
    values["t"] = t.tolist()
    rows = [[values[name][k] for name in names] for k in range(n)]
    return list(names), rows


def csv_text(header, rows, *, space=False, blank_lines=()):
    sep = ", " if space else ","
    lines = [sep.join(header)] + [sep.join(repr(v) if isinstance(v, float) else str(v) for v in row)
                                  for row in rows]
    for k in sorted(blank_lines, reverse=True):
        lines.insert(min(k, len(lines)), "")
    return "\n".join(lines) + "\n"


@settings(HOSTILE, max_examples=60)
@given(motion=valid_motions(), bom=st.booleans(), crlf=st.booleans(), space=st.booleans(),
       blanks=st.lists(st.integers(1, 40), max_size=3))
def test_valid_motion_round_trips(motion, bom, crlf, space, blanks):
    header, rows = motion
    data = encode(csv_text(header, rows, space=space, blank_lines=blanks), crlf=crlf)
    with scratch() as folder:
        path = folder / "motion.csv"
        path.write_bytes((codecs.BOM_UTF8 if bom else b"") + data)
        read = paradyn.read_motion_csv(path)
    table = np.array(rows)
    column = {name: table[:, j] for j, name in enumerate(header)}
    np.testing.assert_array_equal(read.t, column["t"])
    np.testing.assert_array_equal(read.q, np.column_stack([column[n] for n in COLUMNS[1:]]))
    if "z_dot" in header:
        np.testing.assert_array_equal(read.qd, np.column_stack([column[n] for n in DERIVATIVES[:3]]))
        np.testing.assert_array_equal(read.qdd, np.column_stack([column[n] for n in DERIVATIVES[3:]]))
    for array in (read.t, read.q, read.qd, read.qdd):
        assert array.dtype == np.float64 and np.isfinite(array).all()
    assert read.q.shape == read.qd.shape == read.qdd.shape == (len(rows), 3)


BAD_CELLS = st.sampled_from(["nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e309", "-1e400", "", "abc",
                             "0x10", "1.2.3", "--1", "1e", "true", "None", "1,5"])


MOTION_FAULTS = ("unsorted", "repeated", "bad cell", "empty", "blank", "header only", "binary", "not utf8",
                 "missing column", "extra column", "duplicated column", "partial derivatives", "ragged",
                 "too few", "no header", "unnamed column")


@st.composite
def malformed_motions(draw, kind=None):
    """(bytes, kind) of a motion file that read_motion_csv must refuse: a
    random valid motion with one fault of `kind` (default: any), with or
    without a BOM and CRLF line ends."""
    header, rows = draw(valid_motions())
    rows = [list(row) for row in rows]
    kind = kind or draw(st.sampled_from(MOTION_FAULTS))
    ti = header.index("t")
    if kind == "unsorted":
        k = draw(st.integers(1, len(rows) - 1))
        rows[k][ti] = rows[k - 1][ti] - draw(st.floats(0, 100))
    elif kind == "repeated":
        k = draw(st.integers(1, len(rows) - 1))
        rows[k][ti] = rows[k - 1][ti]
    elif kind == "bad cell":
        k, j = draw(st.integers(0, len(rows) - 1)), draw(st.integers(0, len(header) - 1))
        rows[k][j] = draw(BAD_CELLS)
    elif kind == "missing column":
        drop = draw(st.sampled_from(COLUMNS))
        j = header.index(drop)
        header = header[:j] + header[j + 1:]
        rows = [row[:j] + row[j + 1:] for row in rows]
    elif kind == "extra column":
        name = draw(st.from_regex(r"[a-z_]{1,10}", fullmatch=True).filter(
            lambda n: n not in COLUMNS + DERIVATIVES))
        j = draw(st.integers(0, len(header)))
        header = header[:j] + [name] + header[j:]
        rows = [row[:j] + [0.0] + row[j:] for row in rows]
    elif kind == "duplicated column":
        name = draw(st.sampled_from(header))
        header = header + [name]
        rows = [row + [row[header.index(name)]] for row in rows]
    elif kind == "partial derivatives":
        present = [n for n in DERIVATIVES if n in header]
        if present:
            drop = draw(st.sampled_from(present))
            j = header.index(drop)
            header = header[:j] + header[j + 1:]
            rows = [row[:j] + row[j + 1:] for row in rows]
        else:
            header = header + ["z_dot"]
            rows = [row + [0.0] for row in rows]
    elif kind == "ragged":
        k = draw(st.integers(0, len(rows) - 1))
        rows[k] = rows[k][:-1] if draw(st.booleans()) else rows[k] + [1.0]
    elif kind == "too few":
        limit = 1 if any(n in header for n in DERIVATIVES) else 5
        rows = rows[:draw(st.integers(0, limit))]
    elif kind == "unnamed column":
        header = header + [""]
        rows = [row + [0.0] for row in rows]
    text = csv_text(header, rows, space=draw(st.booleans()))
    if kind == "no header":
        text = text.split("\n", 1)[1]
    elif kind == "empty":
        text = ""
    elif kind == "blank":
        text = draw(st.sampled_from(["\n", "   \n\n", " , , \n", "\t\n"]))
    elif kind == "header only":
        text = text.split("\n", 1)[0] + "\n"
    data = encode(text, crlf=draw(st.booleans()))
    if draw(st.booleans()):
        data = codecs.BOM_UTF8 + data
    if kind == "binary":
        cut = draw(st.integers(0, len(data)))
        data = data[:cut] + b"\x00" + draw(st.binary(max_size=32)) + data[cut:]
    elif kind == "not utf8":
        cut = draw(st.integers(0, len(data)))
        data = data[:cut] + draw(st.sampled_from([b"\xff", b"\xc3\x28", b"\xe2\x82", b"\x80"])) + data[cut:]
    return data, kind


@pytest.mark.parametrize("kind", MOTION_FAULTS)
@settings(HOSTILE, max_examples=25)
@given(data=st.data())
def test_malformed_motion_is_one_line_motion_error(kind, data):
    data, kind = data.draw(malformed_motions(kind), label="case")
    with scratch() as folder:
        path = folder / "bad.csv"
        path.write_bytes(data)
        with pytest.raises(paradyn.MotionError) as caught:
            paradyn.read_motion_csv(path)
    text = one_line(caught.value)
    assert text.startswith(f"{path}: "), text


@pytest.mark.parametrize("times", [
    [i * 1e-300 for i in range(8)],  # the spline's derivatives overflow
    [i * 5e-324 for i in range(1, 9)],  # subnormal steps: scipy refuses its own matrix
    [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 6.0 + 1e-15],
], ids=["1e-300 steps", "subnormal steps", "one tiny step"])
def test_spline_that_overflows_is_a_motion_error(tmp_path, times):
    """Positions only: the quintic spline's derivatives are either finite or
    a MotionError naming the file, never NaN, inf or a scipy traceback."""
    path = tmp_path / "close.csv"
    path.write_text("t,z,alpha1,alpha2\n" + "".join(f"{t!r},{0.75 + 0.01 * k},0,0\n" for k, t in enumerate(times)))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            motion = paradyn.read_motion_csv(path)
        except paradyn.MotionError as error:
            assert one_line(error).startswith(f"{path}: ")
            return
    assert all(np.isfinite(a).all() for a in (motion.qd, motion.qdd))


@pytest.mark.parametrize("kwargs", [
    {"period": 1e-308}, {"period": 5e-324}, {"z_amplitude": 1e308}, {"alpha1_amplitude": -1e308},
    {"z_amplitude": math.nan}, {"period": math.inf}, {"home_height": math.inf},
], ids=repr)
def test_cosine_motion_that_overflows_is_a_motion_error(kwargs):
    """Eq. (5) with parameters that overflow: one MotionError naming the
    parameter or the sample, and no RuntimeWarning."""
    kwargs = {"home_height": 0.75, **kwargs}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(paradyn.MotionError) as caught:
            paradyn.cosine_motion(np.linspace(0, 3, 7), **kwargs)
    text = one_line(caught.value)
    assert any(name in text for name in kwargs) or SAMPLE_WHERE.search(text), text


def test_cosine_motion_over_huge_times_is_a_motion_error():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(paradyn.MotionError, match=r"^t = \S+ s \(sample \d+\)"):
            paradyn.cosine_motion(np.linspace(0, 1e308, 5), home_height=0.75)


# --------------------------------------------------------------------------
# The Python API

@pytest.fixture(scope="module")
def robot():
    return paradyn.Robot()


def evaluate_checked(robot, q, qd, qdd, t=None, method="virtual_powers"):
    """robot.evaluate: finite results of N samples, or a one-line ParadynError."""
    try:
        results = robot.evaluate(q, qd, qdd, t=t, method=method)
    except (paradyn.MotionError, paradyn.PoseError) as error:
        text = one_line(error)
        if isinstance(error, paradyn.PoseError):
            assert SAMPLE_WHERE.match(text), text
        return error
    assert_finite_results(results, len(results["t"]))
    assert_consistent(robot, results)
    return results


SHAPES = st.one_of(
    st.tuples(st.integers(0, 6), st.just(3)),
    st.tuples(st.integers(0, 6), st.integers(0, 5)),
    st.tuples(st.integers(0, 6)),
    st.tuples(st.integers(0, 3), st.integers(0, 4), st.integers(0, 4)),
    st.just(()),
)
DTYPES = st.sampled_from([np.float64, np.float32, np.int64, np.int8, np.uint16, np.bool_, np.complex128,
                          np.str_, np.bytes_, object, "datetime64[s]", np.float16])
ELEMENTS = st.one_of(st.floats(-2, 2), st.floats(allow_nan=True, allow_infinity=True),
                     st.sampled_from([1e200, -1e200, 1e154, math.nan, math.inf, 0.0]))


@st.composite
def hostile_arrays(draw, base):
    """An array for q, qd or qdd: half the time float64 of the right shape
    (values possibly nan, inf or huge), else any dtype and shape."""
    if draw(st.booleans()):
        dtype, shape = np.dtype(np.float64), (len(base), 3)
    else:
        dtype, shape = np.dtype(draw(DTYPES)), draw(SHAPES)
    if dtype.kind == "f":
        with np.errstate(over="ignore"):  # float16 overflows to inf: one more hostile value
            values = draw(hnp.arrays(np.float64, shape, elements=ELEMENTS)).astype(dtype)
    elif dtype.kind in "iub":
        values = draw(hnp.arrays(dtype, shape))
    elif dtype.kind == "c":
        values = draw(hnp.arrays(np.float64, shape, elements=st.floats(-2, 2))) + 1j
    elif dtype.kind in "US":
        values = np.full(shape, "0.1", dtype=dtype)
    elif dtype.kind == "M":
        values = np.zeros(shape, dtype=dtype)
    else:
        items = st.sampled_from([None, "x", 1, 0.5, [1, 2], 1j, math.nan])
        values = np.empty(shape, dtype=object)
        for index in np.ndindex(*shape):
            values[index] = draw(items)
    if dtype.kind == "f" and values.ndim == 2 and values.shape[1] == 3 and len(values) <= len(base):
        values = values + base[: len(values)]
    return values


@settings(HOSTILE, max_examples=400)
@given(data=st.data(), method=st.sampled_from(paradyn.METHODS))
def test_evaluate_hostile_arrays(robot, data, method):
    """Any shapes, dtypes and values: finite results or MotionError/PoseError."""
    home = np.array([[robot.home_height, 0.0, 0.0]] * 6)
    which = data.draw(st.sampled_from(["q", "qd", "qdd", "all"]))
    n = data.draw(st.integers(0, 6))
    arrays = {"q": home[:n].copy(), "qd": np.zeros((n, 3)), "qdd": np.zeros((n, 3))}
    for name in (["q", "qd", "qdd"] if which == "all" else [which]):
        arrays[name] = data.draw(hostile_arrays(home[:n]), label=name)
    t = data.draw(st.one_of(st.none(), st.none(), hnp.arrays(np.float64, n, elements=st.floats(-10, 10)),
                            hnp.arrays(np.float64, st.integers(0, 6), elements=ELEMENTS)), label="t")
    outcome = evaluate_checked(robot, arrays["q"], arrays["qd"], arrays["qdd"], t=t, method=method)
    event(f"evaluate: {type(outcome).__name__}")
    clean = all(np.asarray(a).dtype.kind in "fiu" and np.asarray(a).ndim == 2 and np.asarray(a).shape[1:] == (3,)
                and np.isfinite(np.asarray(a, dtype=float)).all() for a in arrays.values())
    same_n = len({np.asarray(a).shape[0] for a in arrays.values() if np.asarray(a).ndim})
    t_ok = t is None or (np.shape(t) == (n,) and np.isfinite(t).all())
    if clean and same_n == 1 and t_ok and all(len(a) == n for a in arrays.values()):
        assert not isinstance(outcome, paradyn.MotionError), outcome


@settings(HOSTILE, max_examples=250)
@given(q=hnp.arrays(np.float64, (12, 3), elements=st.floats(-10, 10)),
       qd=hnp.arrays(np.float64, (12, 3), elements=st.floats(-10, 10)),
       qdd=hnp.arrays(np.float64, (12, 3), elements=st.floats(-10, 10)),
       method=st.sampled_from(paradyn.METHODS))
def test_poses_far_outside_the_workspace(robot, q, qd, qdd, method):
    """z in [-5, 5], angles in [-10, 10]: finite, consistent results or PoseError."""
    q = q * [0.5, 1.0, 1.0]
    outcome = evaluate_checked(robot, q, qd, qdd, method=method)
    event(f"evaluate: {type(outcome).__name__}")
    assert not isinstance(outcome, paradyn.MotionError), outcome


@settings(HOSTILE, max_examples=80)
@given(scale=st.sampled_from([1e200, 1e154, 1e100, 1e50, 1e-200, 1e-320]),
       where=st.sampled_from(["q", "qd", "qdd"]), column=st.integers(0, 2),
       method=st.sampled_from(paradyn.METHODS))
def test_huge_values(robot, scale, where, column, method):
    """A huge (or tiny) value in one coordinate: finite results or PoseError."""
    arrays = {"q": np.array([[robot.home_height, 0.1, -0.1]] * 3), "qd": np.full((3, 3), 0.2),
              "qdd": np.full((3, 3), -0.3)}
    arrays[where][1, column] = scale
    outcome = evaluate_checked(robot, arrays["q"], arrays["qd"], arrays["qdd"], method=method)
    assert not isinstance(outcome, paradyn.MotionError), outcome


@pytest.mark.parametrize("method", paradyn.METHODS)
def test_newton_euler_residual_overflow_is_a_pose_error(robot, method):
    """qdd = 1e200 used to return newton_euler_residual = inf silently."""
    q = np.array([[robot.home_height, 0.0, 0.0]])
    outcome = evaluate_checked(robot, q, np.zeros((1, 3)), np.full((1, 3), 1e200), method=method)
    if method == "newton_euler":
        assert isinstance(outcome, paradyn.PoseError), outcome


@pytest.mark.parametrize("value", [
    np.array([[0.75 + 1j, 0, 0]]), np.array([[True, False, False]]), [["0.75", "0", "0"]],
    [[0.75, 0], [0, 0, 0]], np.array([[None, 0, 0]], dtype=object), np.zeros((1, 3), dtype="datetime64[s]"),
], ids=["complex", "bool", "strings", "ragged", "object None", "datetime"])
def test_evaluate_one_refuses_non_numbers(robot, value):
    with pytest.raises((paradyn.MotionError, paradyn.PoseError)) as caught:
        robot.evaluate_one(value.reshape(-1) if isinstance(value, np.ndarray) else value, [0, 0, 0], [0, 0, 0])
    one_line(caught.value)


# --------------------------------------------------------------------------
# The command line

def run_cli(capsys, argv):
    """main(argv) in-process: (code, stdout, stderr); any warning fails (it
    would be printed to stderr, a second line)."""
    capsys.readouterr()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert not caught, [str(w.message) for w in caught]
    return code, out, err


def assert_cli_error(code, out, err, out_dir):
    assert code == 2, (code, err)
    assert err.startswith("paradyn: error: "), err
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert "Traceback" not in err
    assert not (out_dir / "results.csv").exists()
    if out_dir.exists():  # nor a temporary file beside it
        assert not list(out_dir.glob(".results.csv.*"))


MOTION_HEADER = "t,z,alpha1,alpha2\n"
GOOD_ROWS = "".join(f"{0.1 * k!r},{0.75 + 0.01 * k!r},{0.01 * k!r},0\n" for k in range(8))
CLI_CASES = {
    "wrong type": ("[platform]\nmass = \"5\"\n", None),
    "nan": ("gravity = nan\n", None),
    "bool": ("[geometry]\nplatform_edge = true\n", None),
    "unknown key": ("[geometry]\nplatfrom_edge = 0.7\n", None),
    "duplicate": ("gravity = 1.0\ngravity = 2.0\n", None),
    "bom": ("\ufeffgravity = 9.81\n", None),
    "binary": (b"\x89PNG\r\n\x1a\n\x00\x00\xff", None),
    "negative zero mass": ("[platform]\nmass = -0.0\n", None),
    "no base radius": ("[geometry]\npassive_link_length = 3.0\n", None),
    "tiny period": ("[trajectory]\nperiod = 1e-308\nsamples = 5\n", None),
    "huge amplitude": ("[trajectory]\nz_amplitude = 1e308\nsamples = 5\n", None),
    "huge duration": ("[trajectory]\nduration = 1e308\nsamples = 5\n", None),
    "huge mass": ("[platform]\nmass = 1e308\n[trajectory]\nsamples = 5\n", None),
    "singular legs": ("[geometry]\npiston_length = 1180591620717411303424\n[trajectory]\nsamples = 5\n", None),
    "limit": ("[limits]\nforce_max = 1.0\n[trajectory]\nsamples = 5\n", None),
    "singularity threshold": ("[limits]\nsingularity_condition = 1.5\n[trajectory]\nsamples = 5\n", None),
    "csv missing": ('[trajectory]\nkind = "csv"\nfile = "absent.csv"\n', None),
    "csv unsorted": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n', MOTION_HEADER + "0,0.75,0,0\n0,0.75,0,0\n"),
    "csv nan": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n', MOTION_HEADER + GOOD_ROWS + "9,nan,0,0\n"),
    "csv empty": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n', ""),
    "csv binary": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n', b"\x00\x01\x02"),
    "csv ragged": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n', MOTION_HEADER + GOOD_ROWS + "1,2\n"),
    "csv columns": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n', "t,z,z,alpha2\n" + GOOD_ROWS),
    "csv subnormal steps": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n',
                            MOTION_HEADER + "".join(f"{k * 5e-324!r},0.75,0,0\n" for k in range(1, 9))),
    "csv bom crlf bad": ('[trajectory]\nkind = "csv"\nfile = "m.csv"\n',
                         ("\ufeff" + MOTION_HEADER + GOOD_ROWS + "2,abc,0,0\n").replace("\n", "\r\n")),
}


def write_case(folder, config, motion):
    (folder / "bad.toml").write_bytes(config if isinstance(config, bytes) else config.encode())
    if motion is not None:
        (folder / "m.csv").write_bytes(motion if isinstance(motion, bytes) else motion.encode())
    return folder / "bad.toml"


@pytest.mark.parametrize("name", CLI_CASES)
def test_cli_malformed_input_is_one_line_exit_2(capsys, tmp_path, name):
    path = write_case(tmp_path, *CLI_CASES[name])
    out_dir = tmp_path / "out"
    code, out, err = run_cli(capsys, ["run", path, "--out", out_dir, "--quiet"])
    assert_cli_error(code, out, err, out_dir)


@settings(HOSTILE, max_examples=40)
@given(case=malformed_configs(), reactions=st.booleans())
def test_cli_random_malformed_configs(capsys, case, reactions):
    data, _ = case
    with scratch() as folder:
        path = folder / "bad.toml"
        path.write_bytes(data)
        out_dir = folder / "out"
        code, out, err = run_cli(capsys, ["run", path, "--out", out_dir, "--quiet"]
                                 + (["--reactions"] if reactions else []))
        assert_cli_error(code, out, err, out_dir)
        assert out == ""


@settings(HOSTILE, max_examples=40)
@given(case=malformed_motions())
def test_cli_random_malformed_motions(capsys, case):
    data, _ = case
    with scratch() as folder:
        (folder / "m.csv").write_bytes(data)
        path = write_case(folder, '[trajectory]\nkind = "csv"\nfile = "m.csv"\n', None)
        out_dir = folder / "out"
        code, out, err = run_cli(capsys, ["run", path, "--out", out_dir, "--quiet"])
        assert_cli_error(code, out, err, out_dir)
        assert str(folder / "m.csv") in err


@pytest.mark.parametrize("argv", [
    ["run", "--bogus"], ["run", "a.toml", "b.toml"], ["walk"], [], ["run", "--on-limit", "maybe"],
], ids=repr)
def test_cli_usage_errors(capsys, tmp_path, argv):
    code, out, err = run_cli(capsys, argv)
    assert_cli_error(code, out, err, tmp_path)
    assert "--help" in err


def test_cli_keeps_an_earlier_run(capsys, tmp_path):
    """A failing run leaves the results.csv of an earlier run as it was."""
    out_dir = tmp_path / "out"
    good = tmp_path / "good.toml"
    good.write_text("[trajectory]\nsamples = 5\n")
    code, _, err = run_cli(capsys, ["run", good, "--out", out_dir, "--quiet"])
    assert code == 0, err
    before = (out_dir / "results.csv").read_bytes()
    path = write_case(tmp_path, *CLI_CASES["tiny period"])
    code, out, err = run_cli(capsys, ["run", path, "--out", out_dir, "--quiet"])
    assert code == 2 and out == "" and err.count("\n") == 1 and err.startswith("paradyn: error: ")
    assert (out_dir / "results.csv").read_bytes() == before
    assert not [p.name for p in out_dir.iterdir() if p.name.startswith(".")]


@pytest.mark.parametrize("name", ["tiny period", "csv subnormal steps"])
def test_cli_subprocess_one_line(tmp_path, name):
    """The real command, warnings and all: one line on stderr, exit code 2.
    (Both inputs used to print RuntimeWarnings or a scipy traceback.)"""
    path = write_case(tmp_path, *CLI_CASES[name])
    out_dir = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "paradyn", "run", str(path), "--out", str(out_dir), "--quiet"],
                          check=False, capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == ""
    assert proc.stderr.startswith("paradyn: error: ") and proc.stderr.count("\n") == 1, proc.stderr
    assert "Traceback" not in proc.stderr and "Warning" not in proc.stderr
    assert not out_dir.exists()
