"""The robot: parameters in, named arrays of the inverse model out.

>>> import paradyn
>>> robot = paradyn.Robot(platform_mass=8.0)
>>> motion = paradyn.cosine_motion(np.linspace(0, 3, 301), home_height=robot.home_height)
>>> res = robot.run(motion)
>>> res.force.shape
(301, 3)
"""

from __future__ import annotations

import os
from collections.abc import Mapping

import numpy as np

from . import _core
from .arrays import check_finite, real_array, real_number, thread_count
from .errors import ConfigError, MotionError, from_status
from .inertial import InertialParameters, mechanism_with, parameters_of
from .mechanism import Mechanism
from .motion import Motion
from .schema import PAPER_ROBOT

_PARAMETERS = {key.flat: key for key in PAPER_ROBOT}


def _output_descriptions(reactions):
    """The outputs of the core's table (``_core.output_table()``), without or
    with only the reactions: name -> (shape after the sample axis, unit, meaning)."""
    table = {}
    for name, (axes, unit, meaning, needs, robots) in _core.output_table().items():
        if (needs == "reactions") != reactions:
            continue
        shape = "(" + ", ".join(axes) + ("," if len(axes) == 1 else "") + ")"
        notes = [f"{robots} only"] if robots else []
        if needs == "regressor":
            notes.append("computed only when asked for by name")
        table[name] = (shape, unit, meaning + "".join(f" ({note})" for note in notes))
    return table


OUTPUTS: dict[str, tuple[str, str, str]] = _output_descriptions(reactions=False)
"""What each named output holds: shape after the sample axis, unit, meaning.
An axis "leg" is the robot's legs in order (n), "coordinate" its coordinates
(k), "parameter" its inertial parameters (p, :attr:`Robot.inertial_parameters`);
"3" is xyz, or a leg's three joints."""

REACTIONS: dict[str, tuple[str, str, str]] = _output_descriptions(reactions=True)
"""The joint reactions, with ``method="newton_euler"`` only; each is what the
first-named body applies to the second, in base axes, moments about the point
named."""

METHODS = _core.METHODS


ACTUATOR_UNITS = {
    "prismatic": {"stroke": "m", "stroke_rate": "m/s", "stroke_accel": "m/s²", "force": "N"},
    "revolute": {"stroke": "rad", "stroke_rate": "rad/s", "stroke_accel": "rad/s²", "force": "N m"},
}
"""The units of an actuator's outputs by the joint it drives: a slide's
stroke (m) and force (N), a motor's crank angle (rad) and torque (N m)."""


def actuator_unit(actuator_joints, key):
    """The unit of output `key` (``"stroke"``, ``"force"``...) over actuators
    driving `actuator_joints` (:attr:`Robot.actuator_joints`): ``"N"``, or
    ``"N or N m"`` when they differ."""
    return " or ".join(dict.fromkeys(ACTUATOR_UNITS[joint][key] for joint in actuator_joints))


class Results(Mapping):
    """Named arrays of one evaluation, by key (``res["force"]``) or attribute
    (``res.force``). Batch results have a leading sample axis of length N;
    see :data:`OUTPUTS` for each array's shape, unit and meaning. ``t`` (s)
    and the motion ``q, qd, qdd`` that produced them are included."""

    def __init__(self, arrays: dict[str, np.ndarray], *, coordinates=("z", "alpha1", "alpha2"), legs=("A", "B", "C"),
                 limit_report=None, actuator_joints=None):
        self._arrays = arrays
        self.coordinates = tuple(coordinates)
        """The names of the coordinates, in the order of every axis "coordinate"."""
        self.legs = tuple(legs)
        """The legs' names, in the order of every axis "leg"."""
        self.actuator_joints = ("prismatic",) * len(self.legs) if actuator_joints is None else actuator_joints
        """The joint each actuator drives, in leg order: their units (:data:`ACTUATOR_UNITS`)."""
        self.limit_report = limit_report
        """With ``limits=``: the core's report of the samples past each limit."""

    def __getitem__(self, key):
        return self._arrays[key]

    def __iter__(self):
        return iter(self._arrays)

    def __len__(self):
        return len(self._arrays)

    def __getattr__(self, name):
        try:
            return self._arrays[name]
        except KeyError:
            raise AttributeError(name) from None

    def __repr__(self):
        return f"Results({', '.join(self._arrays)})"


