"""Seeded random members of the mechanism family and motions for them.

Every generator returns a config *document* in the keys of docs/mechanisms.md (the dict
``tomllib`` gives), so the same member can be handed to paradyn and to the
Pinocchio reference ``pinocchio_family.FamilyReference``.

Kinds (``MEMBER_KINDS``), after the presets of the conventions:

* ``gough_stewart``: 6-UPS, free platform chain x, y, z (prismatic along the
  base axes) then yaw, pitch, roll (revolute about z, y, x through G);
* ``tricept``: 3-UPS with a passive U-P leg (revolute about x and y through
  the base centre, then a prismatic tube along its axis);
* ``hexaglide``: 6-PUS with parallel horizontal sliders, free platform chain;
* ``pus3_paper_leg``: 3-PUS with the paper's passive P-U leg (z prismatic,
  alpha1 about x, alpha2 about y through G);
* ``rus_stewart``: 6-RUS, motors about the base circle's tangents, free
  platform chain;
* ``delta``: 3-RUS with cranks outwards and down, the platform below kept
  level by an x, y, z prismatic chain;
* ``paper``: the paper's robot (docs/mechanism.md) with random parameters, written
  in family keys by ``paper_document``.

Geometry, masses, centres of mass (off the axes and points), full inertia
tensors, homes and gravity are random. Optional keys are left out at random
so that the conventions' defaults are exercised too. Except for ``paper``, the
whole member is then turned by a random rotation of up to ``tilt`` radians
(the same mechanism with gravity off its axes, and no joint axis along a base
axis). Members are kept only if they are well conditioned at home (the
conventions' singularity measures below ``HOME_CONDITION_LIMIT``).
"""

import numpy as np

from pinocchio_family import FamilyReference
from pinocchio_reference import resolved_parameters

MEMBER_KINDS = ("gough_stewart", "tricept", "hexaglide", "pus3_paper_leg", "rus_stewart", "delta", "paper")

#: Largest singularity measures (kappa and every leg's) of a member at home.
HOME_CONDITION_LIMIT = 8.0
#: Largest singularity measures along a motion from ``random_motion``.
MOTION_CONDITION_LIMIT = 20.0
_ATTEMPTS = 200


def _rotation(axis, angle):
    """Rotation matrix about the unit ``axis`` (Rodrigues)."""
    skew = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * skew + (1.0 - np.cos(angle)) * skew @ skew


def _random_unit(rng):
    vector = rng.normal(size=3)
    return vector / np.linalg.norm(vector)


def _random_inertia(rng, low, high):
    """Full physical inertia tensor: principal moments obeying the triangle inequality, random axes."""
    principal = rng.uniform(low, high, size=3)
    principal[2] = rng.uniform(abs(principal[0] - principal[1]), principal[0] + principal[1])
    axes = _rotation(_random_unit(rng), rng.uniform(0.0, np.pi))
    return axes @ np.diag(principal) @ axes.T


def _maybe(rng, table, key, value):
    """Set ``table[key] = value`` half of the time (else the default applies)."""
    if rng.uniform() < 0.5:
        table[key] = value


def _body(rng, point, size):
    """Mass properties of a chain body: com off its point, full inertia."""
    table = {"mass": rng.uniform(0.3, 2.0)}
    table["com"] = point + rng.uniform(-0.3, 0.3, size=3) * size
    table["inertia"] = _random_inertia(rng, 0.01, 0.1)
    return table


def _prismatic(rng, name, axis, home, point, size, optional_point=True):
    """Prismatic joint; its ``point`` left to the default half of the time if optional."""
    joint = {"name": name, "joint": "prismatic", "axis": axis, "home": home}
    if optional_point:
        _maybe(rng, joint, "point", point)
    else:
        joint["point"] = point
    return joint | _body(rng, point, size)


def _revolute(rng, name, axis, point, home, size):
    joint = {"name": name, "joint": "revolute", "axis": axis, "point": point, "home": home}
    return joint | _body(rng, point, size)


def _free_chain(rng, origin, size):
    """x, y, z prismatic along the base axes (homes: G), yaw, pitch, roll about z, y, x through G."""
    # A prismatic joint's point defaults to the previous one's (the base
    # origin for the first): its body's reference point.
    point = rng.uniform(-0.2, 0.2, size=3) * size if rng.uniform() < 0.5 else np.zeros(3)
    chain = []
    for name, axis, home in zip("xyz", np.eye(3), origin):
        joint = _prismatic(rng, name, axis, home, point, size)
        point = joint.get("point", point)
        chain.append(joint)
    for name, axis in zip(("yaw", "pitch", "roll"), np.eye(3)[::-1]):
        chain.append(_revolute(rng, name, axis, origin, 0.0, size))
    return chain


