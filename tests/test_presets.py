"""The family presets of examples/ are complete and consistent configs in the
[[chain]]/[[leg]] keys: one leg per chain coordinate, a cosine motion that
moves every coordinate, limits that paradyn accepts, and no leg whose first
Hooke axis lies near its leg (or whose rod is near perpendicular to its
slider) at home."""

import pathlib
import re
import tomllib

import numpy as np
import pytest

from presets import PRESETS as FAMILY_PRESETS
from paradyn.limits import Limits

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"
PRESETS = [f"{name}.toml" for name in FAMILY_PRESETS]
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def problems(doc):
    """What is wrong with a preset document (an empty list when nothing is)."""
    found = []
    chain, legs = doc.get("chain", []), doc.get("leg", [])
    names = [c.get("name") for c in chain]
    if not 1 <= len(chain) <= 6 or len(legs) != len(chain):
        found.append(f"{len(chain)} chain joints and {len(legs)} legs")
    for kind, items in (("chain", names), ("leg", [leg.get("name") for leg in legs])):
        if len(set(items)) != len(items) or not all(isinstance(n, str) and IDENTIFIER.fullmatch(n) and n != "t"
                                                    for n in items):
            found.append(f"{kind} names {items}")
    for c in chain:
        if c.get("joint") not in ("revolute", "prismatic") or (c["joint"] == "revolute" and "point" not in c):
            found.append(f"chain.{c.get('name')}: joint {c.get('joint')!r}")
    platform = doc.get("platform", {})
    if platform.get("mass", 0) > 0 and "inertia" not in platform:
        found.append("platform.inertia missing")
    origin = np.array(platform.get("origin", [0.0, 0.0, 0.0]), dtype=float)
    for leg in legs:
        ball = origin + np.array(leg["platform"], dtype=float)
        n0 = unit(ball - np.array(leg.get("crank_tip", leg["base"]), dtype=float))  # from the Hooke centre at home
        if leg.get("kind") not in ("UPS", "PUS", "RUS"):
            found.append(f"leg.{leg['name']}: kind {leg.get('kind')!r}")
        elif np.linalg.norm(np.cross(n0, unit(leg["hooke_axis"]))) < 0.3:
            found.append(f"leg.{leg['name']}: hooke_axis near the leg")
        if leg.get("kind") == "PUS" and abs(unit(leg["axis"]) @ n0) < 0.3:
            found.append(f"leg.{leg['name']}: rod near perpendicular to its slider")
        if leg.get("kind") == "RUS":
            crank = np.array(leg["crank_tip"], dtype=float) - np.array(leg["base"], dtype=float)
            if abs(unit(np.cross(unit(leg["axis"]), crank)) @ n0) < 0.3:
                found.append(f"leg.{leg['name']}: rod near perpendicular to its crank tip's path")
    trajectory = doc.get("trajectory", {})
    amplitudes = {key[: -len("_amplitude")]: value for key, value in trajectory.items()
                  if key.endswith("_amplitude")}
    if trajectory.get("kind") != "cosine" or set(amplitudes) != set(names) or not all(amplitudes.values()):
        found.append(f"trajectory amplitudes {amplitudes} for coordinates {names}")
    limits = doc.get("limits", {})
    keys = ("stroke_min", "stroke_max", "force_max", "hooke_angle_max", "ball_angle_max", "platform_tilt_max")
    if not all(key in limits for key in keys):
        found.append(f"limits without {[key for key in keys if key not in limits]}")
    try:
        Limits(**{key: (float(value) if key != "on_limit" else value) for key, value in limits.items()})
    except (TypeError, ValueError) as error:
        found.append(f"limits: {error}")
    return found


@pytest.mark.parametrize("name", PRESETS)
def test_preset_is_complete_and_consistent(name):
    text = (EXAMPLES / name).read_text(encoding="utf-8")
    assert problems(tomllib.loads(text)) == []
    header = text.split("\ngravity")[0]
    assert "illustrative" in header and "SI units" in header


@pytest.mark.parametrize("spoil, expected", [
    (lambda doc: doc["leg"].pop(), "chain joints and"),
    (lambda doc: doc["trajectory"].pop(next(k for k in doc["trajectory"] if k.endswith("_amplitude"))),
     "trajectory amplitudes"),
    (lambda doc: doc["leg"][0].update(hooke_axis=list(np.subtract(
        np.add(doc["platform"]["origin"], doc["leg"][0]["platform"]), doc["leg"][0]["base"]))), "near the leg"),
    (lambda doc: doc["limits"].update(stroke_min=1.0, stroke_max=0.5), "limits: "),
    (lambda doc: doc["chain"][0].update(name="t"), "chain names"),
])
def test_a_spoiled_preset_is_caught(spoil, expected):
    doc = tomllib.loads((EXAMPLES / "tricept.toml").read_text(encoding="utf-8"))
    spoil(doc)
    assert any(expected in problem for problem in problems(doc))


def test_a_spoiled_pus_preset_is_caught():
    doc = tomllib.loads((EXAMPLES / "hexaglide.toml").read_text(encoding="utf-8"))
    doc["leg"][2]["platform"] = [1.0, 0.0, 0.0]   # the rod straight up from its slider
    assert any("perpendicular" in problem for problem in problems(doc))