def _samples(name: str, value, k: int) -> np.ndarray:
    array = real_array(name, value)
    if array.ndim != 2 or array.shape[1] != k:
        raise MotionError(f"{name}: expected shape (N, {k}), got {array.shape}")
    return array


class Robot:
    """A parallel robot of the family: the paper's, or any member built from
    its mechanism (:meth:`from_mechanism`, :meth:`from_config`).

    ``Robot(**parameters)`` is the 3-DOF robot of Zhang & Staicu.

    Parameters
    ----------
    singularity_condition : float, optional
        The singularity measure above which a pose is singular
        (``limits.singularity_condition``, default 1e8; docs/method.md).
    **parameters
        Any of the flat names of :data:`paradyn.schema.ROBOT_KEYS`
        (``platform_edge``, ``cylinder_mass``, ``platform_inertia``...), in SI
        units; the rest take the paper's values and docs/mechanism.md's
        defaults, derived from the values given (``cylinder_com =
        cylinder_length / 2``...).

    Raises
    ------
    ConfigError
        For an unknown name or an invalid value, naming its config key.
    """

    config_reader = None
    """``config_reader(path) -> Config``: how :meth:`from_config` reads a file
    (None: the paper's example). Reading files is the I/O layer's, which
    builds on the model, not the reverse: :mod:`paradyn.io.config` installs
    its :func:`~paradyn.io.config.load_config` here."""

    def __init__(self, *, singularity_condition=None, **parameters):
        core = _core.Parameters()
        for name, value in parameters.items():
            if name not in _PARAMETERS:
                raise ConfigError(f"{name}: unknown robot parameter")
            key = _PARAMETERS[name]
            setattr(core, name, None if value is None else _parameter_value(key, value))
        if singularity_condition is not None:
            core.singularity_condition = real_number("limits.singularity_condition", singularity_condition, ConfigError)
        self._build(core)

    def _build(self, description):
        try:
            self._model = _core.Model(description)
        except ValueError as error:
            raise ConfigError(str(error)) from None
        model = self._model
        self._coordinates = tuple(model.coordinate_names)
        self._legs = tuple(model.leg_names)
        legs = [model.leg(i) for i in range(len(self._legs))]
        self._actuator_joints = tuple(leg.bodies[leg.actuated][1] for leg in legs)  # (body, joint type, joint)
        self._home = np.array(model.home)
        self._home.setflags(write=False)
        self._single = None  # evaluate_one's workspace, made on its first call

    @classmethod
    def from_mechanism(cls, mechanism: Mechanism, *, singularity_condition=None) -> Robot:
        """A member of the family.

        Parameters
        ----------
        mechanism : paradyn.Mechanism
            Its chain, legs and platform, as a config describes them
            (:mod:`paradyn.mechanism`); the model resolves the defaults.
        singularity_condition : float, optional
            As for :class:`Robot`.

        Raises
        ------
        ConfigError
            One line naming the key, e.g. ``leg.C.axis must be a non-zero vector``.
        """
        robot = cls.__new__(cls)
        core = _core_mechanism(mechanism)
        if singularity_condition is not None:
            core.singularity_condition = real_number("limits.singularity_condition", singularity_condition, ConfigError)
        robot._build(core)
        return robot

    @classmethod
    def from_description(cls, description: _core.Mechanism) -> Robot:
        """A member from the core's description of it (:attr:`model`'s
        ``mechanism``, edited: what calibration and identification change).

        Raises
        ------
        ConfigError
            One line naming the key the model refuses.
        """
        robot = cls.__new__(cls)
        robot._build(description)
        return robot

    @classmethod
    def from_config(cls, config=None) -> Robot:
        """The robot of a config: the paper's (its keys) or a member of the
        family (``[[chain]]`` and ``[[leg]]``).

        Parameters
        ----------
        config : str, os.PathLike, paradyn.Config or None
            A TOML file, a config already read (:func:`paradyn.load_config`),
            or None: the paper's example.

        Raises
        ------
        ConfigError
            Starting with the file's path: a bad file or a value the model refuses.
        """
        if config is None or isinstance(config, (str, os.PathLike)):
            config = cls.config_reader(config)
        condition = config.limits.singularity_condition
        try:
            if config.mechanism is not None:
                return cls.from_mechanism(config.mechanism, singularity_condition=condition)
            return cls(**config.robot, singularity_condition=condition)
        except ConfigError as error:
            raise ConfigError(f"{config.label}: {error}") from None

    @property
    def model(self) -> _core.Model:
        """The validated C++ model."""
        return self._model

    @property
    def is_paper(self) -> bool:
        """Whether this is the paper's robot, built from its own parameters."""
        return self._model.paper is not None

    @property
    def coordinates(self) -> tuple[str, ...]:
        """The names of the coordinates ``q``, in order: for the paper's
        robot ``("z", "alpha1", "alpha2")``, the height of G (m) and the
        passive leg's Hooke joint angles (rad)."""
        return self._coordinates

    @property
    def joint_types(self) -> tuple[str, ...]:
        """Each coordinate's joint, "revolute" (rad) or "prismatic" (m)."""
        return tuple(self._model.joint_types)

    @property
    def legs(self) -> tuple[str, ...]:
        """The legs' names, in the order of every axis "leg" of the outputs."""
        return self._legs

    @property
    def leg_kinds(self) -> tuple[str, ...]:
        """Each leg's kind, "UPS", "PUS" or "RUS"."""
        return tuple(self._model.leg_kinds)

    @property
    def actuator_joints(self) -> tuple[str, ...]:
        """The joint each actuator drives, "prismatic" (a UPS piston, a PUS
        slider: m, N) or "revolute" (a RUS crank: rad, N m); their units
        are :data:`ACTUATOR_UNITS`'s."""
        return self._actuator_joints

    @property
    def has_friction(self) -> bool:
        """Whether some actuator has friction (a leg's ``friction`` table, the paper's ``[friction]``)."""
        return bool(self._model.has_friction)

    @property
    def inertial_parameters(self) -> InertialParameters:
        """``pi`` of ``force = Y @ pi`` (:meth:`regressor`): each parameter's
        name and this robot's value, the platform's and the chain's massive
        bodies' mass properties, the legs' bodies' and their actuators'
        friction (:mod:`paradyn.inertial`, docs/identification.md)."""
        return parameters_of(self._model)

    def with_inertial_parameters(self, values) -> Robot:
        """This robot with the mass properties and friction ``pi = values``
        (shape (p,), in :attr:`inertial_parameters`' order); the paper's
        robot becomes the family member it is.

        Raises
        ------
        ConfigError
            For a wrong shape, a value that is not finite, or one the model
            refuses (a negative mass, an inertia no body has), naming it.
        """
        return type(self).from_description(mechanism_with(self._model, values))

    def regressor(self, q, qd, qdd, *, threads=None, check=True) -> np.ndarray:
        """``Y`` of N samples, shape (N, n, p): ``force = Y @ pi`` with ``pi``
        :attr:`inertial_parameters`' values, the forces linear in them
        (Gautier and Khalil), from the virtual powers (eq. 16, 20).

        Raises
        ------
        MotionError, PoseError, SingularityError
            As :meth:`evaluate`.
        """
        return self.evaluate(q, qd, qdd, threads=threads, outputs=("regressor",), check=check)["regressor"]

    @property
    def home(self) -> np.ndarray:
        """The coordinates at the home pose, shape (k,); the paper's
        ``(l1 + l6, 0, 0)`` (m, rad, rad)."""
        return self._home

    @property
    def home_height(self) -> float:
        """The height of G at the home pose (m); the paper's l1 + l6."""
        return float(self._model.platform_origin[2])

    @property
    def base_radius(self) -> float:
        """The paper's l0 (m), given or derived from beta."""
        if not self.is_paper:
            raise AttributeError("base_radius: the paper's robot's l0; this member has none")
        return self._model.paper.base_radius

    def evaluate(self, q, qd, qdd, t=None, *, method="virtual_powers", threads=None, outputs=None, check=True,
                 limits=None) -> Results:
        """Inverse kinematics and dynamics of N samples.

        Parameters
        ----------
        q, qd, qdd : array_like, shape (N, k)
            The coordinates (:attr:`coordinates`, m or rad) and their first
            and second time derivatives.
        t : array_like, shape (N,), optional
            Sample times (s), used to name a failing sample; default ``0..N-1``.
        method : {"virtual_powers", "newton_euler"}
            ``"newton_euler"`` also solves every body's Newton-Euler equations
            for the joint reactions (see :data:`REACTIONS`) and their
            actuator forces, ``newton_euler_force``. ``force`` is always the
            virtual powers' of eq. (19)-(21).
        threads : int, optional
            Threads to split the samples over; default all cores. The results
            do not depend on it.
        outputs : sequence of str, optional
            Only these outputs (names of :data:`OUTPUTS`, or of
            :data:`REACTIONS` with Newton-Euler); default all. Fewer outputs
            are faster: a design study asking for ``("force", "power")``
            skips filling the rest.
        check : bool, optional
            True (the default): a singular sample, whose singularity measure
            passes ``singularity_condition``, is an error. False: it is
            evaluated too, its numbers possibly huge or not finite, its
            measure in ``jacobian_cond`` and ``leg_cond``.
        limits : paradyn.Limits, optional
            Joint limits to check at every sample: adds ``limit_violated``
            (0 or 1 per sample); the first and worst samples of each are in
            the result's ``limit_report``.

        Returns
        -------
        Results
            Named arrays with a leading axis of length N (see :data:`OUTPUTS`,
            and :data:`REACTIONS` with Newton-Euler).

        Raises
        ------
        MotionError
            When an array is not real numbers (booleans, complex numbers and
            strings are refused), has the wrong shape, or `t` is not finite.
        SingularityError
            At a singular sample (with `check`), naming its time, the leg if
            one is at fault, and the measure.
        PoseError
            When a sample is a pose the legs cannot take (a degenerate leg, a
            rod out of reach), holds a NaN or an infinity, or overflows to a
            non-finite output, naming its time and leg.
        """
        k = len(self._coordinates)
        q, qd, qdd = _samples("q", q, k), _samples("qd", qd, k), _samples("qdd", qdd, k)
        if not (len(q) == len(qd) == len(qdd)):
            raise MotionError(f"q, qd, qdd: different numbers of samples ({len(q)}, {len(qd)}, {len(qdd)})")
        if t is None:
            t = np.arange(len(q), dtype=np.float64)
        else:
            t = real_array("t", t)
            if t.shape != (len(q),):
                raise MotionError(f"t: expected shape ({len(q)},), got {t.shape}")
            check_finite("t", t)
        return self._evaluate(q, qd, qdd, t, method, threads, outputs, check, limits)

    def _evaluate(self, q, qd, qdd, t, method, threads, outputs, check, limits):
        """:meth:`evaluate` of arrays already checked: float64, (N, k) and (N,), `t` finite."""
        if method not in METHODS:
            raise ValueError(f"method: expected one of {', '.join(METHODS)}, got {method!r}")
        threads = thread_count(threads)
        if outputs is not None:  # the core refuses unknown names
            outputs = [outputs] if isinstance(outputs, str) else list(outputs)
        core_limits = None if limits is None else limits.core()
        arrays, failure, report = _core.evaluate_batch(self._model, q, qd, qdd, method, threads, outputs,
                                                       bool(check), core_limits)
        if failure is not None:
            index, leg, status, reason, measure = failure
            raise self._failure(f"t = {t[index]:.6g} s (sample {index})", leg, status, reason, measure)
        return Results({"t": t, "q": q, "qd": qd, "qdd": qdd, **arrays}, coordinates=self._coordinates,
                       legs=self._legs, limit_report=report, actuator_joints=self._actuator_joints)

    def evaluate_one(self, q, qd, qdd, *, method="virtual_powers", check=True) -> Results:
        """One sample: ``q, qd, qdd`` of shape (k,); arrays without a sample axis.

        The same keys and values as a row of :meth:`evaluate`; each array is
        made when first read, so that a call costs a few microseconds.
        """
        if method not in METHODS:
            raise ValueError(f"method: expected one of {', '.join(METHODS)}, got {method!r}")
        newton, k = method == "newton_euler", len(self._coordinates)
        if self._single is None:
            self._single = _core.SampleEvaluator(self._model)
        try:  # float64 arrays of shape (k,) go to the core as they are
            sample, failure = self._single.evaluate(q, qd, qdd, newton, bool(check))
        except (TypeError, ValueError):  # anything else: convert it, or name the culprit
            vectors = (_samples(name, np.reshape(real_array(name, value), (1, -1)), k)[0]
                       for name, value in (("q", q), ("qd", qd), ("qdd", qdd)))
            sample, failure = self._single.evaluate(*vectors, newton, bool(check))
        if failure is not None:
            leg, status, reason, measure = failure
            raise self._failure("t = 0 s (sample 0)", leg, status, reason, measure)
        return Results(sample, coordinates=self._coordinates, legs=self._legs, actuator_joints=self._actuator_joints)

    def mass_matrix(self, q, *, threads=None) -> np.ndarray:
        """The mass matrix ``M(q)`` of N poses, shape (N, k, k): symmetric,
        positive definite; ``qd^T M qd / 2`` is the kinetic energy, and
        ``J^T f = M qdd + h`` (docs/control.md).

        Raises
        ------
        MotionError, PoseError, SingularityError
            As :meth:`evaluate`, for the poses.
        """
        q = _samples("q", q, len(self._coordinates))
        return self._dynamics(q, np.zeros_like(q), None, threads)["mass_matrix"]

    def bias_force(self, q, qd, *, threads=None) -> np.ndarray:
        """``h(q, qd)`` of N samples, shape (N, k): the Coriolis, centrifugal
        and gravity terms, the generalised forces at ``qdd = 0``."""
        k = len(self._coordinates)
        return self._dynamics(_samples("q", q, k), _samples("qd", qd, k), None, threads)["bias_force"]

    def forward_dynamics(self, q, qd, force, *, threads=None) -> np.ndarray:
        """``qdd = M^-1 (J^T f - h)`` of N samples under the actuator forces
        `force` (N, n), shape (N, k): what the robot does under them."""
        k, n = len(self._coordinates), len(self._legs)
        return self._dynamics(_samples("q", q, k), _samples("qd", qd, k), _samples("force", force, n),
                              threads)["qdd"]

    def _dynamics(self, q, qd, force, threads):
        if len(qd) != len(q) or (force is not None and len(force) != len(q)):
            raise MotionError("q, qd, force: different numbers of samples")
        out = _core.dynamics_batch(self._model, q, qd, force, thread_count(threads))
        failed = np.flatnonzero(out["status"] != 0)
        if failed.size:
            s = int(failed[0])
            status = int(out["status"][s])
            reason = _core.describe_status(status)
            if status in _core.SINGULAR_STATUSES and force is None:
                pass  # M and h are defined at a singular pose; the forces are not
            else:
                raise from_status(status, f"sample {s}: {reason}")
        return out

    def simulate(self, t, force=None, *, q0=None, qd0=None, integrator="rk4", sensor=None, limits=None,
                 on_stop="raise", threads=None):
        """What the robot does in time under given forces or a controller.

        Parameters
        ----------
        t : array_like, shape (N,)
            The times of the states returned (s), increasing; equally spaced
            for ``"rk4"``, whose step they set.
        force : None, array_like (N, n), callable, or a controller
            None: no force (the robot falls); an array: each leg's force at
            each time (linear between the times); a callable ``force(t, q, qd) -> (n,)``;
            or :class:`paradyn.control.ComputedTorque` or
            :class:`paradyn.control.StrokePD`, run in the core at the step.
        q0, qd0 : array_like, shape (k,), optional
            The initial state; default the controller's reference at ``t[0]``,
            or home at rest.
        integrator : {"rk4", "adaptive"}
            See :mod:`paradyn.simulation`.
        sensor : paradyn.control.Sensor, optional
            Noise and delay of what a controller sees.
        limits : paradyn.Limits, optional
            Joint limits: the run stops at the first sample past one.
        on_stop : {"raise", "return"}
            At a singular pose or a limit: raise, or return the run up to it
            (``Simulation.stopped`` says why).

        Returns
        -------
        paradyn.simulation.Simulation

        Raises
        ------
        SingularityError, PoseError, LimitError
            With ``on_stop="raise"``, naming the time the run stopped at.
        MotionError
            For arrays of the wrong shape or type.
        """
        from .simulation import simulate  # a layer above the model: imported when called

        return simulate(self, t, force, q0=q0, qd0=qd0, integrator=integrator, sensor=sensor, limits=limits,
                        on_stop=on_stop, threads=threads)

    def _failure(self, where, leg, status, reason, measure):
        """The error of a failing sample, by its status; a singular one names its measure."""
        where += f", leg {leg}" if leg else ""
        if measure is not None:
            reason += (f": singularity measure {measure:.3g} above "
                       f"limits.singularity_condition {self._model.singularity_condition:.3g}")
        return from_status(status, f"{where}: {reason}")

    def run(self, motion: Motion, *, method="virtual_powers", threads=None, outputs=None, check=True,
            limits=None) -> Results:
        """Evaluate a :class:`Motion` (``t``, ``q``, ``qd``, ``qdd``) of this
        robot's coordinates; see :meth:`evaluate`."""
        if motion.names != self.coordinates:
            raise MotionError(f"motion: its coordinates ({', '.join(motion.names)}) are not the robot's "
                              f"({', '.join(self.coordinates)})")
        return self._evaluate(motion.q, motion.qd, motion.qdd, motion.t, method, threads, outputs, check, limits)