def _rod_table(rng, length, with_length):
    """Cylinder, piston or rod: mass, com, inertias (optional keys at random)."""
    mass = rng.uniform(0.5, 3.0)
    table = {"mass": mass}
    _maybe(rng, table, "com", length * rng.uniform(0.3, 0.7))
    transverse = mass * length**2 / 12.0 * rng.uniform(0.5, 1.5)
    _maybe(rng, table, "inertia_transverse", transverse)
    _maybe(rng, table, "inertia_axial", transverse * rng.uniform(0.0, 0.5))
    if with_length:
        table["length"] = length
    return table


def _hooke_axis(rng, leg_axis):
    """A random first Hooke axis well away from the leg axis."""
    while True:
        axis = _random_unit(rng)
        if abs(axis @ leg_axis) < 0.6:
            return axis * rng.uniform(0.5, 2.0)  # directions need not be unit


def _ups_leg(rng, name, base, ball, origin):
    """UPS leg from ``base`` to the platform point ``ball`` (from G)."""
    home_length = np.linalg.norm(origin + ball - base)
    closed = home_length * rng.uniform(0.85, 1.0)
    leg = {"name": name, "kind": "UPS", "base": base, "platform": ball}
    leg["hooke_axis"] = _hooke_axis(rng, (origin + ball - base) / home_length)
    _maybe(rng, leg, "closed_length", closed)
    closed = leg.get("closed_length", home_length)
    leg["cylinder"] = _rod_table(rng, closed * rng.uniform(0.5, 0.8), rng.uniform() < 0.7)
    leg["piston"] = _rod_table(rng, closed * rng.uniform(0.5, 0.8), rng.uniform() < 0.7)
    return leg


def _pus_leg(rng, name, base, ball, origin, axis):
    """PUS leg: Hooke centre at ``base`` at zero stroke, slider along ``axis``."""
    rod = origin + ball - base
    leg = {"name": name, "kind": "PUS", "base": base, "platform": ball, "axis": axis}
    leg["hooke_axis"] = _hooke_axis(rng, rod / np.linalg.norm(rod))
    leg["slider"] = {"mass": rng.uniform(0.5, 3.0)}
    leg["rod"] = _rod_table(rng, np.linalg.norm(rod), False)
    return leg


def _rus_leg(rng, name, base, axis, tip, ball, origin):
    """RUS leg: a motor about ``axis`` through ``base``, its crank to ``tip``, a rod to ``ball``."""
    rod = origin + ball - tip
    leg = {"name": name, "kind": "RUS", "base": base, "axis": axis, "crank_tip": tip, "platform": ball}
    leg["hooke_axis"] = _hooke_axis(rng, rod / np.linalg.norm(rod))
    crank = tip - base
    mass = rng.uniform(0.3, 1.5)
    table = {"mass": mass}
    _maybe(rng, table, "com", base + rng.uniform(0.2, 0.7) * crank + rng.uniform(-0.02, 0.02, size=3))
    _maybe(rng, table, "inertia", _random_inertia(rng, 0.002, 0.02))
    leg["crank"] = table
    leg["rod"] = _rod_table(rng, np.linalg.norm(rod), False)
    _maybe(rng, leg, "rod_length", np.linalg.norm(rod) + rng.uniform(-0.01, 0.01))  # the crank turned at home
    return leg


def _platform(rng, origin, size):
    """Platform mass properties: com off G, full inertia tensor."""
    return {
        "origin": origin,
        "mass": rng.uniform(2.0, 8.0),
        "com": rng.uniform(-0.1, 0.1, size=3) * size,
        "inertia": _random_inertia(rng, 0.05, 0.3),
    }


def _azimuth(angle):
    return np.array([np.cos(angle), np.sin(angle), 0.0])


