"""A member of the mechanism family, as its config describes it.

Plain, frozen data, checked for types and structure by the config reader
(:func:`paradyn.load_config`) and for geometry by the C++ model: a passive
chain of revolute and prismatic joints, whose coordinates are ``q``, from
the base to the platform, and as many actuated legs of kind UPS, PUS or RUS,
each ending in a ball joint on the platform. Field names are the config's
keys (:data:`paradyn.schema.FAMILY`); SI units. A field that is None takes
the default the model derives, as the schema says (``Key.derived``).

Vectors are tuples of 3 floats, 3x3 matrices tuples of 3 such rows; points
and axes are in the base frame at the home pose unless noted.
"""

from dataclasses import dataclass

from .actuator import LegActuator
from .drive import LegDrive

Vector = tuple[float, float, float]
Matrix = tuple[Vector, Vector, Vector]


@dataclass(frozen=True)
class Platform:
    """The platform, rigidly fixed to the last body of the chain.

    Attributes
    ----------
    origin : Vector
        ``G``, the origin of the platform's frame at home (m); the frame has
        the base's axes at home.
    mass : float
        kg.
    com : Vector
        Centre of mass from ``G``, platform axes (m).
    inertia : Matrix or None
        About the centre of mass, platform axes (kg m^2); None: zero, when
        the mass is 0 (the model requires it when the mass is not).
    """

    origin: Vector
    mass: float
    com: Vector
    inertia: Matrix | None


@dataclass(frozen=True)
class ChainJoint:
    """One joint of the passive chain (a ``[[chain]]`` entry) and the body it moves.

    Attributes
    ----------
    name : str
        The coordinate's name (columns, ``trajectory.NAME_amplitude``).
    joint : {"revolute", "prismatic"}
    axis : Vector
        The joint's axis (any non-zero length; the model normalises it).
    point : Vector or None
        A point on a revolute joint's axis (m), the reference point of the
        body it moves; None for a prismatic joint: the previous joint's
        point (the base origin for the first).
    home : float
        The coordinate at the home pose (m or rad).
    mass : float
        Of the body the joint moves (kg).
    com : Vector or None
        Its centre of mass (m); None: the joint's point.
    inertia : Matrix
        About its centre of mass, base axes at home (kg m^2).
    """

    name: str
    joint: str
    axis: Vector
    point: Vector | None
    home: float
    mass: float
    com: Vector | None
    inertia: Matrix


@dataclass(frozen=True)
class Tube:
    """A UPS leg's cylinder or piston: an axisymmetric body along the leg.

    Attributes
    ----------
    mass : float
        kg.
    com : float or None
        Centre of mass (m): the cylinder's from the leg's base along the
        leg, the piston's from the ball joint back along it; None: half the
        length.
    inertia_transverse : float or None
        About the centre of mass, across the leg (kg m^2); None: a slender
        rod's, ``mass length^2 / 12``.
    inertia_axial : float
        About the leg axis (kg m^2).
    length : float or None
        m; None: the leg's closed length.
    """

    mass: float
    com: float | None
    inertia_transverse: float | None
    inertia_axial: float
    length: float | None


@dataclass(frozen=True)
class Slider:
    """A PUS leg's actuated slider, which translates along the leg's ``axis``.

    Attributes
    ----------
    mass : float
        kg.
    """

    mass: float


@dataclass(frozen=True)
class Rod:
    """A PUS or RUS leg's rod, of fixed length, from the Hooke centre to the ball joint.

    Attributes
    ----------
    mass : float
        kg.
    com : float or None
        Centre of mass from the Hooke centre along the rod (m); None: half
        the rod's length.
    inertia_transverse : float or None
        About the centre of mass, across the rod (kg m^2); None: a slender rod's.
    inertia_axial : float
        About the rod's axis (kg m^2).
    """

    mass: float
    com: float | None
    inertia_transverse: float | None
    inertia_axial: float


@dataclass(frozen=True)
class Crank:
    """A RUS leg's crank, a rigid body turning with its motor (rotor and
    gearbox inertia about the axis included).

    Attributes
    ----------
    mass : float
        kg.
    com : Vector or None
        Centre of mass, base frame at home (m); None: the leg's `base`, on
        the motor axis.
    inertia : Matrix
        About the centre of mass, base axes at home (kg m^2).
    """

    mass: float
    com: Vector | None
    inertia: Matrix


