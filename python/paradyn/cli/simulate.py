"""``paradyn simulate``: what the robot does under its controllers, in time."""

import math
import sys

import numpy as np

from .. import control
from ..errors import LimitError, PoseError
from ..io.simulation_csv import write_simulation_csv
from ..robot import Robot, actuator_unit
from ..viz.simulation_plots import RUN_LABELS, error_unit, save_simulation_plots
from .common import (DEFAULT_OUT, EPILOG, FORMATTER, add_config_argument, load, make_folder, non_negative_number,
                     output_folder, positive_integer, positive_number, say, written)

RUNS = ("computed_torque", "stroke_pd", "open_loop", "unforced")
"""The runs ``--controller`` chooses from."""

_DESCRIPTION = """\
Simulate the robot of CONFIG (default: the paper's example) following its
trajectory: the equations of motion in the coordinates q,
M(q) q'' + h(q, q') = J(q)^T f, integrated by RK4 at --rate, under each
controller asked (--controller, repeatable; default computed_torque and
stroke_pd), started on the trajectory:

  computed_torque  f = J^-T (M (q''_ref + Kd e' + Kp e) + h): the inverse
                   dynamics of eq. (20)-(21) as feed-forward and exact
                   linearisation, Kp = w^2, Kd = 2 zeta w (docs/control.md)
  stroke_pd        each leg alone, a PD on its stroke, its gains from the
                   leg's effective mass at home: the plain joint-space PD
  open_loop        the inverse dynamics' forces of the trajectory and no
                   feedback (the paper's robot is unstable so: it drifts)
  unforced         no force: the robot falls; reports the energy drift, the
                   integrator's error (zero for an exact one)

The controllers run in the core at --rate, on the robot's model or, with
--payload, on one whose platform mass and inertia are that factor times
the plant's; they see the state --delay old, with Gaussian noise of the
given standard deviations.

Files written into DIR (created if needed; SI units):
  simulation.csv       t, the reference Q_ref of each coordinate Q, then for
                       each run RUN: RUN_Q and RUN_force_LEG (empty after a
                       run that stopped)
  tracking.png         each run's error q - q_ref, one panel per coordinate
  simulation_force.png each run's forces and the inverse dynamics' ones
and a table is printed: each run's largest and RMS tracking error per
coordinate (mm or deg) and peak |force|.

A run stops at a pose the legs cannot take, a singular pose, or a joint limit
of CONFIG's [limits]: an error (exit code 2, nothing written), or with
--on-stop warn a warning, its columns then ending there.
"""


def add_command(commands):
    """Add ``simulate`` to the sub-commands of ``paradyn``."""
    simulate = commands.add_parser("simulate", help="simulate the robot under its controllers; "
                                   "write simulation.csv and tracking plots",
                                   description=_DESCRIPTION, epilog=EPILOG, formatter_class=FORMATTER)
    add_config_argument(simulate)
    simulate.add_argument("--out", metavar="DIR", default=DEFAULT_OUT, help=f"output folder (default: {DEFAULT_OUT})")
    simulate.add_argument("--controller", action="append", choices=RUNS, metavar="RUN",
                          help=f"a run: {', '.join(RUNS)} (repeatable; default computed_torque and stroke_pd)")
    simulate.add_argument("--rate", type=positive_number, default=1000.0, metavar="HZ",
                          help="the integrator's and the controllers' rate (default 1000 Hz)")
    simulate.add_argument("--bandwidth", type=positive_number, default=60.0, metavar="RAD_S",
                          help="w, the closed loop's natural frequency (default 60 rad/s)")
    simulate.add_argument("--damping", type=positive_number, default=1.0, metavar="ZETA",
                          help="zeta, the closed loop's damping ratio (default 1)")
    simulate.add_argument("--payload", type=positive_number, default=1.0, metavar="FACTOR",
                          help="the controllers' model: platform mass and inertia times FACTOR (default 1)")
    simulate.add_argument("--position-noise", type=non_negative_number, default=0.0, metavar="M",
                          help="sensor noise of each prismatic coordinate (standard deviation, m)")
    simulate.add_argument("--angle-noise", type=non_negative_number, default=0.0, metavar="RAD",
                          help="sensor noise of each revolute coordinate (standard deviation, rad)")
    simulate.add_argument("--delay", type=non_negative_number, default=0.0, metavar="S",
                          help="sensor delay (s, whole steps)")
    simulate.add_argument("--seed", type=positive_integer, default=1, help="of the noise (default 1)")
    simulate.add_argument("--on-stop", choices=("error", "warn"), default="error",
                          help="when a run stops early: fail (the default) or warn and keep it")
    simulate.set_defaults(command=run_simulate)