def _gough_stewart(rng):
    """6-UPS on the classic 6-6 layout: base and platform points in pairs, 60 degrees apart."""
    base_radius = rng.uniform(0.9, 1.1)
    platform_radius = base_radius * rng.uniform(0.45, 0.6)
    origin = np.array([*rng.uniform(-0.05, 0.05, size=2), rng.uniform(0.8, 1.1)])
    base_half, platform_half = np.radians(rng.uniform(10.0, 20.0, size=2))
    legs = []
    for pair in range(3):
        centre = 2.0 * np.pi * pair / 3.0
        # Base points of neighbouring pairs meet at each platform pair.
        for side, name in ((1.0, f"L{2 * pair}"), (-1.0, f"L{2 * pair + 1}")):
            base = base_radius * _azimuth(centre + side * base_half)
            ball = platform_radius * _azimuth(centre + side * (np.pi / 3.0 - platform_half))
            base = base + rng.uniform(-0.03, 0.03, size=3)
            ball = ball + rng.uniform(-0.03, 0.03, size=3)
            legs.append(_ups_leg(rng, name, base, ball, origin))
    return {
        "gravity": rng.uniform(5.0, 15.0),
        "platform": _platform(rng, origin, platform_radius),
        "chain": _free_chain(rng, origin, platform_radius),
        "leg": legs,
    }


def _tricept(rng):
    """3-UPS around a passive U-P tube from the base centre to G."""
    base_radius = rng.uniform(0.8, 1.1)
    platform_radius = base_radius * rng.uniform(0.3, 0.5)
    centre = rng.uniform(-0.05, 0.05, size=3)
    origin = centre + np.array([*rng.uniform(-0.1, 0.1, size=2), rng.uniform(0.9, 1.2)])
    tube = origin - centre
    size = platform_radius
    chain = [
        _revolute(rng, "a1", [1.0, 0.0, 0.0], centre, rng.uniform(-0.3, 0.3), size),
        _revolute(rng, "a2", [0.0, 1.0, 0.0], centre, rng.uniform(-0.3, 0.3), size),
        _prismatic(rng, "s", tube, np.linalg.norm(tube), centre, size),
    ]
    legs = []
    for number in range(3):
        azimuth = 2.0 * np.pi * number / 3.0 + rng.uniform(-0.1, 0.1)
        base = base_radius * _azimuth(azimuth) + rng.uniform(-0.03, 0.03, size=3)
        ball = platform_radius * _azimuth(azimuth + rng.uniform(-0.1, 0.1))
        legs.append(_ups_leg(rng, "ABC"[number], base, ball, origin))
    return {
        "gravity": rng.uniform(5.0, 15.0),
        "platform": _platform(rng, origin, size),
        "chain": chain,
        "leg": legs,
    }


def _hexaglide(rng):
    """Six sliders along +-x on horizontal rails above the platform.

    Three pairs of ball points around the platform; the two rods of a pair
    lean one forward, one backward along the rails (a V), each rail at its
    own lateral offset.
    """
    platform_radius = rng.uniform(0.25, 0.35)
    origin = np.array([*rng.uniform(-0.05, 0.05, size=2), rng.uniform(0.4, 0.6)])
    rail_height = origin[2] + rng.uniform(0.4, 0.7)
    spread = np.radians(rng.uniform(15.0, 35.0))
    legs = []
    for pair in range(3):
        centre = 2.0 * np.pi * pair / 3.0 + np.pi / 2.0
        for side in (1.0, -1.0):
            ball = platform_radius * _azimuth(centre + side * spread)
            ball = ball + rng.uniform(-0.02, 0.02, size=3)
            point = origin + ball
            # The Hooke centre at home (zero stroke), on its rail.
            ahead = side * rng.uniform(0.35, 0.7)
            lateral = rng.uniform(-0.6, 0.6)
            base = np.array([point[0] + ahead, point[1] + lateral, rail_height])
            axis = np.array([1.0, 0.0, 0.0]) * rng.choice([-1.0, 1.0])
            legs.append(_pus_leg(rng, f"S{len(legs)}", base, ball, origin, axis))
    return {
        "gravity": rng.uniform(5.0, 15.0),
        "platform": _platform(rng, origin, platform_radius),
        "chain": _free_chain(rng, origin, platform_radius),
        "leg": legs,
    }


