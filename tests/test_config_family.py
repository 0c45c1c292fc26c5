"""Tests of the config of a mechanism-family member: [[chain]], [[leg]] and
[platform] read into a paradyn.mechanism.Mechanism, types and structure
checked, one-line errors naming the key (geometry is the model's to check)."""

import dataclasses
import json
import math
import os
import pathlib
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_cli import assert_one_line_error, run

import paradyn
from paradyn import schema
from paradyn.errors import ConfigError
from paradyn.mechanism import ChainJoint, Crank, Leg, Mechanism, Platform, Rod, Slider, Tube

FAMILY_EXAMPLE = """\
gravity = 9.81
[platform]
origin = [0.0, 0.0, 0.75]
mass = 5.0
com = [0.0, 0.0, 0.0]
inertia = [[0.117, 0, 0], [0, 0.117, 0], [0, 0, 0.234]]

[[chain]]
name = "z"
joint = "prismatic"
axis = [0.0, 0.0, 1.0]
home = 0.75
mass = 1.0
com = [0.0, 0.0, 0.425]
inertia = [[0, 0, 0], [0, 0, 0], [0, 0, 0]]
[[chain]]
name = "alpha1"
joint = "revolute"
axis = [1.0, 0.0, 0.0]
point = [0.0, 0.0, 0.75]

[[leg]]
name = "A"
kind = "UPS"
base = [1.732, 0.0, 0.0]
platform = [0.433, 0.0, 0.0]
hooke_axis = [1.0, 0.0, 0.0]
closed_length = 1.5
cylinder = { mass = 2.5, com = 0.6, inertia_transverse = 0.3, inertia_axial = 0.0 }
piston = { mass = 1.5, com = 0.625, inertia_transverse = 0.1953125, inertia_axial = 0.0 }

[[leg]]
name = "D"
kind = "PUS"
base = [0.6, 0.0, 1.0]
platform = [0.2, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
hooke_axis = [1.0, 0.0, 0.0]
slider = { mass = 2.0 }
rod = { mass = 1.0, com = 0.3, inertia_transverse = 0.03, inertia_axial = 0.0 }
"""

ZERO33 = ((0.0, 0.0, 0.0),) * 3