def _core_mechanism(mechanism: Mechanism):
    """The C++ description of a member (defaults left to the model)."""
    def set_fields(target, source, names):
        for name in names:
            value = getattr(source, name, None)
            if value is not None:
                setattr(target, name, np.asarray(value, dtype=np.float64) if isinstance(value, tuple) else value)

    core = _core.Mechanism()
    core.gravity = mechanism.gravity
    platform = _core.PlatformParameters()
    set_fields(platform, mechanism.platform, ("origin", "mass", "com", "inertia"))
    core.platform = platform
    chain = []
    for joint in mechanism.chain:
        entry = _core.ChainJointParameters()
        set_fields(entry, joint, ("name", "joint", "axis", "point", "home", "mass", "com", "inertia"))
        chain.append(entry)
    core.chain = chain
    legs = []
    for leg in mechanism.legs:
        entry = _core.LegParameters()
        set_fields(entry, leg, ("name", "kind", "base", "platform", "hooke_axis", "ball_axis", "closed_length",
                                "axis", "rod_length", "crank_tip"))
        for body in ("cylinder", "piston", "rod"):
            given = getattr(leg, body)
            if given is not None:
                part = _core.AxialBodyParameters()
                set_fields(part, given, ("mass", "com", "inertia_transverse", "inertia_axial", "length"))
                setattr(entry, body, part)
        if leg.slider is not None:
            entry.slider_mass = leg.slider.mass
        if leg.crank is not None:
            crank = _core.RigidBodyParameters()
            set_fields(crank, leg.crank, ("mass", "com", "inertia"))
            entry.crank = crank
        friction = _core.FrictionParameters()
        set_fields(friction, leg.friction, ("viscous", "coulomb", "velocity_scale"))
        entry.friction = friction
        legs.append(entry)
    core.legs = legs
    return core


def _parameter_value(key, value):
    """`value` of the robot parameter `key` (a schema Key) as a finite float, or
    a finite float64 array of shape (3,) or (3, 3); ConfigError naming the key."""
    if key.kind == "number":
        return real_number(key.path, value, ConfigError)
    shape = {"vector": (3,), "matrix": (3, 3)}[key.kind]
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ConfigError(f"{key.path}: {error}") from None
    if array.shape != shape:
        raise ConfigError(f"{key.path}: expected shape {shape}, got {array.shape}")
    check_finite(key.path, array, ConfigError)
    return array