def _pus3_paper_leg(rng):
    """3-PUS with leaning sliders around the paper's passive P-U leg."""
    base_radius = rng.uniform(0.6, 0.9)
    platform_radius = base_radius * rng.uniform(0.3, 0.5)
    height = rng.uniform(0.6, 1.0)
    origin = np.array([0.0, 0.0, height])
    link = rng.uniform(0.3, 0.5) * height  # D1 below G, as the paper's l1
    size = platform_radius
    chain = [
        _prismatic(
            rng, "z", [0.0, 0.0, 1.0], height, np.array([0.0, 0.0, height - link]), size, False
        ),
        _revolute(rng, "alpha1", [1.0, 0.0, 0.0], origin, 0.0, size),
        _revolute(rng, "alpha2", [0.0, 1.0, 0.0], origin, 0.0, size),
    ]
    legs = []
    rail_height = height + rng.choice([-1.0, 1.0]) * rng.uniform(0.4, 0.7)
    for number in range(3):
        radial = _azimuth(2.0 * np.pi * number / 3.0 + rng.uniform(-0.1, 0.1))
        base = base_radius * radial + np.array([0.0, 0.0, rail_height])
        lean = rng.uniform(-0.4, 0.4)
        axis = (np.cos(lean) * np.array([0.0, 0.0, 1.0]) + np.sin(lean) * radial) * rng.choice(
            [-1.0, 1.0]
        )
        legs.append(_pus_leg(rng, "ABC"[number], base, platform_radius * radial, origin, axis))
    return {
        "gravity": rng.uniform(5.0, 15.0),
        "platform": _platform(rng, origin, size),
        "chain": chain,
        "leg": legs,
    }


def _rus_stewart(rng):
    """6-RUS: Gough-Stewart's pairs of base points, each a motor about the base
    circle's tangent turning its crank inwards; rods up to the platform."""
    base_radius = rng.uniform(0.5, 0.7)
    platform_radius = rng.uniform(0.2, 0.3)
    crank = rng.uniform(0.25, 0.35)
    origin = np.array([*rng.uniform(-0.03, 0.03, size=2), rng.uniform(0.5, 0.7)])
    base_half, platform_half = np.radians(rng.uniform(10.0, 20.0, size=2))
    legs = []
    for pair in range(3):
        centre = 2.0 * np.pi * pair / 3.0
        for side in (1.0, -1.0):
            angle = centre + side * base_half
            base = base_radius * _azimuth(angle)
            axis = np.array([-np.sin(angle), np.cos(angle), rng.uniform(-0.1, 0.1)])
            tip = base - crank * _azimuth(angle + rng.uniform(-0.2, 0.2)) + [0.0, 0.0, rng.uniform(-0.05, 0.05)]
            ball = platform_radius * _azimuth(centre + side * (np.pi / 3.0 - platform_half))
            legs.append(_rus_leg(rng, f"M{len(legs)}", base, axis, tip, ball, origin))
    return {
        "gravity": rng.uniform(5.0, 15.0),
        "platform": _platform(rng, origin, platform_radius),
        "chain": _free_chain(rng, origin, platform_radius),
        "leg": legs,
    }


def _delta(rng):
    """Delta: three motors about the base circle's tangents, cranks outwards
    and down, the platform below kept level by an x, y, z prismatic chain."""
    base_radius = rng.uniform(0.15, 0.25)
    platform_radius = rng.uniform(0.04, 0.08)
    crank = rng.uniform(0.2, 0.3)
    origin = np.array([*rng.uniform(-0.03, 0.03, size=2), -rng.uniform(0.5, 0.7)])
    size = platform_radius
    chain = [_prismatic(rng, name, axis, home, np.zeros(3), size, False)
             for name, axis, home in zip("xyz", np.eye(3), origin)]
    legs = []
    for number in range(3):
        angle = 2.0 * np.pi * number / 3.0 + rng.uniform(-0.05, 0.05)
        base = base_radius * _azimuth(angle)
        axis = np.array([-np.sin(angle), np.cos(angle), 0.0])
        down = rng.uniform(0.3, 0.6)
        tip = base + crank * (np.cos(down) * _azimuth(angle) - np.sin(down) * np.array([0.0, 0.0, 1.0]))
        legs.append(_rus_leg(rng, "ABC"[number], base, axis, tip, platform_radius * _azimuth(angle), origin))
    return {
        "gravity": rng.uniform(5.0, 15.0),
        "platform": _platform(rng, origin, size),
        "chain": chain,
        "leg": legs,
    }