def run_simulate(args):
    """``paradyn simulate``: every run, then the files, then the table."""
    setup = load(args.config)
    robot = setup.robot
    runs = tuple(dict.fromkeys(args.controller or ("computed_torque", "stroke_pd")))
    model = Robot.from_config(control.with_payload(setup.config, args.payload)) if args.payload != 1.0 else robot
    sensor = control.Sensor(position_noise=args.position_noise, angle_noise=args.angle_noise, delay=args.delay,
                            seed=args.seed)
    gains = dict(bandwidth=args.bandwidth, damping=args.damping, model=model)
    source = setup.motion_source()
    span = source.whole().t[[0, -1]]
    steps = max(1, round((span[1] - span[0]) * args.rate))
    t = np.linspace(span[0], span[1], steps + 1)
    what = f"{setup.what}, {source.description}"
    try:
        reference = source.at(t)
        feed_forward = model.run(reference, outputs=("force",)).force
        simulations = {run: _simulate(robot, run, t, reference, feed_forward, gains, sensor, setup.config.limits)
                       for run in runs}
    except (PoseError, LimitError) as error:
        raise type(error)(f"{what}: {error}") from None
    for run, sim in simulations.items():
        if sim.stopped:
            if args.on_stop == "error":
                raise PoseError(f"{what}: {run}: simulation stopped: {sim.stopped} (--on-stop warn keeps it)")
            print(f"paradyn: warning: {run}: simulation stopped: {sim.stopped}", file=sys.stderr)

    out = output_folder(args.out)
    make_folder(out, "--out")
    title = f"paradyn simulate: {what}"
    files = written(lambda: [_write_csv(out, reference, simulations)]
                    + save_simulation_plots(reference, feed_forward, simulations, robot.joint_types, out, title=title))
    dt = (t[-1] - t[0]) / steps
    print(f"{title}: {steps} RK4 steps of {dt * 1e3:.4g} ms; bandwidth {args.bandwidth:g} rad/s, damping "
          f"{args.damping:g}" + (f"; the controllers' payload x{args.payload:g}" if args.payload != 1.0 else ""))
    print()
    print(_table(reference, simulations, robot))
    if "unforced" in simulations:
        sim = simulations["unforced"]
        say(f"unforced run: energy drift {sim.energy_drift:.3g} J over {sim.t[-1] - sim.t[0]:g} s "
            f"(kinetic energy up to {sim.kinetic_energy.max():.3g} J)")
    print()
    print(f"wrote {', '.join(str(path) for path in files)}")


def _simulate(robot, run, t, reference, feed_forward, gains, sensor, limits):
    if run == "computed_torque":
        force, run_sensor = control.ComputedTorque(reference, **gains), sensor
    elif run == "stroke_pd":
        force, run_sensor = control.StrokePD(reference, **gains), sensor
    else:
        force, run_sensor = (feed_forward if run == "open_loop" else None), None
    return robot.simulate(t, force, q0=reference.q[0], qd0=reference.qd[0], sensor=run_sensor, limits=limits,
                          on_stop="return")


def _write_csv(out, reference, simulations):
    path = out / "simulation.csv"
    write_simulation_csv(path, reference, simulations)
    return path


def _table(reference, simulations, robot):
    """Each run's largest and RMS error per coordinate, and peak |force|: a
    row per quantity, a column per run (as wide for six coordinates as for three)."""
    units = [error_unit(kind) for kind in robot.joint_types]
    scale = np.array([s for s, _ in units])
    columns = {}
    for run, sim in simulations.items():
        error = sim.q - reference.q[:len(sim.t)]
        columns[RUN_LABELS[run]] = (np.abs(error).max(axis=0) * scale, np.sqrt((error**2).mean(axis=0)) * scale,
                                    np.abs(sim.force).max())
    rows = [["tracking error", *columns]]
    for statistic, which in (("max |e_{}|", 0), ("rms e_{}", 1)):
        for j, (name, (_, unit)) in enumerate(zip(robot.coordinates, units)):
            rows.append([f"{statistic.format(name)} ({unit})", *(_g(values[which][j]) for values in columns.values())])
    rows.append([f"peak |force| ({actuator_unit(robot.actuator_joints, 'force')})",
                 *(f"{values[2]:.2f}" for values in columns.values())])
    widths = [max(len(row[c]) for row in rows) for c in range(len(rows[0]))]
    return "\n".join("  ".join(cell.rjust(w) if c else cell.ljust(w) for c, (cell, w) in enumerate(zip(row, widths)))
                     .rstrip() for row in rows)


def _g(value):
    return f"{value:.3g}" if math.isfinite(value) else "inf"
