"""A family member's description as a config document: the keys of
docs/config.md's family form (:data:`paradyn.schema.FAMILY`), which
:func:`paradyn.io.config.config_from_document` reads back to the same
mechanism. Unset values (None: the model's defaults) are left out."""

from __future__ import annotations


def _vector(values):
    return [float(x) for x in values]


def _matrix(values):
    return [_vector(row) for row in values]


def _set(table, key, value, convert=float):
    if value is not None:
        table[key] = convert(value)


def _axial(body):
    table = {"mass": float(body.mass), "inertia_axial": float(body.inertia_axial)}
    _set(table, "com", body.com)
    _set(table, "inertia_transverse", body.inertia_transverse)
    _set(table, "length", body.length)
    return table


def _friction(friction):
    return {"viscous": float(friction.viscous), "coulomb": float(friction.coulomb),
            "velocity_scale": float(friction.velocity_scale)}


def _chain_entry(joint):
    entry = {"name": joint.name, "joint": joint.joint, "axis": _vector(joint.axis)}
    _set(entry, "point", joint.point, _vector)
    entry |= {"home": float(joint.home), "mass": float(joint.mass)}
    _set(entry, "com", joint.com, _vector)
    entry["inertia"] = _matrix(joint.inertia)
    return entry


def _ups_keys(leg):
    entry = {}
    _set(entry, "closed_length", leg.closed_length)
    return entry | {"cylinder": _axial(leg.cylinder), "piston": _axial(leg.piston)}


def _pus_keys(leg):
    rod = _axial(leg.rod)
    rod.pop("length", None)  # a rod's length is the leg's geometry
    entry = {"axis": _vector(leg.axis)}
    _set(entry, "rod_length", leg.rod_length)
    return entry | {"slider": {"mass": float(leg.slider_mass)}, "rod": rod}


def _rus_keys(leg):
    rod = _axial(leg.rod)
    rod.pop("length", None)
    entry = {"axis": _vector(leg.axis), "crank_tip": _vector(leg.crank_tip)}
    _set(entry, "rod_length", leg.rod_length)
    if leg.crank is not None:
        crank = {"mass": float(leg.crank.mass), "inertia": _matrix(leg.crank.inertia)}
        _set(crank, "com", leg.crank.com, _vector)
        entry["crank"] = crank
    return entry | {"rod": rod}


LEG_KEYS = {"UPS": _ups_keys, "PUS": _pus_keys, "RUS": _rus_keys}
"""Leg kind -> its own keys of a ``[[leg]]`` entry; one entry per kind of the core (tests/test_layout.py)."""


def _leg_entry(leg):
    entry = {"name": leg.name, "kind": leg.kind, "base": _vector(leg.base), "platform": _vector(leg.platform),
             "hooke_axis": _vector(leg.hooke_axis)}
    _set(entry, "ball_axis", leg.ball_axis, _vector)
    entry |= LEG_KEYS[leg.kind](leg)
    entry["friction"] = _friction(leg.friction)
    return entry


def mechanism_document(mechanism) -> dict:
    """The config document of a core ``Mechanism`` (``Robot.model.mechanism``)."""
    platform = mechanism.platform
    table = {"origin": _vector(platform.origin), "mass": float(platform.mass), "com": _vector(platform.com)}
    _set(table, "inertia", platform.inertia, _matrix)
    return {"gravity": float(mechanism.gravity), "platform": table,
            "chain": [_chain_entry(joint) for joint in mechanism.chain],
            "leg": [_leg_entry(leg) for leg in mechanism.legs]}


KEPT_TABLES = ("trajectory", "limits", "actuator")
"""The tables of the source config that a written config keeps as they were."""


def config_document(mechanism, config, folder=None) -> dict:
    """The family-form config of `mechanism`, with the ``[trajectory]``,
    ``[limits]``, ``[actuator]`` tables and each leg's ``actuator`` of
    `config` (a :class:`paradyn.io.config.Config`; the paper's example has
    none: all defaults). A CSV trajectory's ``file`` is made relative to
    `folder`, where the document will be written."""
    import os

    document = mechanism_document(mechanism)
    original = config.document
    for key in KEPT_TABLES:
        if isinstance(original.get(key), dict):
            document[key] = dict(original[key])
    by_name = {leg.get("name"): leg for leg in original.get("leg", []) if isinstance(leg, dict)}
    for entry in document["leg"]:
        own = by_name.get(entry["name"], {})
        if isinstance(own.get("actuator"), dict):
            entry["actuator"] = dict(own["actuator"])
    trajectory = document.get("trajectory", {})
    if "file" in trajectory and config.source is not None and folder is not None:
        motion = (config.source.parent / trajectory["file"]).absolute()
        trajectory["file"] = os.path.relpath(motion, os.path.abspath(folder))
    return document
