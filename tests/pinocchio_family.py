"""Independent Pinocchio reference for every member of the mechanism family.

This module is the external check of paradyn's kinematics and dynamics for
any member of the family of docs/mechanisms.md, written from that model and
its conventions alone. It shares no code with paradyn: it
reads a config document (the dict ``tomllib`` gives for a TOML file with
``[[chain]]`` and ``[[leg]]`` tables), applies the conventions' defaults and
lets Pinocchio do every kinematic and dynamic computation.

Method
------
The closed-loop mechanism is modelled as a kinematic *tree* by cutting the
ball joints:

* the passive chain: one Pinocchio joint per chain joint (revolute or
  prismatic about/along its axis), in order from the base. Body ``j``'s
  frame has its origin at the joint's ``point`` (its reference point) and the
  base axes at home, so that its pose is the product of exponentials
  ``T_j(q) = exp(S_1 (q_1 - h_1)) ... exp(S_j (q_j - h_j))`` applied to that
  point. Pinocchio's coordinate of joint ``j`` is ``q_j - h_j``. The platform
  is appended to the last body.
* each leg: its own three-joint branch from the base, in the leg-chain order
  of the conventions. UPS: revolute about ``u = hooke_axis`` at the base
  point (massless cross), revolute about the cross-fixed image of ``w0``
  (cylinder) and prismatic along the leg axis (piston, coordinate = the
  stroke). PUS: prismatic along the slider ``axis`` (slider, coordinate = the
  stroke), revolute about ``u`` (massless cross), revolute about ``w0``
  (rod). The first revolute joint's frame has axes ``(u, w0, v)``, ``v = u x
  w0``, so the two Hooke angles are Pinocchio's RX and RY coordinates and
  ``n = Rot(u, phi1) Rot(w0, phi2) n0``. Every joint frame's origin is the
  reference point of the body it moves (the base point, ``A3`` for the
  piston, the Hooke centre ``H`` for every body of a PUS leg).

For the coordinates ``q`` the chain's tree coordinates follow directly; each
leg's come from the loop closure ``c = p_ball - p_tip = 0`` solved by Newton
iterations on Pinocchio's forward kinematics, from the home configuration
(which gives the branch the conventions name: ``sin psi > 0``, and for PUS
the stroke root that is 0 at home) or from a previous solution. The tree
velocity is ``v = G qd`` with ``G`` the basis of ``ker J_c`` whose chain rows
are the identity, the acceleration ``a = G qdd + a0`` with ``J_c a0 =
-drift``. The tree's inverse dynamics ``tau = rnea(q, v, a)`` must then be
produced by the actuator forces and the ball forces, ``tau = S f + J_c^T
mu``, a ``4n x 4n`` linear system (``k = n``). The joint reactions are
Pinocchio's transmitted forces ``data.f`` after ``rnea`` with ``mu`` applied
as external forces (on the platform at the ball centre, ``-mu`` on the leg's
last body at its tip). In the coordinates ``q``, ``M = G^T M_tree G`` and
``h = G^T rnea(q, v, a0)``, so that ``J^T f = M qdd + h``.

Sign conventions
----------------
* ``force``: UPS, the force along ``+n`` the cylinder applies to the piston;
  PUS, the force along ``+axis`` the actuator (base) applies to the slider.
  Both are the generalized force of the actuated prismatic joint.
* ``ball_force``: the force ON THE PLATFORM BY the leg at the ball centre
  (``J_c = d(p_ball - p_tip)/dq``, so ``J_c^T mu`` applies ``mu`` to the
  platform and ``-mu`` to the leg), base axes.
* Joint reactions: the force and moment that body ``j - 1`` (the base for
  the first) applies to body ``j``, the moment about body ``j``'s reference
  point, base axes. A body is everything downstream of its joint up to the
  next joint; the platform is part of the last chain body. The actuated
  prismatic joint's reaction includes the actuator force.
* Potential energy ``sum m g z_com`` (zero at ``z = 0``), gravity ``-g z``.
"""

import re

import numpy as np
import pinocchio as pin

DEFAULT_GRAVITY = 9.81
LEG_KINDS = ("UPS", "PUS", "RUS")
JOINT_KINDS = ("revolute", "prismatic")

# Newton on the loop closure is iterated down to the round-off floor (until
# the residual stops decreasing), which must lie below this tolerance times
# the robot's length scale (at least 1 m).
_NEWTON_TOLERANCE = 1e-14
_NEWTON_MAX_ITERATIONS = 50
# Geometric degeneracies at configuration time (hooke_axis along the leg, rod
# perpendicular to its slider), on unit vectors.
_DEGENERATE = 1e-12
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


# --------------------------------------------------------------------------
# The config document with every default of the conventions applied


def _vector(value, what):
    vector = np.array(value, dtype=float)
    if vector.shape != (3,) or not np.all(np.isfinite(vector)):
        raise ValueError(f"{what} must be 3 finite numbers")
    return vector