def write(tmp_path, text, name="robot.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def raises_one_line(path, match):
    """load_config(path) raises one line: ``<path>: <message matching `match`>``."""
    with pytest.raises(ConfigError) as info:
        paradyn.load_config(path)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{os.fspath(path)}: "), message
    assert re.fullmatch(match, message.removeprefix(f"{os.fspath(path)}: ")), message
    return message


def test_the_family_example_is_read_into_a_mechanism(tmp_path):
    config = paradyn.load_config(write(tmp_path, FAMILY_EXAMPLE))
    assert config.robot == {} and config.label == os.fspath(tmp_path / "robot.toml")
    assert config.mechanism == Mechanism(
        gravity=9.81,
        platform=Platform(origin=(0.0, 0.0, 0.75), mass=5.0, com=(0.0, 0.0, 0.0),
                          inertia=((0.117, 0.0, 0.0), (0.0, 0.117, 0.0), (0.0, 0.0, 0.234))),
        chain=(
            ChainJoint(name="z", joint="prismatic", axis=(0.0, 0.0, 1.0), point=None, home=0.75, mass=1.0,
                       com=(0.0, 0.0, 0.425), inertia=ZERO33),
            ChainJoint(name="alpha1", joint="revolute", axis=(1.0, 0.0, 0.0), point=(0.0, 0.0, 0.75), home=0.0,
                       mass=0.0, com=None, inertia=ZERO33),
        ),
        legs=(
            Leg(name="A", kind="UPS", base=(1.732, 0.0, 0.0), platform=(0.433, 0.0, 0.0),
                hooke_axis=(1.0, 0.0, 0.0), ball_axis=(0.0, 0.0, 1.0), closed_length=1.5,
                cylinder=Tube(mass=2.5, com=0.6, inertia_transverse=0.3, inertia_axial=0.0, length=None),
                piston=Tube(mass=1.5, com=0.625, inertia_transverse=0.1953125, inertia_axial=0.0, length=None),
                axis=None, rod_length=None, slider=None, rod=None),
            Leg(name="D", kind="PUS", base=(0.6, 0.0, 1.0), platform=(0.2, 0.0, 0.0),
                hooke_axis=(1.0, 0.0, 0.0), ball_axis=(0.0, 0.0, 1.0), closed_length=None, cylinder=None,
                piston=None, axis=(0.0, 0.0, 1.0), rod_length=None, slider=Slider(mass=2.0),
                rod=Rod(mass=1.0, com=0.3, inertia_transverse=0.03, inertia_axial=0.0)),
        ),
    )
    assert config.mechanism.coordinates == ("z", "alpha1") and config.mechanism.leg_names == ("A", "D")
    assert type(config.mechanism.platform.inertia[0][1]) is float  # TOML integers become floats
    assert config.trajectory.amplitudes == {"z": 0.0, "alpha1": 0.0}


def test_the_paper_form_has_no_mechanism():
    assert paradyn.load_config().mechanism is None


MINIMAL = """\
[[chain]]
name = "x"
joint = "prismatic"
axis = [1, 0, 0]
[[leg]]
name = "A"
kind = "UPS"
base = [1, 0, 0]
platform = [0.2, 0, 0]
hooke_axis = [0, 0, 1]
"""


def test_absent_keys_take_the_schema_s_defaults_or_the_model_s(tmp_path):
    mechanism = paradyn.load_config(write(tmp_path, MINIMAL)).mechanism
    assert mechanism.gravity == 9.81
    assert mechanism.platform == Platform(origin=(0.0, 0.0, 0.0), mass=0.0, com=(0.0, 0.0, 0.0), inertia=None)
    assert mechanism.chain[0] == ChainJoint(name="x", joint="prismatic", axis=(1.0, 0.0, 0.0), point=None,
                                            home=0.0, mass=0.0, com=None, inertia=ZERO33)
    default_tube = Tube(mass=0.0, com=None, inertia_transverse=None, inertia_axial=0.0, length=None)
    assert mechanism.legs[0].cylinder == mechanism.legs[0].piston == default_tube
    assert mechanism.legs[0].closed_length is None and mechanism.legs[0].ball_axis == (0.0, 0.0, 1.0)


@pytest.mark.parametrize(("data_class", "table"), [
    (Platform, "platform"), (ChainJoint, "chain"), (Leg, "leg"), (Tube, "leg.cylinder"), (Tube, "leg.piston"),
    (Slider, "leg.slider"), (Rod, "leg.rod"), (Crank, "leg.crank"),
])
def test_the_mechanism_s_fields_are_the_schema_s_keys(data_class, table):
    assert [f.name for f in dataclasses.fields(data_class)] == list(schema.keys_in(schema.FAMILY, table))


def test_a_cosine_trajectory_has_one_amplitude_per_chain_coordinate(tmp_path):
    text = MINIMAL.replace('name = "x"', 'name = "yaw"') + "[trajectory]\nyaw_amplitude = 0.2\nperiod = 2\n"
    trajectory = paradyn.load_config(write(tmp_path, text)).trajectory
    assert trajectory.amplitudes == {"yaw": 0.2} and trajectory.period == 2.0


def test_a_csv_trajectory_of_a_family_member(tmp_path):
    (tmp_path / "motion.csv").write_text("t,x\n0,0\n1,1\n")
    text = MINIMAL + '[trajectory]\nkind = "csv"\nfile = "motion.csv"\n'
    trajectory = paradyn.load_config(write(tmp_path, text)).trajectory
    assert trajectory.kind == "csv" and trajectory.file == tmp_path / "motion.csv"


def replaced(text, old, new):
    assert old in text, old
    return text.replace(old, new, 1)


LEG_C = '[[leg]]\nname = "C"\nkind = "UPS"\nbase = [0, 1, 0]\nplatform = [0, 0.2, 0]\nhooke_axis = [0, 0, 1]\n'


@pytest.mark.parametrize(("text", "match"), [
    # unknown keys and tables, with the hint of the paper's form
    (replaced(FAMILY_EXAMPLE, "axis = [1.0, 0.0, 0.0]\npoint", "axes = [1.0, 0.0, 0.0]\npoint"),
     r"chain\.alpha1\.axes: unknown key \(did you mean chain\.alpha1\.axis\?\)"),
    (replaced(FAMILY_EXAMPLE, "cylinder = { mass = 2.5", "cylinder = { mas = 2.5"),
     r"leg\.A\.cylinder\.mas: unknown key \(did you mean leg\.A\.cylinder\.mass\?\)"),
    (replaced(FAMILY_EXAMPLE, "origin =", "orign ="),
     r"platform\.orign: unknown key \(did you mean platform\.origin\?\)"),
    (FAMILY_EXAMPLE + "[legs]\nmass = 1\n", r"legs: unknown table \(did you mean leg\?\)"),
    # types
    (replaced(FAMILY_EXAMPLE, "axis = [0.0, 0.0, 1.0]\nhooke", "axis = 1\nhooke"),
     r"leg\.D\.axis: expected an array of 3 numbers, got integer 1"),
    (replaced(FAMILY_EXAMPLE, "home = 0.75", 'home = "high"'), r'chain\.z\.home: expected a number, got string "high"'),
    (replaced(FAMILY_EXAMPLE, "base = [1.732, 0.0, 0.0]", "base = [1.732, 0.0, true]"),
     r"leg\.A\.base\[2\]: expected a number, got boolean true"),
    (replaced(FAMILY_EXAMPLE, "[0, 0.117, 0], [0, 0, 0.234]]", "[0, 0.117], [0, 0, 0.234]]"),
     r"platform\.inertia\[1\]: expected an array of 3 numbers, got array of 2 items"),
    (replaced(FAMILY_EXAMPLE, "inertia = [[0, 0, 0], [0, 0, 0], [0, 0, 0]]", "inertia = [0, 0, 0]"),
     r"chain\.z\.inertia\[0\]: expected an array of 3 numbers, got integer 0"),
    (replaced(FAMILY_EXAMPLE, "slider = { mass = 2.0 }", "slider = 2.0"),
     r"leg\.D\.slider: expected a table, got float 2\.0"),
    (replaced(FAMILY_EXAMPLE, "closed_length = 1.5", "closed_length = nan"),
     r"leg\.A\.closed_length: expected a finite number, got float nan"),
    (replaced(FAMILY_EXAMPLE, "gravity = 9.81", 'gravity = "9.81"'), r'gravity: expected a number, got string "9\.81"'),
    # names
    (replaced(FAMILY_EXAMPLE, 'name = "alpha1"\n', ""), r"chain\[1\]\.name: required"),
    (replaced(FAMILY_EXAMPLE, 'name = "alpha1"', 'name = "1a"'),
     r"chain\[1\]\.name: expected an identifier \(\[A-Za-z_\]\[A-Za-z0-9_\]\*\), got string \"1a\""),
    (replaced(FAMILY_EXAMPLE, 'name = "alpha1"', 'name = "t"'),
     r'chain\[1\]\.name: "t" is the time column, got string "t"'),
    (replaced(FAMILY_EXAMPLE, 'name = "alpha1"', 'name = "z_dot"'),
     r"chain\[1\]\.name: must not end in _dot or _ddot \(the names of its rates\), got string \"z_dot\""),
    (replaced(FAMILY_EXAMPLE, 'name = "D"', "name = 4"), r"leg\[1\]\.name: expected an identifier .*, got integer 4"),
    (replaced(FAMILY_EXAMPLE, 'name = "alpha1"', 'name = "z"'),
     r"chain\.z: duplicate joint name \(chain\[0\] and chain\[1\]\)"),
    (FAMILY_EXAMPLE + LEG_C + LEG_C, r"leg\.C: duplicate leg name \(leg\[2\] and leg\[3\]\)"),
    # joint types and leg kinds, and the keys of each
    (replaced(FAMILY_EXAMPLE, 'kind = "PUS"', 'kind = "UPU"'),
     r'leg\.D\.kind: expected "UPS" or "PUS" or "RUS", got string "UPU"'),
    (replaced(FAMILY_EXAMPLE, 'kind = "PUS"\n', ""), r'leg\.D\.kind: required \("UPS" or "PUS" or "RUS"\)'),
    (replaced(FAMILY_EXAMPLE, 'joint = "revolute"', 'joint = "hinge"'),
     r'chain\.alpha1\.joint: expected "revolute" or "prismatic", got string "hinge"'),
    (replaced(FAMILY_EXAMPLE, "closed_length = 1.5", "closed_length = 1.5\naxis = [0, 0, 1]"),
     r"leg\.A\.axis: a key of a PUS or RUS leg, not of this UPS one"),
    (replaced(FAMILY_EXAMPLE, "slider = { mass = 2.0 }", "piston = { mass = 2.0 }"),
     r"leg\.D\.piston: a key of a UPS leg, not of this PUS one"),
    (replaced(FAMILY_EXAMPLE, "slider = { mass = 2.0 }", "closed_length = 1.0"),
     r"leg\.D\.closed_length: a key of a UPS leg, not of this PUS one"),
    (replaced(FAMILY_EXAMPLE, "closed_length = 1.5", "closed_length = 1.5\nrod_length = 1.5"),
     r"leg\.A\.rod_length: a key of a PUS or RUS leg, not of this UPS one"),
    # required keys
    (replaced(FAMILY_EXAMPLE, "hooke_axis = [1.0, 0.0, 0.0]\nclosed", "closed"), r"leg\.A\.hooke_axis: required"),
    (replaced(FAMILY_EXAMPLE, "axis = [0.0, 0.0, 1.0]\nhooke", "hooke"), r"leg\.D\.axis: required for a PUS leg"),
    (replaced(FAMILY_EXAMPLE, "point = [0.0, 0.0, 0.75]\n", ""),
     r"chain\.alpha1\.point: required for a revolute joint"),
    (replaced(FAMILY_EXAMPLE, "axis = [0.0, 0.0, 1.0]\nhome", "home"), r"chain\.z\.axis: required"),
    # the structure of the document
    ("[geometry]\nplatform_edge = 0.8\n" + FAMILY_EXAMPLE,
     r"geometry: a table of the paper's robot, not allowed with \[\[chain\]\] and \[\[leg\]\]"),
    (FAMILY_EXAMPLE + "[cylinder]\nmass = 1.0\n",
     r"cylinder: a table of the paper's robot, not allowed with \[\[chain\]\] and \[\[leg\]\]"),
    (FAMILY_EXAMPLE.split("[[leg]]")[0], r"leg: required with \[\[chain\]\]: the actuated legs, as \[\[leg\]\] tables"),
    ("[[leg]]" + FAMILY_EXAMPLE.split("[[leg]]", 1)[1],
     r"chain: required with \[\[leg\]\]: the passive chain, as \[\[chain\]\] tables"),
    ("chain = []\n" + "[[leg]]" + FAMILY_EXAMPLE.split("[[leg]]", 1)[1],
     r"chain: expected 1 to 6 \[\[chain\]\] tables, got 0"),
    ("chain = [1]\n" + "[[leg]]" + FAMILY_EXAMPLE.split("[[leg]]", 1)[1],
     r"chain\[0\]: expected a table, got integer 1"),
    ("[chain]\nname = 'z'\n" + "[[leg]]" + FAMILY_EXAMPLE.split("[[leg]]", 1)[1],
     r"chain: expected an array of tables \(\[\[chain\]\]\), got table"),
    (FAMILY_EXAMPLE + LEG_C.replace('"C"', '"E"') + LEG_C.replace('"C"', '"F"') + LEG_C.replace('"C"', '"G"')
     + LEG_C.replace('"C"', '"H"') + LEG_C.replace('"C"', '"I"'), r"leg: expected 1 to 6 \[\[leg\]\] tables, got 7"),
    # the trajectory, by the chain's coordinates
    (FAMILY_EXAMPLE + "[trajectory]\nw_amplitude = 0.1\n",
     r"trajectory\.w_amplitude: unknown key \(did you mean trajectory\.z_amplitude\?\)"),
    (FAMILY_EXAMPLE + "[trajectory]\nalpha2_amplitude = 0.1\n",
     r"trajectory\.alpha2_amplitude: unknown key \(did you mean trajectory\.alpha1_amplitude\?\)"),
    (FAMILY_EXAMPLE + "[trajectory]\nalpha1_amplitude = true\n",
     r"trajectory\.alpha1_amplitude: expected a number, got boolean true"),
    (FAMILY_EXAMPLE + '[trajectory]\nkind = "csv"\nz_amplitude = 0.1\nfile = "m.csv"\n',
     r'trajectory\.z_amplitude: not allowed with kind = "csv" \(the motion file gives the samples\)'),
    (FAMILY_EXAMPLE + "[limits]\nstroke_maxx = 0.1\n",
     r"limits\.stroke_maxx: unknown key \(did you mean limits\.stroke_max\?\)"),
])
def test_bad_family_configs_are_one_line_errors_naming_the_key(tmp_path, text, match):
    raises_one_line(write(tmp_path, text), match)


# --- property-based: any valid document is read as written; any single fault is named -----------

NAMES = st.lists(st.from_regex(r"[a-z][a-z0-9]{0,4}", fullmatch=True).filter(lambda n: n != "t"),
                 min_size=1, max_size=6, unique=True)
VECTOR = st.lists(st.floats(-2, 2), min_size=3, max_size=3)
MATRIX = st.lists(VECTOR, min_size=3, max_size=3)
NUMBER = st.floats(0, 3)
VALUES = {"number": NUMBER, "vector": VECTOR, "matrix": MATRIX}


def optional_values(draw, keys, required=()):
    """{name: value} of the required `keys` and a random subset of the others (numbers, vectors, matrices)."""
    table = {}
    for name, key in keys.items():
        if key.kind in VALUES and (name in required or key.required or draw(st.booleans())):
            table[name] = draw(VALUES[key.kind])
    return table


@st.composite
def family_documents(draw):
    """A valid family document as {"platform": {...}, "chain": [...], "leg": [...]}."""
    chain = []
    for name in draw(NAMES):
        joint = draw(st.sampled_from(["revolute", "prismatic"]))
        keys = {n: k for n, k in schema.keys_in(schema.FAMILY, "chain").items() if k.applies_to(joint)}
        entry = {"name": name, "joint": joint}
        entry.update(optional_values(draw, keys, ("point",) if joint == "revolute" else ()))
        chain.append(entry)
    legs = []
    for name in draw(NAMES):
        kind = draw(st.sampled_from(schema.keys_in(schema.FAMILY, "leg")["kind"].choices))
        keys = {n: k for n, k in schema.keys_in(schema.FAMILY, "leg").items() if k.applies_to(kind)}
        entry = {"name": name.upper(), "kind": kind}
        entry.update(optional_values(draw, keys, tuple(n for n, k in keys.items() if k.required_by(kind))))
        for table in (n for n, k in keys.items() if k.kind == "table" and k.only_for):  # the kind's own bodies
            if draw(st.booleans()):
                entry[table] = optional_values(draw, schema.keys_in(schema.FAMILY, f"leg.{table}"))
        legs.append(entry)
    document = {"chain": chain, "leg": legs}
    platform = optional_values(draw, schema.keys_in(schema.FAMILY, "platform"))
    if platform:
        document["platform"] = platform
    return document


def toml_value(value):
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + " }"
    if isinstance(value, list):
        return "[" + ", ".join(map(toml_value, value)) + "]"
    return json.dumps(value) if isinstance(value, (str, bool)) else repr(value)  # TOML's true, false


def toml_text(document):
    lines = []
    for name, value in document.items():
        if name in ("chain", "leg"):
            for entry in value:
                lines.append(f"[[{name}]]")
                lines += [f"{key} = {toml_value(item)}" for key, item in entry.items()]
        elif isinstance(value, dict):
            lines.append(f"[{name}]")
            lines += [f"{key} = {toml_value(item)}" for key, item in value.items()]
        else:
            lines.insert(0, f"{name} = {toml_value(value)}")
    return "\n".join(lines) + "\n"


def frozen(value):
    return tuple(map(frozen, value)) if isinstance(value, list) else value


def assert_read_as_written(fields, table, keys):
    """Every key of `keys` in `fields` (a dataclass): as written in `table`, else the schema's default."""
    for name, key in keys.items():
        if key.kind in VALUES:
            assert getattr(fields, name) == (frozen(table[name]) if name in table else key.default), name


HYPOTHESIS = settings(derandomize=True, database=None, deadline=None, max_examples=60,
                      suppress_health_check=[HealthCheck.function_scoped_fixture])


@HYPOTHESIS
@given(document=family_documents())
def test_any_valid_family_document_is_read_as_written(tmp_path, document):
    mechanism = paradyn.load_config(write(tmp_path, toml_text(document))).mechanism
    assert mechanism.coordinates == tuple(entry["name"] for entry in document["chain"])
    assert mechanism.leg_names == tuple(entry["name"] for entry in document["leg"])
    assert_read_as_written(mechanism.platform, document.get("platform", {}), schema.keys_in(schema.FAMILY, "platform"))
    for joint, entry in zip(mechanism.chain, document["chain"]):
        assert joint.joint == entry["joint"]
        assert_read_as_written(joint, entry, schema.keys_in(schema.FAMILY, "chain"))
    for leg, entry in zip(mechanism.legs, document["leg"]):
        own = {n: k for n, k in schema.keys_in(schema.FAMILY, "leg").items() if k.applies_to(entry["kind"])}
        assert_read_as_written(leg, entry, own)
        for name, key in schema.keys_in(schema.FAMILY, "leg").items():
            if not key.applies_to(entry["kind"]):
                assert getattr(leg, name) is None, name  # the other kind's keys
            elif key.kind == "table":
                assert_read_as_written(getattr(leg, name), entry.get(name, {}),
                                       schema.keys_in(schema.FAMILY, key.path))


FAULTS = ("wrong type", "unknown key", "missing required", "other kind", "duplicate name", "bad name", "bad kind")


@st.composite
def faulty_documents(draw):
    """(document, the dotted key its one fault is at) of a valid document with one fault."""
    document = draw(family_documents())
    array = draw(st.sampled_from(["chain", "leg"]))
    i = draw(st.integers(0, len(document[array]) - 1))
    entry = document[array][i]
    where = f"{array}.{entry['name']}"
    fault = draw(st.sampled_from(FAULTS))
    selector = schema.ENTRY_TYPES[array]
    keys = {n: k for n, k in schema.keys_in(schema.FAMILY, array).items() if k.applies_to(entry[selector])}
    if fault == "wrong type":
        name = draw(st.sampled_from([n for n, k in keys.items() if k.kind in VALUES]))
        entry[name] = draw(st.sampled_from(["text", True, [1.0, 2.0], {"a": 1.0}]))
        return document, f"{where}.{name}"
    if fault == "unknown key":
        name = draw(st.from_regex(r"[a-z_]{1,10}", fullmatch=True).filter(lambda n: n not in keys))
        entry[name] = 1.0
        return document, f"{where}.{name}"
    if fault == "missing required":
        required = [n for n, k in keys.items() if k.required or k.required_by(entry[selector])]
        name = draw(st.sampled_from(required))
        del entry[name]
        return document, f"{array}[{i}].name" if name == "name" else f"{where}.{name}"
    if fault == "other kind":
        other = [n for n, k in schema.keys_in(schema.FAMILY, array).items()
                 if not k.applies_to(entry[selector])]
        if not other:  # chain joints have no kind-specific keys: give a bad joint type instead
            entry[selector] = "spherical"
            return document, f"{where}.{selector}"
        name = draw(st.sampled_from(other))
        entry[name] = {} if schema.keys_in(schema.FAMILY, array)[name].kind == "table" else [1.0, 0.0, 0.0]
        return document, f"{where}.{name}"
    if fault == "duplicate name":
        document[array].append(dict(entry))
        return document, where if len(document[array]) <= 6 else array
    if fault == "bad name":
        entry["name"] = draw(st.sampled_from(["", "2x", "a-b", 7, "ä"]))
        return document, f"{array}[{i}].name"
    entry[selector] = draw(st.sampled_from(["", "ups", "UPU", 1, "revolve"]))
    return document, f"{where}.{selector}"


@HYPOTHESIS
@given(case=faulty_documents())
def test_any_single_fault_is_a_one_line_error_naming_its_key(tmp_path, case):
    document, where = case
    path = write(tmp_path, toml_text(document))
    with pytest.raises(ConfigError) as info:
        paradyn.load_config(path)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: {where}"), (where, message)


# --- the robot and the command line -------------------------------------------------------------


def test_a_member_whose_legs_do_not_fix_it_at_home_is_refused_in_one_line(tmp_path):
    # FAMILY_EXAMPLE's legs all meet the platform's plane at home in one way
    # that leaves it free to move: the model says so, naming the home pose.
    path = write(tmp_path, FAMILY_EXAMPLE)
    with pytest.raises(ConfigError, match=r"robot\.toml: the home pose: Jacobian singular \(strokes do not fix "
                                          r"the platform\) \(singularity measure inf\)$"):
        paradyn.Robot.from_config(path)


@pytest.mark.parametrize("command", [("run",), ("report",), ("draw",), ("animate",), ("workspace",),
                                     ("fk", "0", "0", "0")])
def test_the_commands_refuse_a_member_they_cannot_build_and_write_nothing(tmp_path, capsys, command):
    config = write(tmp_path, FAMILY_EXAMPLE)
    out = tmp_path / "out"
    extra = () if command[0] == "fk" else ("--out", out / "file.png" if command[0] == "draw" else
                                           out / "file.gif" if command[0] == "animate" else out)
    assert_one_line_error(*run(capsys, *command, config, *extra), f"{config}: the home pose: Jacobian singular")
    assert not out.exists()


def test_a_bad_family_config_from_the_cli_is_one_line_and_writes_nothing(tmp_path, capsys):
    config = write(tmp_path, replaced(FAMILY_EXAMPLE, 'kind = "PUS"', 'kind = "PPS"'))
    assert_one_line_error(*run(capsys, "run", config, "--out", tmp_path / "out"),
                          f'{config}: leg.D.kind: expected "UPS" or "PUS" or "RUS", got string "PPS"')
    assert not (tmp_path / "out").exists()


def _with_rod(length):
    """examples/pus3_paper_leg.toml with its PUS leg's rod_length set."""
    import tomllib

    with open(pathlib.Path(__file__).resolve().parent.parent / "examples" / "pus3_paper_leg.toml", "rb") as file:
        document = tomllib.load(file)
    leg = next(leg for leg in document["leg"] if leg["kind"] == "PUS")
    leg["rod_length"] = length
    return document, leg


def test_a_pus_leg_s_rod_length_sets_its_home_stroke_and_is_written_back():
    from paradyn.io.config import config_from_document
    from paradyn.io.config_writer import mechanism_document

    document, leg = _with_rod(None)
    del leg["rod_length"]
    ball = np.add(document["platform"]["origin"], leg["platform"])
    length = float(np.linalg.norm(ball - leg["base"]))
    default = paradyn.Robot.from_config(config_from_document(document))
    i = default.legs.index(leg["name"])
    assert default.model.leg(i).parameters.rod_length == length
    leg["rod_length"] = length + 0.01
    robot = paradyn.Robot.from_config(config_from_document(document))
    own = robot.model.leg(i).parameters
    assert own.rod_length == length + 0.01 and own.rod.com == pytest.approx(own.rod_length / 2)  # its default
    k = len(robot.coordinates)
    sample = robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k))
    # The Hooke centre at home, base + stroke axis, is the rod's length from the ball joint, on the root nearer base.
    axis = np.asarray(leg["axis"]) / np.linalg.norm(leg["axis"])
    centre = np.asarray(leg["base"]) + sample["stroke"][i] * axis
    assert np.linalg.norm(ball - centre) == pytest.approx(length + 0.01, rel=1e-14)
    assert 0.0 < abs(sample["stroke"][i]) < 0.05
    assert float(sample["phi10"][i]) == pytest.approx(0.0, abs=1e-14)  # the Hooke angles' zero is the home pose
    assert float(sample["phi21"][i]) == pytest.approx(0.0, abs=1e-14)
    assert mechanism_document(robot.model.mechanism)["leg"][i]["rod_length"] == length + 0.01