def random_paper_parameters(rng):
    """Random but well-posed parameters of the paper's robot (PARAMETER_NAMES).

    Lengths and masses around the paper's, off-centre rods, axial inertias, a
    platform com offset, a full platform inertia, a user-set base radius and
    a random gravity.
    """
    l2, l3 = rng.uniform(1.0, 1.4, size=2)
    l5 = rng.uniform(0.2, 0.4)
    default_l0 = resolved_parameters(cylinder_length=l2, piston_length=l3, cylinder_offset=l5)[
        "base_radius"
    ]
    return {
        "gravity": rng.uniform(5.0, 15.0),
        "platform_edge": rng.uniform(0.6, 0.9),
        "passive_link_length": rng.uniform(0.55, 0.75),
        "cylinder_length": l2,
        "piston_length": l3,
        "cylinder_offset": l5,
        "base_offset": rng.uniform(0.05, 0.15),
        "base_radius": default_l0 * rng.uniform(0.9, 1.1),
        "passive_link_mass": rng.uniform(0.5, 2.0),
        "cylinder_mass": rng.uniform(1.0, 4.0),
        "cylinder_com": l2 * rng.uniform(0.3, 0.7),
        "cylinder_inertia_transverse": rng.uniform(0.1, 0.6),
        "cylinder_inertia_axial": rng.uniform(0.01, 0.1),
        "piston_mass": rng.uniform(0.5, 3.0),
        "piston_com": l3 * rng.uniform(0.3, 0.7),
        "piston_inertia_transverse": rng.uniform(0.1, 0.5),
        "piston_inertia_axial": rng.uniform(0.01, 0.1),
        "platform_mass": rng.uniform(3.0, 8.0),
        "platform_com": rng.uniform(-0.05, 0.05, size=3),
        "platform_inertia": _random_inertia(rng, 0.1, 0.3),
    }


def paper_document(**paper_parameters):
    """The paper's robot (docs/mechanism.md) as a family document.

    Parameters
    ----------
    **paper_parameters
        Any of ``pinocchio_reference.PARAMETER_NAMES``; missing ones take
        docs/mechanism.md's defaults (``resolved_parameters``).

    Returns
    -------
    dict
        Chain ``z`` prismatic along z with point ``D1 = (0, 0, l6)``, home
        ``l1 + l6``, mass ``m1`` with its com at ``D1``; ``alpha1`` revolute
        about x and ``alpha2`` about y, both through G; the platform at
        ``(0, 0, l1 + l6)``; legs A, B, C UPS at azimuths 0, 2 pi/3, -2 pi/3:
        base ``l0 e_i``, platform ``l4 e_i``, ``hooke_axis = e_i``,
        ``closed_length = l3 + l5``, cylinder of length ``l2`` (com ``c2``),
        piston of length ``l3`` (com ``l3 - c3`` from the ball). Every key is
        written out. Link 1's com at ``D1`` instead of mid-link only shifts
        the potential energy by ``-m1 g l1 / 2`` from pinocchio_reference's.
    """
    p = resolved_parameters(**paper_parameters)
    l1, l3, l6 = p["passive_link_length"], p["piston_length"], p["base_offset"]
    l0, l4 = p["base_radius"], p["platform_edge"] / np.sqrt(3.0)
    centre = [0.0, 0.0, l1 + l6]
    legs = []
    for name, azimuth in zip("ABC", (0.0, 2.0 * np.pi / 3.0, -2.0 * np.pi / 3.0)):
        radial = _azimuth(azimuth)
        legs.append(
            {
                "name": name,
                "kind": "UPS",
                "base": list(l0 * radial),
                "platform": list(l4 * radial),
                "hooke_axis": list(radial),
                "closed_length": l3 + p["cylinder_offset"],
                "cylinder": {
                    "mass": p["cylinder_mass"],
                    "com": p["cylinder_com"],
                    "inertia_transverse": p["cylinder_inertia_transverse"],
                    "inertia_axial": p["cylinder_inertia_axial"],
                    "length": p["cylinder_length"],
                },
                "piston": {
                    "mass": p["piston_mass"],
                    "com": l3 - p["piston_com"],
                    "inertia_transverse": p["piston_inertia_transverse"],
                    "inertia_axial": p["piston_inertia_axial"],
                    "length": l3,
                },
            }
        )
    return {
        "gravity": p["gravity"],
        "platform": {
            "origin": centre,
            "mass": p["platform_mass"],
            "com": list(p["platform_com"]),
            "inertia": [list(row) for row in p["platform_inertia"]],
        },
        "chain": [
            {
                "name": "z",
                "joint": "prismatic",
                "axis": [0.0, 0.0, 1.0],
                "point": [0.0, 0.0, l6],
                "home": l1 + l6,
                "mass": p["passive_link_mass"],
                "com": [0.0, 0.0, l6],
            },
            {"name": "alpha1", "joint": "revolute", "axis": [1.0, 0.0, 0.0], "point": centre},
            {"name": "alpha2", "joint": "revolute", "axis": [0.0, 1.0, 0.0], "point": centre},
        ],
        "leg": legs,
    }


