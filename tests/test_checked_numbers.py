"""One rule for a number given to paradyn (paradyn.arrays.real_number): a
real number, finite, of the sign asked, with the same one-line wording
whichever way it comes in; and the model layer builds on no file reading."""

import ast
import math
import pathlib

import numpy as np
import pytest

import paradyn
from paradyn import control
from paradyn.arrays import NON_NEGATIVE, POSITIVE, number_problem, real_number

PACKAGE = pathlib.Path(paradyn.__file__).parent


@pytest.mark.parametrize("value, sign, problem", [
    (1.5, None, None),
    (-2, None, None),
    (np.float32(0.25), POSITIVE, None),
    (np.int64(0), NON_NEGATIVE, None),
    (-0.0, NON_NEGATIVE, None),
    (True, None, "expected a number"),           # not 1
    ("1.0", None, "expected a number"),
    (None, None, "expected a number"),
    (np.array(1.0), None, "expected a number"),  # an array is not a scalar
    (1 + 0j, None, "expected a number"),
    (math.nan, None, "expected a finite number"),
    (-math.inf, NON_NEGATIVE, "expected a finite number"),
    (10**400, None, "expected a finite number"),  # beyond the doubles
    (0.0, POSITIVE, "expected a positive number"),
    (-0.0, POSITIVE, "expected a positive number"),
    (-1e-300, NON_NEGATIVE, "expected a number >= 0"),
])
def test_number_problem(value, sign, problem):
    assert number_problem(value, sign) == problem


def test_real_number_returns_a_float_or_raises_the_callers_error():
    assert real_number("a", np.int64(3), ValueError) == 3.0 and type(real_number("a", 3, ValueError)) is float
    with pytest.raises(KeyError, match="^'a.b: expected a positive number, got -1'$"):
        real_number("a.b", -1, KeyError, sign=POSITIVE)
    with pytest.raises(ValueError, match="^x: expected a number, got str$"):
        real_number("x", "1", ValueError)
    with pytest.raises(ValueError, match="^x: expected a finite number, got an integer beyond the doubles$"):
        real_number("x", -(10**400), ValueError)


@pytest.mark.parametrize("make, error, message", [
    (lambda: paradyn.Robot(platform_mass=math.inf), paradyn.ConfigError,
     "platform.mass: expected a finite number, got inf"),
    (lambda: paradyn.Robot(singularity_condition="big"), paradyn.ConfigError,
     "limits.singularity_condition: expected a number, got str"),
    (lambda: paradyn.Limits(force_max=math.nan), ValueError, "limits.force_max: expected a finite number, got nan"),
    (lambda: paradyn.Limits(singularity_condition=None), ValueError,
     "limits.singularity_condition: expected a number, got NoneType"),
    (lambda: control.Sensor(delay=-1), ValueError, "delay: expected a number >= 0, got -1"),
    (lambda: control.StrokePD(None, damping=True), ValueError, "damping: expected a number, got bool"),
    (lambda: paradyn.cosine_motion([0.0, 1.0], home_height=0.75, z_amplitude=math.inf), paradyn.MotionError,
     "z_amplitude: expected a finite number, got inf"),
    (lambda: paradyn.cosine_motion([0.0, 1.0], home_height="high"), paradyn.MotionError,
     "home_height: expected a number, got str"),
    (lambda: paradyn.config_from_document({"gravity": 10**400}, label="doc"), paradyn.ConfigError,
     "doc: gravity: expected a finite number, got integer 1000"),
])
def test_every_way_in_words_a_bad_number_alike(make, error, message):
    with pytest.raises(error) as raised:
        make()
    assert str(raised.value).startswith(message), str(raised.value)


def test_a_bound_not_set_is_none_inside_and_infinite_only_for_the_core():
    limits = paradyn.Limits(force_max=100)
    assert limits.force_max == 100.0 and type(limits.force_max) is float
    assert limits.stroke_min is None and limits.checked
    core = limits.core()
    assert core.force_max == 100.0 and core.stroke_min == -math.inf and core.stroke_max == math.inf
    assert not paradyn.Limits().checked
    assert paradyn.load_config(None).limits == paradyn.Limits()


MODEL = ("arrays", "errors", "schema", "mechanism", "actuator", "motion", "limits", "robot", "control",
         "simulation")


@pytest.mark.parametrize("module", MODEL)
def test_the_model_layer_does_not_import_the_io_layer(module):
    # io builds on the model (paradyn.io.config makes Robots), never the reverse.
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    imported = [("paradyn." if node.level else "") + (node.module or "") for node in ast.walk(tree)
                if isinstance(node, ast.ImportFrom)]  # relative to the package (the model is at its top)
    imported += [alias.name for node in ast.walk(tree) if isinstance(node, ast.Import) for alias in node.names]
    assert not [name for name in imported if name == "paradyn.io" or name.startswith("paradyn.io.")]