def _direction(value, what):
    vector = _vector(value, what)
    norm = np.linalg.norm(vector)
    if norm == 0.0:
        raise ValueError(f"{what} is a zero vector")
    return vector / norm


def _scalar(table, key, default, what):
    value = float(table.get(key, default))
    if not np.isfinite(value):
        raise ValueError(f"{what}.{key} must be finite")
    return value


def _mass(table, what):
    mass = _scalar(table, "mass", 0.0, what)
    if mass < 0.0:
        raise ValueError(f"{what}.mass must be >= 0")
    return mass


def _inertia(value, what):
    tensor = np.array(value, dtype=float)
    if tensor.shape != (3, 3) or not np.all(np.isfinite(tensor)):
        raise ValueError(f"{what} must be a finite 3x3 matrix")
    scale = max(1.0, np.abs(tensor).max())
    if np.abs(tensor - tensor.T).max() > 1e-12 * scale:
        raise ValueError(f"{what} must be symmetric")
    if np.linalg.eigvalsh(tensor).min() < -1e-12 * scale:
        raise ValueError(f"{what} must be positive semi-definite")
    return tensor


def _name(entry, what, taken):
    name = entry.get("name")
    if not isinstance(name, str) or not _IDENTIFIER.match(name) or name == "t":
        raise ValueError(f"{what}.name must be an identifier other than 't', got {name!r}")
    if name in taken:
        raise ValueError(f"{what}: duplicate name {name!r}")
    taken.add(name)
    return name


def _rod(table, length, what):
    """Cylinder, piston or rod: mass, com distance, transverse/axial inertia."""
    mass = _mass(table, what)
    rod = {
        "mass": mass,
        "com": _scalar(table, "com", length / 2.0, what),
        "inertia_transverse": _scalar(table, "inertia_transverse", mass * length**2 / 12.0, what),
        "inertia_axial": _scalar(table, "inertia_axial", 0.0, what),
    }
    if rod["inertia_transverse"] < 0.0 or rod["inertia_axial"] < 0.0:
        raise ValueError(f"{what}: inertias must be >= 0")
    return rod