def _turned(document, rotation):
    """The same member turned by ``rotation`` about the base origin (gravity stays along -z).

    Platform-frame vectors turn too: the platform's axes are the base axes at
    home.
    """

    def turn(table, vectors=(), tensors=()):
        for key in vectors:
            if key in table:
                table[key] = rotation @ np.asarray(table[key], dtype=float)
        for key in tensors:
            if key in table:
                table[key] = rotation @ np.asarray(table[key], dtype=float) @ rotation.T

    turn(document["platform"], ("origin", "com"), ("inertia",))
    for joint in document["chain"]:
        turn(joint, ("axis", "point", "com"), ("inertia",))
    for leg in document["leg"]:
        turn(leg, ("base", "platform", "hooke_axis", "axis", "ball_axis", "crank_tip"))
        if "crank" in leg:
            turn(leg["crank"], ("com",), ("inertia",))
    return document


def _plain(value):
    """Numpy arrays and scalars as the lists and floats of a parsed TOML document."""
    if isinstance(value, dict):
        return {key: _plain(item) for key, item in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(item) for item in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def _well_conditioned(reference, q, limit):
    try:
        measures = reference.condition(q)
    except (ValueError, np.linalg.LinAlgError):
        return False
    return measures["kappa"] < limit and measures["leg_kappa"].max() < limit


_GENERATORS = {
    "gough_stewart": _gough_stewart,
    "tricept": _tricept,
    "hexaglide": _hexaglide,
    "pus3_paper_leg": _pus3_paper_leg,
    "rus_stewart": _rus_stewart,
    "delta": _delta,
}


def random_member(rng, kind, tilt=0.3):
    """A random, well-conditioned member of the family as a document.

    Parameters
    ----------
    rng : numpy.random.Generator
    kind : str
        One of ``MEMBER_KINDS``.
    tilt : float
        Largest angle (rad) of the random rotation of the whole member (not
        for ``paper``); 0 keeps the preset's axes.

    Returns
    -------
    dict
        A document in the keys of docs/mechanisms.md (lists and floats, as tomllib gives).
    """
    if kind not in MEMBER_KINDS:
        raise ValueError(f"kind must be one of {MEMBER_KINDS}, got {kind!r}")
    for _ in range(_ATTEMPTS):
        if kind == "paper":
            document = paper_document(**random_paper_parameters(rng))
        else:
            document = _GENERATORS[kind](rng)
            document = _turned(document, _rotation(_random_unit(rng), rng.uniform(0.0, tilt)))
        document = _plain(document)
        reference = FamilyReference(document)
        if _well_conditioned(reference, reference.home, HOME_CONDITION_LIMIT):
            return document
    raise RuntimeError(f"no well-conditioned {kind} member in {_ATTEMPTS} attempts")


def random_motion(rng, document, n, size=1.0):
    """Random states near home that assemble and stay away from singularities.

    Parameters
    ----------
    rng : numpy.random.Generator
    document : dict
        A family document.
    n : int
        Number of samples.
    size : float
        Scale of the excursion from home: up to ``0.15 size`` rad for a
        revolute coordinate and ``0.08 size L_c`` for a prismatic one, ``L_c``
        the RMS distance of the ball centres from G; rates and accelerations
        of the same order per second and per second squared (times 3 and 10).

    Returns
    -------
    q, qd, qdd : ndarray, shape (n, k)
        Each sample assembles on the home branch with singularity measures
        below ``MOTION_CONDITION_LIMIT`` (samples are redrawn until it does).
    """
    reference = FamilyReference(document)
    balls = np.array([leg["platform"] for leg in reference.document["leg"]])
    length = np.sqrt(np.mean(np.sum(balls**2, axis=1)))
    scale = size * np.array(
        [
            0.15 if joint["joint"] == "revolute" else 0.08 * length
            for joint in reference.document["chain"]
        ]
    )
    k = len(scale)
    samples = []
    for _ in range(_ATTEMPTS * n):
        q = reference.home + scale * rng.uniform(-1.0, 1.0, size=k)
        if _well_conditioned(reference, q, MOTION_CONDITION_LIMIT):
            qd = 3.0 * scale * rng.uniform(-1.0, 1.0, size=k)
            qdd = 10.0 * scale * rng.uniform(-1.0, 1.0, size=k)
            samples.append((q, qd, qdd))
            if len(samples) == n:
                q, qd, qdd = (np.array(column) for column in zip(*samples))
                return q, qd, qdd
    raise RuntimeError(f"could not draw {n} well-conditioned samples")