@dataclass(frozen=True)
class Friction:
    """An actuator's friction (a leg's ``friction`` inline table): the
    actuator force is the bodies' plus ``viscous λ̇ + coulomb sign(λ̇)``.

    Attributes
    ----------
    viscous : float
        ``Fv`` (N s/m).
    coulomb : float
        ``Fc`` (N).
    velocity_scale : float
        ``v_s`` (m/s): forward dynamics and simulation take ``sign(λ̇)`` as
        ``tanh(λ̇ / v_s)``.
    """

    viscous: float = 0.0
    coulomb: float = 0.0
    velocity_scale: float = 1e-3


@dataclass(frozen=True)
class Leg:
    """One actuated leg (a ``[[leg]]`` entry).

    Attributes
    ----------
    name : str
        The leg's name (columns ``stroke_NAME``, ``force_NAME``...).
    kind : {"UPS", "PUS", "RUS"}
        UPS: Hooke joint at `base`, actuated prismatic joint, ball joint.
        PUS: actuated slider along `axis`, Hooke joint, rod, ball joint.
        RUS: motor about `axis` turning a crank, Hooke joint at its tip,
        rod, ball joint.
    base : Vector
        The Hooke joint's centre (PUS: at zero stroke; RUS: a point on the
        motor axis), base frame (m).
    platform : Vector
        The ball joint's centre from ``G``, platform axes (m).
    hooke_axis : Vector
        The Hooke joint's first axis at home, fixed in the base (UPS), the
        slider (PUS) or the crank (RUS).
    ball_axis : Vector
        Platform axes; for the ball joint's angle only.
    closed_length : float or None
        UPS: the leg's length at zero stroke (m); None: its length at home.
        None for a PUS leg.
    cylinder, piston : Tube or None
        UPS: its two bodies; None for a PUS leg.
    axis : Vector or None
        PUS: the slider's direction; RUS: the motor axis (the crank angle
        turns about it); fixed in the base. None for a UPS leg.
    rod_length : float or None
        PUS: the rod's length (m); None: the distance from `base` to the
        ball joint at home (the stroke is zero there), and for a UPS leg.
    slider : Slider or None
        PUS: its slider; None for a UPS leg.
    rod : Rod or None
        PUS, RUS: its rod; None for a UPS leg.
    crank_tip : Vector or None
        RUS: the Hooke centre at home, at the crank's tip (m); None for the
        other kinds.
    crank : Crank or None
        RUS: its crank; None for the other kinds.
    friction : Friction
        Its actuator's friction; none by default.
    actuator : LegActuator
        Its hydraulic cylinder and valve where they differ from the
        config's ``[actuator]`` table (docs/actuators.md).
    drive : LegDrive
        Its electric motor and gearbox or screw where they differ from the
        config's ``[drive]`` table (docs/actuators.md).
    """

    name: str
    kind: str
    base: Vector
    platform: Vector
    hooke_axis: Vector
    ball_axis: Vector
    closed_length: float | None
    cylinder: Tube | None
    piston: Tube | None
    axis: Vector | None
    rod_length: float | None
    slider: Slider | None
    rod: Rod | None
    crank_tip: Vector | None = None
    crank: Crank | None = None
    friction: Friction = Friction()
    actuator: LegActuator = LegActuator()
    drive: LegDrive = LegDrive()


@dataclass(frozen=True)
class Mechanism:
    """A member of the family: gravity, the platform, the chain and the legs.

    Attributes
    ----------
    gravity : float
        m/s^2, along ``-z``.
    platform : Platform
    chain : tuple of ChainJoint
        From the base to the platform, 1 to 6; their coordinates are ``q``.
    legs : tuple of Leg
        1 to 6, in the config's order (the model requires as many as chain joints).
    """

    gravity: float
    platform: Platform
    chain: tuple[ChainJoint, ...]
    legs: tuple[Leg, ...]

    @property
    def coordinates(self) -> tuple[str, ...]:
        """The names of the coordinates ``q``, in the chain's order."""
        return tuple(joint.name for joint in self.chain)

    @property
    def leg_names(self) -> tuple[str, ...]:
        """The legs' names, in order."""
        return tuple(leg.name for leg in self.legs)