def resolve_document(document):
    """Return the member's description with every default applied.

    Parameters
    ----------
    document : dict
        A family config as ``tomllib`` parses it: ``gravity`` (optional),
        ``platform`` (table), ``chain`` and ``leg`` (lists of tables), in the
        keys of docs/mechanisms.md. Other top-level keys (``trajectory``, ``limits``)
        are ignored.

    Returns
    -------
    dict
        ``gravity`` (float); ``platform``: ``origin`` (3,), ``mass``,
        ``com`` (3,) from G in platform axes, ``inertia`` (3, 3);
        ``chain``: list of dicts with ``name``, ``joint``, unit ``axis``,
        ``point`` (the body's reference point, base frame at home),
        ``home``, ``mass``, ``com`` (base frame at home), ``inertia``;
        ``leg``: list of dicts with ``name``, ``kind``, ``base``,
        ``platform``, unit ``hooke_axis`` and ``ball_axis`` and, for UPS,
        ``closed_length`` and ``cylinder``/``piston`` tables (``mass``,
        ``com``, ``inertia_transverse``, ``inertia_axial``, ``length``), for
        PUS unit ``axis``, ``rod_length`` (derived: ``|ball_home - base|``),
        ``slider`` (``mass``) and ``rod`` (``mass``, ``com``,
        ``inertia_transverse``, ``inertia_axial``).

    Raises
    ------
    ValueError
        On a malformed or degenerate document (zero directions, a revolute
        joint without ``point``, a massive platform without ``inertia``,
        ``hooke_axis`` along the leg at home, a PUS rod perpendicular to its
        slider at home, ``n != k``, ...).
    """
    gravity = _scalar(document, "gravity", DEFAULT_GRAVITY, "gravity")

    table = document.get("platform", {})
    mass = _mass(table, "platform")
    if mass > 0.0 and "inertia" not in table:
        raise ValueError("platform.inertia is required when platform.mass > 0")
    platform = {
        "origin": _vector(table.get("origin", np.zeros(3)), "platform.origin"),
        "mass": mass,
        "com": _vector(table.get("com", np.zeros(3)), "platform.com"),
        "inertia": _inertia(table.get("inertia", np.zeros((3, 3))), "platform.inertia"),
    }

    entries = list(document.get("chain", []))
    if not 1 <= len(entries) <= 6:
        raise ValueError(f"the chain must have 1 to 6 joints, got {len(entries)}")
    names = set()
    chain = []
    previous_point = np.zeros(3)
    for index, entry in enumerate(entries):
        what = f"chain[{index}]"
        name = _name(entry, what, names)
        what = f"chain.{name}"
        joint = entry.get("joint")
        if joint not in JOINT_KINDS:
            raise ValueError(f"{what}.joint must be 'revolute' or 'prismatic', got {joint!r}")
        if joint == "revolute" and "point" not in entry:
            raise ValueError(f"{what}.point is required for a revolute joint")
        point = _vector(entry.get("point", previous_point), f"{what}.point")
        chain.append(
            {
                "name": name,
                "joint": joint,
                "axis": _direction(entry.get("axis"), f"{what}.axis"),
                "point": point,
                "home": _scalar(entry, "home", 0.0, what),
                "mass": _mass(entry, what),
                "com": _vector(entry.get("com", point), f"{what}.com"),
                "inertia": _inertia(entry.get("inertia", np.zeros((3, 3))), f"{what}.inertia"),
            }
        )
        previous_point = point

    entries = list(document.get("leg", []))
    if len(entries) != len(chain):
        raise ValueError(f"{len(entries)} legs for {len(chain)} chain joints: need n = k")
    names = set()
    legs = []
    for index, entry in enumerate(entries):
        name = _name(entry, f"leg[{index}]", names)
        what = f"leg.{name}"
        kind = entry.get("kind")
        if kind not in LEG_KINDS:
            raise ValueError(f"{what}.kind must be 'UPS', 'PUS' or 'RUS', got {kind!r}")
        leg = {
            "name": name,
            "kind": kind,
            "base": _vector(entry.get("base"), f"{what}.base"),
            "platform": _vector(entry.get("platform"), f"{what}.platform"),
            "hooke_axis": _direction(entry.get("hooke_axis"), f"{what}.hooke_axis"),
            "ball_axis": _direction(entry.get("ball_axis", (0.0, 0.0, 1.0)), f"{what}.ball_axis"),
        }
        # At home the platform axes are the base axes and the Hooke centre is
        # the base point (UPS), the base point at zero stroke (PUS) or the
        # crank's tip (RUS).
        if kind == "RUS":
            leg["crank_tip"] = _vector(entry.get("crank_tip"), f"{what}.crank_tip")
        home_leg = platform["origin"] + leg["platform"] - leg.get("crank_tip", leg["base"])
        home_length = np.linalg.norm(home_leg)
        if home_length == 0.0:
            raise ValueError(f"{what}: the ball joint is at the Hooke centre at home")
        n0 = home_leg / home_length
        if np.linalg.norm(np.cross(n0, leg["hooke_axis"])) < _DEGENERATE:
            raise ValueError(f"{what}.hooke_axis lies along the leg at home")
        if kind == "UPS":
            closed = _scalar(entry, "closed_length", home_length, what)
            leg["closed_length"] = closed
            for body in ("cylinder", "piston"):
                body_table = entry.get(body, {})
                length = _scalar(body_table, "length", closed, f"{what}.{body}")
                leg[body] = _rod(body_table, length, f"{what}.{body}") | {"length": length}
        elif kind == "RUS":
            leg["axis"] = _direction(entry.get("axis"), f"{what}.axis")
            crank = leg["crank_tip"] - leg["base"]
            radial = crank - (crank @ leg["axis"]) * leg["axis"]
            leg["crank_radius"] = np.linalg.norm(radial)
            if leg["crank_radius"] < _DEGENERATE:
                raise ValueError(f"{what}.crank_tip lies on the motor axis")
            path = np.cross(leg["axis"], radial) / leg["crank_radius"]  # the tip's direction of motion
            if abs(path @ n0) < _DEGENERATE:
                raise ValueError(f"{what}: the rod is perpendicular to its crank tip's path at home")
            leg["branch"] = np.sign(path @ n0)
            # A rod of another length than the home distance turns the crank
            # at home to where it reaches, on the same branch.
            length = _scalar(entry, "rod_length", home_length, what)
            d = platform["origin"] + leg["platform"] - leg["base"]
            a, tangent = leg["axis"], np.cross(leg["axis"], radial)
            A, B = d @ radial, d @ tangent
            E = (d @ d + crank @ crank - length**2) / 2.0 - (crank @ a) * (d @ a)
            if A * A + B * B < E * E:
                raise ValueError(f"{what}.rod_length cannot reach the ball joint from the crank at home")
            home_stroke = np.arctan2(B, A) - leg["branch"] * np.arccos(E / np.hypot(A, B))
            leg["home_stroke"] = 0.0 if length == home_length else np.mod(home_stroke + np.pi, 2 * np.pi) - np.pi
            leg["rod_length"] = length
            crank_table = entry.get("crank", {})
            leg["crank"] = {
                "mass": _mass(crank_table, f"{what}.crank"),
                "com": _vector(crank_table.get("com", leg["base"]), f"{what}.crank.com"),
                "inertia": _inertia(crank_table.get("inertia", np.zeros((3, 3))), f"{what}.crank.inertia"),
            }
            leg["rod"] = _rod(entry.get("rod", {}), length, f"{what}.rod")
        else:
            leg["axis"] = _direction(entry.get("axis"), f"{what}.axis")
            if abs(leg["axis"] @ n0) < _DEGENERATE:
                raise ValueError(f"{what}: the rod is perpendicular to its slider at home")
            # The rod's length (default the leg's at home) puts the Hooke centre at
            # home at the root of |home_leg - stroke axis| = length nearer base.
            length = _scalar(entry, "rod_length", home_length, what)
            along = leg["axis"] @ home_leg
            discriminant = along**2 - home_leg @ home_leg + length**2
            if discriminant < 0.0:
                raise ValueError(f"{what}.rod_length cannot reach the ball joint from the slider at home")
            leg["home_stroke"] = 0.0 if length == home_length else along - np.sign(along) * np.sqrt(discriminant)
            leg["rod_length"] = length
            leg["slider"] = {"mass": _mass(entry.get("slider", {}), f"{what}.slider")}
            leg["rod"] = _rod(entry.get("rod", {}), length, f"{what}.rod")
        legs.append(leg)
    return {"gravity": gravity, "platform": platform, "chain": chain, "leg": legs}