@pytest.mark.parametrize("length, match", [(0.1, r"rod_length is too short to reach the ball joint from the slider "
                                                  r"at home \(got 0\.1\)"),
                                           (-1.0, r"rod_length must be positive \(got -1\)")])
def test_a_rod_length_the_model_refuses_is_one_line_naming_it(length, match):
    from paradyn.io.config import config_from_document

    document, leg = _with_rod(length)
    with pytest.raises(ConfigError, match=rf"leg\.{leg['name']}\.{match}"):
        paradyn.Robot.from_config(config_from_document(document))


def test_robot_from_config_takes_a_config_already_read(tmp_path):
    config = paradyn.load_config(write(tmp_path, "[platform]\nmass = 8.0\n"))
    assert paradyn.Robot.from_config(config).model.paper.parameters.platform_mass == 8.0
    bad = paradyn.load_config(write(tmp_path, "[cylinder]\nmass = -1.0\n", "bad.toml"))
    with pytest.raises(ConfigError, match=r"bad\.toml: cylinder\.mass must be positive"):
        paradyn.Robot.from_config(bad)
    assert math.isclose(paradyn.Robot.from_config(None).home_height, 0.75)


def test_a_rus_leg_s_rod_length_turns_its_crank_at_home_and_is_written_back():
    import tomllib

    from paradyn.io.config import config_from_document
    from paradyn.io.config_writer import mechanism_document

    document = tomllib.loads((pathlib.Path(__file__).resolve().parent.parent / "examples" / "delta.toml").read_text(
        encoding="utf-8"))
    leg = document["leg"][1]
    ball = np.add(document["platform"]["origin"], leg["platform"])
    length = float(np.linalg.norm(ball - leg["crank_tip"]))
    leg["rod_length"] = length - 0.01
    robot = paradyn.Robot.from_config(config_from_document(document))
    k = len(robot.coordinates)
    sample = robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k))
    # The crank tip at home, crank_tip turned by the home stroke about the motor axis, is the rod's length from
    # the ball joint; the Hooke angles' zero is the home pose.
    axis = np.asarray(leg["axis"]) / np.linalg.norm(leg["axis"])
    angle = float(sample["stroke"][1])
    arm = np.subtract(leg["crank_tip"], leg["base"])
    turned = arm * np.cos(angle) + np.cross(axis, arm) * np.sin(angle) + axis * (axis @ arm) * (1 - np.cos(angle))
    tip = leg["base"] + turned
    assert np.linalg.norm(ball - tip) == pytest.approx(length - 0.01, rel=1e-14)
    assert 0.0 < abs(angle) < 0.2 and np.allclose(sample["base_joint"][1], tip, rtol=0, atol=1e-14)
    assert float(sample["phi10"][1]) == pytest.approx(0.0, abs=1e-14)
    assert float(sample["phi21"][1]) == pytest.approx(0.0, abs=1e-14)
    written = mechanism_document(robot.model.mechanism)["leg"][1]
    assert written["rod_length"] == length - 0.01 and written["crank_tip"] == leg["crank_tip"]
