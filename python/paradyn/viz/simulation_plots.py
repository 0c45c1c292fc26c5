"""Plots of simulated runs: how far each controller strays from the
reference, and the forces it asks of the actuators.

``tracking.png``: one panel per coordinate, the error ``q - q_ref`` of each
run (mm for a prismatic coordinate, degrees for a revolute one);
``simulation_force.png``: one panel per leg, each run's force with the
reference's inverse-dynamics force (the feed-forward) dashed.
"""

import math

import numpy as np

from .figures import new_figure, png_bytes, write_pngs

RUN_COLOURS = {"computed_torque": "#0072B2", "stroke_pd": "#D55E00", "open_loop": "#009E73",
               "unforced": "#CC79A7"}
"""Colour of each kind of run in every figure (Okabe-Ito)."""

RUN_LABELS = {"computed_torque": "computed torque", "stroke_pd": "stroke PD", "open_loop": "open loop",
              "unforced": "unforced"}
"""How the figures and summaries name each kind of run."""


def error_unit(joint_type):
    """(scale from SI, unit) of a coordinate's error: mm or degrees."""
    return (1e3, "mm") if joint_type == "prismatic" else (180.0 / math.pi, "deg")


def save_simulation_plots(reference, feed_forward, simulations, joint_types, out_dir, *, title=None):
    """Write ``tracking.png`` and ``simulation_force.png``.

    Parameters
    ----------
    reference : Motion
        At the simulation's times.
    feed_forward : ndarray, shape (N, n)
        The inverse dynamics' forces along the reference.
    simulations : dict of str to Simulation
        Each run by its kind (:data:`RUN_COLOURS`).
    joint_types : sequence of str
        Each coordinate's joint, ``"prismatic"`` or ``"revolute"``.
    out_dir : str or os.PathLike
        An existing folder.
    title : str, optional
        What was run, at the top of each figure.

    Returns
    -------
    list of pathlib.Path
    """
    names = reference.names
    legs = next(iter(simulations.values())).legs
    tracking = new_figure(7.5, 1.9 * len(names) + 0.8)
    for j, ax in enumerate(tracking.subplots(len(names), 1, sharex=True, squeeze=False)[:, 0]):
        scale, unit = error_unit(joint_types[j])
        peaks = []
        for kind, sim in simulations.items():
            error = scale * (sim.q[:, j] - reference.q[:len(sim.t), j])
            peaks.append(np.abs(error).max())
            ax.plot(sim.t, error, color=RUN_COLOURS[kind], linewidth=1.4, label=RUN_LABELS[kind])
        ax.axhline(0.0, color="0.6", linewidth=0.8, zorder=0)
        small = min((p for p in peaks if p > 0), default=0.0)
        if small and max(peaks) > 100 * small:  # runs orders of magnitude apart: each stays readable
            ax.set_yscale("symlog", linthresh=small)
            _decade_ticks(ax, small, max(peaks))
        _time_axis(ax, reference.t, f"{names[j]} error ({unit})")
    tracking.axes[0].set_title("Tracking error $q - q_{ref}$")
    tracking.axes[0].legend(loc="best", fontsize="small")

    force = new_figure(7.5, 1.7 * len(legs) + 0.8)
    for i, ax in enumerate(force.subplots(len(legs), 1, sharex=True, squeeze=False)[:, 0]):
        for kind, sim in simulations.items():
            ax.plot(sim.t, sim.force[:, i], color=RUN_COLOURS[kind], linewidth=1.4, label=RUN_LABELS[kind])
        ax.plot(reference.t, feed_forward[:, i], color="0.2", linestyle="--", linewidth=1.0,
                label="inverse dynamics")
        _time_axis(ax, reference.t, f"$f_{{{legs[i]}}}$ (N)")
    force.axes[0].set_title("Actuator forces")
    force.axes[0].legend(loc="best", fontsize="small")

    pngs = {name: png_bytes(figure, title)
            for name, figure in (("tracking.png", tracking), ("simulation_force.png", force))}
    return write_pngs(pngs, out_dir)


def _decade_ticks(ax, small, large):
    """Ticks of a symmetric-log axis at 0 and at every other decade from ten
    times its linear threshold `small` up to `large`: none inside the
    narrow linear band, where 10^-4, 0 and -10^-4 would print over one another."""
    from matplotlib.ticker import FixedLocator, LogFormatterSciNotation, NullLocator

    first, last = int(np.ceil(np.log10(small))) + 1, int(np.ceil(np.log10(large)))
    decades = 10.0 ** np.arange(first, last + 1, 2 if last - first > 3 else 1)
    ax.yaxis.set_major_locator(FixedLocator([*(-decades[::-1]), 0.0, *decades]))
    ax.yaxis.set_major_formatter(LogFormatterSciNotation(linthresh=small))
    ax.yaxis.set_minor_locator(NullLocator())


def _time_axis(ax, t, ylabel):
    ax.set_xlim(t[0], t[-1])
    ax.set_ylabel(ylabel)
    ax.set_xlabel("time $t$ (s)")
    ax.grid(True, alpha=0.3)