# --------------------------------------------------------------------------
# The cut-open tree


def _axisymmetric(mass, com_distance, axis, transverse, axial):
    """Spatial inertia of a body of revolution about ``axis`` through the frame origin.

    ``com_distance`` is the com's distance from the origin along ``axis``
    (body-frame components); the moments are about the com.
    """
    nn = np.outer(axis, axis)
    return pin.Inertia(mass, com_distance * axis, transverse * (np.eye(3) - nn) + axial * nn)


def _hooke_frame(hooke_axis, leg_axis):
    """Rotation with columns ``(u, w0, v)``: ``w0 = unit(n0 x u)``, ``v = u x w0``."""
    w0 = np.cross(leg_axis, hooke_axis)
    w0 /= np.linalg.norm(w0)
    return np.column_stack([hooke_axis, w0, np.cross(hooke_axis, w0)])


class _Leg:
    """Where one leg sits in the tree.

    ``joints``: the three joint ids in leg-chain order; ``index``: their
    velocity (= configuration) indices; ``stroke``, ``phi1``, ``phi2``: the
    slot (0, 1, 2) of the actuated joint and of the two Hooke angles;
    ``cross``, ``last``: joint ids of the cross and of the cylinder/rod;
    ``axis``: the leg axis ``n0`` in the cylinder's/rod's frame; ``home``:
    the three tree coordinates at home.
    """

    def __init__(self, kind, joints, model, axis, home, tip, ball):
        self.joints = joints
        self.index = [model.joints[j].idx_v for j in joints]
        self.stroke, self.phi1, self.phi2 = (2, 0, 1) if kind == "UPS" else (0, 1, 2)
        self.cross = joints[self.phi1]
        self.last = joints[2]
        self.axis = axis
        self.home = home
        self.tip, self.ball = tip, ball


class FamilyReference:
    """A family member built in Pinocchio: inverse kinematics and dynamics.

    Parameters
    ----------
    document : dict
        The member's config in the keys of docs/mechanisms.md (see ``resolve_document``).

    Attributes
    ----------
    document : dict
        The resolved document (every default applied).
    coordinate_names, leg_names, leg_kinds : tuple of str
    home : ndarray, shape (k,)
        The coordinates at home.
    model : pinocchio.Model
        The cut-open tree: chain joints first (ids ``1..k``, velocity indices
        ``0..k-1``), then each leg's three joints.
    chain_joints : tuple of int
        Joint ids of the chain.
    leg_joints : tuple of tuple of int
        Per leg, the ids of its joints 0, 1, 2 (leg-chain order).
    """

    def __init__(self, document):
        self.document = doc = resolve_document(document)
        self.coordinate_names = tuple(joint["name"] for joint in doc["chain"])
        self.leg_names = tuple(leg["name"] for leg in doc["leg"])
        self.leg_kinds = tuple(leg["kind"] for leg in doc["leg"])
        self.home = np.array([joint["home"] for joint in doc["chain"]])
        self._build()
        self.chain_joints = tuple(self._chain)
        self.leg_joints = tuple(leg.joints for leg in self._legs)
        self._data = self.model.createData()
        k = len(self._chain)
        self._chain_index = np.arange(k)
        self._leg_index = np.array([i for leg in self._legs for i in leg.index])
        self._stroke_index = np.array([leg.index[leg.stroke] for leg in self._legs])
        self._hooke_index = np.array(
            [leg.index[slot] for leg in self._legs for slot in (leg.phi1, leg.phi2)]
        )
        balls = np.array([leg["platform"] for leg in doc["leg"]])
        self._characteristic_length = np.sqrt(np.mean(np.sum(balls**2, axis=1)))
        lengths = [np.linalg.norm(p) for p in (doc["platform"]["origin"], *balls)]
        lengths += [np.linalg.norm(joint["point"]) for joint in doc["chain"]]
        lengths += [np.linalg.norm(leg["base"]) for leg in doc["leg"]]
        self._length_scale = max(1.0, *lengths)

    def _build(self):
        doc = self.document
        model = pin.Model()
        model.gravity = pin.Motion(np.array([0.0, 0.0, -doc["gravity"]]), np.zeros(3))

        # Chain: body j's frame sits at point_j with the base axes at home.
        parent, parent_point = 0, np.zeros(3)
        self._chain = []
        for joint in doc["chain"]:
            if joint["joint"] == "revolute":
                joint_model = pin.JointModelRevoluteUnaligned(joint["axis"])
            else:
                joint_model = pin.JointModelPrismaticUnaligned(joint["axis"])
            placement = pin.SE3(np.eye(3), joint["point"] - parent_point)
            parent = model.addJoint(parent, joint_model, placement, joint["name"])
            model.appendBodyToJoint(
                parent,
                pin.Inertia(joint["mass"], joint["com"] - joint["point"], joint["inertia"]),
                pin.SE3.Identity(),
            )
            self._chain.append(parent)
            parent_point = joint["point"]
        last, last_point = parent, parent_point

        # Platform: G in the last body's frame, platform axes = base axes at home.
        platform = doc["platform"]
        origin = platform["origin"] - last_point
        model.appendBodyToJoint(
            last,
            pin.Inertia(platform["mass"], platform["com"], platform["inertia"]),
            pin.SE3(np.eye(3), origin),
        )
        self._platform_frame = model.addFrame(
            pin.Frame("G", last, pin.SE3(np.eye(3), origin), pin.FrameType.OP_FRAME)
        )

        self._legs = []
        for leg in doc["leg"]:
            name = leg["name"]
            # The leg (rod) axis at home, from the Hooke centre there.
            home_leg = platform["origin"] + leg["platform"] - leg.get("crank_tip", leg["base"])
            if leg["kind"] == "PUS":
                home_leg = home_leg - leg["home_stroke"] * leg["axis"]
            if leg["kind"] == "RUS":  # from the crank tip at the home stroke
                turn = pin.AngleAxis(leg["home_stroke"], leg["axis"]).matrix()
                tip = leg["base"] + turn @ (leg["crank_tip"] - leg["base"])
                home_leg = platform["origin"] + leg["platform"] - tip
            frame = _hooke_frame(leg["hooke_axis"], home_leg / np.linalg.norm(home_leg))
            # n0 in the Hooke frame (u, w0, v) is (-cos beta, 0, sin beta),
            # written so (components within [-1, 1], the w0 one exactly 0)
            # that the rods' inertia tensors are exactly positive.
            beta = np.arctan2(frame[:, 2] @ home_leg, -frame[:, 0] @ home_leg)
            axis = np.array([-np.cos(beta), 0.0, np.sin(beta)])
            at_base = pin.SE3(frame, leg["base"])
            if leg["kind"] == "UPS":
                cylinder_table, piston_table = leg["cylinder"], leg["piston"]
                closed, piston_length = leg["closed_length"], piston_table["length"]
                cross = model.addJoint(0, pin.JointModelRX(), at_base, f"{name}_u")
                cylinder = model.addJoint(
                    cross, pin.JointModelRY(), pin.SE3.Identity(), f"{name}_w"
                )
                model.appendBodyToJoint(
                    cylinder, self._rod_inertia(cylinder_table, axis), pin.SE3.Identity()
                )
                # The piston's frame origin is A3 = base + (closed - piston_length + stroke) n.
                piston = model.addJoint(
                    cylinder,
                    pin.JointModelPrismaticUnaligned(axis),
                    pin.SE3(np.eye(3), (closed - piston_length) * axis),
                    f"{name}_stroke",
                )
                model.appendBodyToJoint(
                    piston,
                    self._rod_inertia(piston_table, axis, piston_length - piston_table["com"]),
                    pin.SE3.Identity(),
                )
                joints, tip_length = (cross, cylinder, piston), piston_length
                home = np.array([0.0, 0.0, np.linalg.norm(home_leg) - closed])
            elif leg["kind"] == "RUS":
                # The crank's frame at base, with the base axes at zero stroke
                # (its coordinate is the stroke); the Hooke frame (u, w0, v),
                # given at home, at the tip, fixed in the crank: both turned
                # back from home by the home stroke.
                crank = model.addJoint(
                    0, pin.JointModelRevoluteUnaligned(leg["axis"]), pin.SE3(np.eye(3), leg["base"]),
                    f"{name}_stroke",
                )
                back = turn.T
                crank_table = leg["crank"]
                model.appendBodyToJoint(
                    crank,
                    pin.Inertia(crank_table["mass"], back @ (crank_table["com"] - leg["base"]),
                                back @ crank_table["inertia"] @ back.T),
                    pin.SE3.Identity(),
                )
                cross = model.addJoint(
                    crank, pin.JointModelRX(), pin.SE3(back @ frame, leg["crank_tip"] - leg["base"]), f"{name}_u"
                )
                rod = model.addJoint(cross, pin.JointModelRY(), pin.SE3.Identity(), f"{name}_w")
                model.appendBodyToJoint(rod, self._rod_inertia(leg["rod"], axis), pin.SE3.Identity())
                joints, tip_length = (crank, cross, rod), leg["rod_length"]
                home = np.array([leg["home_stroke"], 0.0, 0.0])
            else:
                slider = model.addJoint(
                    0,
                    pin.JointModelPrismaticUnaligned(frame.T @ leg["axis"]),
                    at_base,
                    f"{name}_stroke",
                )
                model.appendBodyToJoint(
                    slider,
                    pin.Inertia(leg["slider"]["mass"], np.zeros(3), np.zeros((3, 3))),
                    pin.SE3.Identity(),
                )
                cross = model.addJoint(slider, pin.JointModelRX(), pin.SE3.Identity(), f"{name}_u")
                rod = model.addJoint(cross, pin.JointModelRY(), pin.SE3.Identity(), f"{name}_w")
                model.appendBodyToJoint(
                    rod, self._rod_inertia(leg["rod"], axis), pin.SE3.Identity()
                )
                joints, tip_length = (slider, cross, rod), leg["rod_length"]
                home = np.array([leg["home_stroke"], 0.0, 0.0])
            tip = model.addFrame(
                pin.Frame(
                    f"{name}_tip",
                    joints[2],
                    pin.SE3(np.eye(3), tip_length * axis),
                    pin.FrameType.OP_FRAME,
                )
            )
            ball = model.addFrame(
                pin.Frame(
                    f"{name}_ball",
                    last,
                    pin.SE3(np.eye(3), origin + leg["platform"]),
                    pin.FrameType.OP_FRAME,
                )
            )
            self._legs.append(_Leg(leg["kind"], joints, model, axis, home, tip, ball))
        self.model = model

    @staticmethod
    def _rod_inertia(table, axis, com_distance=None):
        """Axisymmetric body about ``axis``; com at ``table['com']`` unless given."""
        if com_distance is None:
            com_distance = table["com"]
        return _axisymmetric(
            table["mass"], com_distance, axis, table["inertia_transverse"], table["inertia_axial"]
        )

    # ----------------------------------------------------------------------
    # Kinematics

    def _closure(self, config):
        """Loop-closure residual ``p_ball - p_tip`` (3n,) and ``J_c`` (3n, nv) at ``config``."""
        model, data = self.model, self._data
        pin.computeJointJacobians(model, data, config)
        pin.updateFramePlacements(model, data)
        residual, rows = [], []
        for leg in self._legs:
            residual.append(data.oMf[leg.ball].translation - data.oMf[leg.tip].translation)
            j_ball = pin.getFrameJacobian(model, data, leg.ball, pin.LOCAL_WORLD_ALIGNED)[:3]
            j_tip = pin.getFrameJacobian(model, data, leg.tip, pin.LOCAL_WORLD_ALIGNED)[:3]
            rows.append(j_ball - j_tip)
        return np.concatenate(residual), np.vstack(rows)

    def _assemble(self, q, guess):
        """Tree configuration closing every loop, and ``J_c`` there.

        Newton on the legs' coordinates (the platform's points do not depend
        on them), iterated to the round-off floor, from home or ``guess``.
        """
        q = np.asarray(q, dtype=float)
        if q.shape != self.home.shape:
            raise ValueError(f"q must have shape {self.home.shape}, got {q.shape}")
        config = np.zeros(self.model.nq)
        config[self._chain_index] = q - self.home
        for number, leg in enumerate(self._legs):
            if guess is None:
                config[leg.index] = leg.home
            else:
                start = np.empty(3)
                start[leg.stroke] = guess["stroke"][number]
                start[leg.phi1] = guess["phi10"][number]
                start[leg.phi2] = guess["phi21"][number]
                config[leg.index] = start

        tolerance = _NEWTON_TOLERANCE * self._length_scale
        previous = np.inf
        for _ in range(_NEWTON_MAX_ITERATIONS + 1):
            residual, jacobian = self._closure(config)
            error = np.max(np.abs(residual))
            if error == 0.0 or (error < tolerance and error >= previous):
                break
            previous = error
            try:
                config[self._leg_index] -= np.linalg.solve(jacobian[:, self._leg_index], residual)
            except np.linalg.LinAlgError:
                raise ValueError(f"pose q = {q} cannot be assembled: singular leg") from None
        else:
            raise ValueError(
                f"pose q = {q} cannot be assembled: loop closure residual {error:.3e} m"
            )
        # Whole turns of a Hooke angle leave the pose unchanged; on the home
        # branch (0 < psi < pi) both angles lie in [-pi, pi).
        config[self._hooke_index] = np.mod(config[self._hooke_index] + np.pi, 2.0 * np.pi) - np.pi
        self._check_branch(q, config)
        _, jacobian = self._closure(config)
        return config, jacobian

    def _check_branch(self, q, config):
        """Reject a closed pose off the branch continuous with home.

        Both kinds: ``sin psi = n . Rot(u, phi1) v > 0`` (the cross frame's
        local z is ``Rot(u, phi1) v``). UPS: leg length ``closed + stroke >
        0``. PUS: ``s . n`` keeps its sign at home (the stroke root
        ``s.d - sigma sqrt(...)``).
        """
        data = self._data
        pin.forwardKinematics(self.model, data, config)
        for leg, table in zip(self._legs, self.document["leg"]):
            n = data.oMi[leg.last].rotation @ leg.axis
            sin_psi = n @ data.oMi[leg.cross].rotation[:, 2]
            if table["kind"] == "UPS":
                on_branch = table["closed_length"] + config[leg.index[leg.stroke]] > 0.0
            elif table["kind"] == "RUS":
                tip = data.oMi[leg.cross].translation - table["base"]
                on_branch = table["branch"] * (np.cross(table["axis"], tip) @ n) > 0.0
            else:
                home_leg = self.document["platform"]["origin"] + table["platform"] - table["base"]
                on_branch = (table["axis"] @ n) * (table["axis"] @ home_leg) > 0.0
            if sin_psi <= 0.0 or not on_branch:
                raise ValueError(
                    f"pose q = {q} cannot be assembled on the home branch (leg {table['name']})"
                )

    def _state(self, q, qd, guess=None):
        """Closed tree state for ``q, qd``.

        Returns
        -------
        config, velocity : ndarray, shape (nv,)
        basis : ndarray, shape (nv, k)
            ``G``: tree velocity per unit ``qd`` (``J_c G = 0``, chain rows
            the identity).
        bias_acceleration : ndarray, shape (nv,)
            ``a0``: tree acceleration at ``qdd = 0`` (``J_c a0 = -drift``).
        constraint : ndarray, shape (3n, nv)
            ``J_c``.
        """
        config, constraint = self._assemble(q, guess)
        k = len(self._chain)
        legs = constraint[:, self._leg_index]
        basis = np.zeros((self.model.nv, k))
        basis[self._chain_index] = np.eye(k)
        try:
            basis[self._leg_index] = -np.linalg.solve(legs, constraint[:, self._chain_index])
        except np.linalg.LinAlgError:
            raise ValueError(f"pose q = {q} is singular for a leg") from None
        velocity = basis @ np.asarray(qd, dtype=float)

        # Drift: the relative classical acceleration of ball and tip at a = 0.
        model, data = self.model, self._data
        pin.forwardKinematics(model, data, config, velocity, np.zeros(model.nv))
        drift = np.concatenate(
            [
                pin.getFrameClassicalAcceleration(
                    model, data, leg.ball, pin.LOCAL_WORLD_ALIGNED
                ).linear
                - pin.getFrameClassicalAcceleration(
                    model, data, leg.tip, pin.LOCAL_WORLD_ALIGNED
                ).linear
                for leg in self._legs
            ]
        )
        bias_acceleration = np.zeros(model.nv)
        bias_acceleration[self._leg_index] = -np.linalg.solve(legs, drift)
        return config, velocity, basis, bias_acceleration, constraint

    # ----------------------------------------------------------------------
    # Public API

    def solve(self, q, qd, qdd, guess=None):
        """Inverse kinematics and dynamics at one state.

        Parameters
        ----------
        q, qd, qdd : array_like, shape (k,)
            Coordinates (absolute, ``home`` at home), rates and accelerations,
            in chain order.
        guess : dict, optional
            A previous result of ``solve``: Newton starts from its legs'
            coordinates instead of home (for continuation along a motion).

        Returns
        -------
        dict
            ``stroke``, ``stroke_rate``, ``stroke_accel``, ``force`` (n,);
            ``phi10``, ``phi21`` and ``phi10_rate``, ``phi21_rate``,
            ``phi10_accel``, ``phi21_accel`` (n,): the Hooke angles phi1,
            phi2 and their derivatives; ``ball_force`` (n, 3);
            ``leg_joint_force``, ``leg_joint_moment`` (n, 3, 3): leg, leg
            joint j = 0, 1, 2, component; ``chain_joint_force``,
            ``chain_joint_moment`` (k, 3); ``ball_joint`` (n, 3): ball
            centres; ``platform_position`` (3,): G; ``platform_rotation``
            (3, 3); ``kinetic_energy``, ``potential_energy`` (float);
            ``jacobian`` (n, k): d stroke / dq. Base axes throughout; see the
            module docstring for the signs.

        Raises
        ------
        ValueError
            If the pose cannot be assembled on the home branch, or is
            singular.
        """
        model, data = self.model, self._data
        config, velocity, basis, bias_acceleration, constraint = self._state(q, qd, guess)
        acceleration = basis @ np.asarray(qdd, dtype=float) + bias_acceleration

        # Actuators and cut ball joints produce the tree's joint forces.
        n = len(self._legs)
        tau = pin.rnea(model, data, config, velocity, acceleration)
        selection = np.zeros((model.nv, n))
        selection[self._stroke_index, np.arange(n)] = 1.0
        try:
            unknowns = np.linalg.solve(np.hstack([selection, constraint.T]), tau)
        except np.linalg.LinAlgError:
            raise ValueError(
                f"pose q = {q} is singular: the actuator forces are not unique"
            ) from None
        force, ball_force = unknowns[:n], unknowns[n:].reshape(n, 3)

        # Reactions: rnea again with the ball forces as external forces (on
        # the platform at the ball, the opposite on the leg at its tip), in
        # each joint's local frame about its origin.
        external = [pin.Force.Zero() for _ in range(model.njoints)]
        platform_joint = self._chain[-1]
        for leg, mu in zip(self._legs, ball_force):
            ball = data.oMf[leg.ball].translation
            tip = data.oMf[leg.tip].translation
            external[platform_joint] += data.oMi[platform_joint].actInv(
                pin.Force(mu, np.cross(ball, mu))
            )
            external[leg.last] += data.oMi[leg.last].actInv(pin.Force(-mu, np.cross(tip, -mu)))
        pin.rnea(model, data, config, velocity, acceleration, external)

        def reaction(joint):
            rotation = data.oMi[joint].rotation
            return rotation @ data.f[joint].linear, rotation @ data.f[joint].angular

        chain = [reaction(j) for j in self._chain]
        legs = [[reaction(j) for j in leg.joints] for leg in self._legs]

        def per_leg(values, slot):
            return np.array([values[leg.index[getattr(leg, slot)]] for leg in self._legs])

        pin.updateFramePlacements(model, data)
        platform = data.oMf[self._platform_frame]
        return {
            "stroke": per_leg(config, "stroke"),
            "stroke_rate": per_leg(velocity, "stroke"),
            "stroke_accel": per_leg(acceleration, "stroke"),
            "force": force,
            "phi10": per_leg(config, "phi1"),
            "phi21": per_leg(config, "phi2"),
            "phi10_rate": per_leg(velocity, "phi1"),
            "phi21_rate": per_leg(velocity, "phi2"),
            "phi10_accel": per_leg(acceleration, "phi1"),
            "phi21_accel": per_leg(acceleration, "phi2"),
            "ball_force": ball_force,
            "leg_joint_force": np.array([[f for f, _ in leg] for leg in legs]),
            "leg_joint_moment": np.array([[m for _, m in leg] for leg in legs]),
            "chain_joint_force": np.array([f for f, _ in chain]),
            "chain_joint_moment": np.array([m for _, m in chain]),
            "ball_joint": np.array([data.oMf[leg.ball].translation for leg in self._legs]),
            "platform_position": platform.translation.copy(),
            "platform_rotation": platform.rotation.copy(),
            "kinetic_energy": float(pin.computeKineticEnergy(model, data, config, velocity)),
            "potential_energy": float(pin.computePotentialEnergy(model, data, config)),
            "jacobian": basis[self._stroke_index],
        }

    def mass_matrix(self, q):
        """Mass matrix in the coordinates q: ``G^T M_tree G`` (k, k)."""
        config, _, basis, _, _ = self._state(q, np.zeros(len(self._chain)))
        return basis.T @ pin.crba(self.model, self._data, config) @ basis

    def bias(self, q, qd):
        """Coriolis, centrifugal and gravity terms ``h`` in q: ``G^T rnea(q, v, a0)`` (k,).

        With ``mass_matrix``, ``J^T f = M qdd + h``: ``G^T S = J^T`` and
        ``G^T J_c^T = 0`` project ``tau = S f + J_c^T mu`` on the motions
        that keep the loops closed.
        """
        config, velocity, basis, bias_acceleration, _ = self._state(q, qd)
        return basis.T @ pin.rnea(self.model, self._data, config, velocity, bias_acceleration)

    def condition(self, q):
        """Singularity measures of the conventions at ``q``.

        Returns
        -------
        dict
            ``kappa``: ``||J D||_F ||(J D)^-1||_F / k``, ``D = diag(1 for a
            prismatic coordinate, 1 / L_c for a revolute one)``, ``L_c`` the
            RMS distance of the ball centres from G; ``leg_kappa`` (n,): the
            same measure of each leg's 3x3 matrix of ball velocity per unit
            leg-joint rate, revolute columns divided by the Hooke-centre to
            ball distance.
        """
        config, _, basis, _, constraint = self._state(q, np.zeros(len(self._chain)))

        def measure(matrix):
            inverse = np.linalg.inv(matrix)
            return np.linalg.norm(matrix) * np.linalg.norm(inverse) / len(matrix)

        scale = np.array(
            [
                1.0 if j["joint"] == "prismatic" else 1.0 / self._characteristic_length
                for j in self.document["chain"]
            ]
        )
        leg_kappa = []
        for number, (leg, table) in enumerate(zip(self._legs, self.document["leg"])):
            rows = slice(3 * number, 3 * number + 3)
            columns = -constraint[rows, leg.index]  # d p_tip / d leg coordinates
            if table["kind"] == "UPS":
                reach = table["closed_length"] + config[leg.index[leg.stroke]]
            else:
                reach = table["rod_length"]
            columns[:, [leg.phi1, leg.phi2]] /= reach
            if table["kind"] == "RUS":  # the crank's column over its radius
                columns[:, leg.stroke] /= table["crank_radius"]
            leg_kappa.append(measure(columns))
        return {
            "kappa": measure(basis[self._stroke_index] * scale),
            "leg_kappa": np.array(leg_kappa),
        }
