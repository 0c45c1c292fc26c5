"""Plots of the actuator strokes, forces and powers against time.

Every figure draws the robot's legs in the colours of :data:`LEG_COLOURS`,
in order (the paper's A, B, C in the first three). Matplotlib is imported
only when a plot is made::

    from paradyn.viz import plots
    ax = plots.plot_power(results)                # the three powers on new axes
    plots.plot_force(results, ax=other, legs="B")  # the force of actuator B on `other`
    plots.save_plots(results, "out")              # out/power.png, force.png, stroke.png
"""

from ..robot import actuator_unit
from .figures import new_figure, png_bytes, write_pngs

LEG_COLOURS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")
"""Colour of each leg, in order, in every figure (the Okabe-Ito palette: blue,
vermillion, green, reddish purple, orange, sky blue, told apart also with
the common colour-vision deficiencies)."""

ACTUATOR_COLOURS = dict(zip("ABC", LEG_COLOURS))
"""The paper's actuators A, B, C and their colours."""


def leg_colour(index):
    """The colour of the leg at `index` (0-based) in every figure."""
    return LEG_COLOURS[index % len(LEG_COLOURS)]

_MARKED_SAMPLES = 60  # up to this many samples, a marker shows each one

# Results key -> (what is plotted, its symbol).
_QUANTITIES = {
    "power": ("Power", "$p_{32}$", "$p$"),
    "force": ("Force", "$f_{32}$", "$f$"),
    "stroke": ("Stroke", r"$\lambda_{32}$", r"$\lambda$"),
    "stroke_rate": ("Stroke rate", "$v_{32}$", r"$\dot\lambda$"),
    "stroke_accel": ("Stroke acceleration", r"$\gamma_{32}$", r"$\ddot\lambda$"),
}
"""Output -> its name, the paper's symbol (its robot only), a member's; its unit
is the actuators' (:data:`paradyn.robot.ACTUATOR_UNITS`), a power's W."""


def plot_power(results, ax=None, *, legs=None):
    """Actuator power ``p32 = f32 v32`` (W) against time, as in Figs. 3-5 of the paper.

    Parameters
    ----------
    results : Results
        Of :meth:`paradyn.Robot.run` (uses ``t`` and ``power``).
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure's axes by default.
    legs : str or sequence of str, optional
        The actuators to draw, by name (``results.legs``); all by default.

    Returns
    -------
    matplotlib.axes.Axes
    """
    return _plot_legs(results, "power", ax, legs)


def plot_force(results, ax=None, *, legs=None):
    """Actuator force ``f32`` (N, > 0 pushes the platform away from the base)
    against time; parameters and return as for :func:`plot_power`."""
    return _plot_legs(results, "force", ax, legs)


def plot_stroke(results, ax=None, *, legs=None):
    """Actuator stroke ``lambda32`` (m, 0 at home) against time; parameters and
    return as for :func:`plot_power`."""
    return _plot_legs(results, "stroke", ax, legs)


def plot_stroke_rate(results, ax=None, *, legs=None):
    """Actuator stroke rate ``v32`` (m/s) against time; parameters and return as
    for :func:`plot_power`."""
    return _plot_legs(results, "stroke_rate", ax, legs)


def plot_stroke_accel(results, ax=None, *, legs=None):
    """Actuator stroke acceleration ``gamma32`` (m/s^2) against time; parameters
    and return as for :func:`plot_power`."""
    return _plot_legs(results, "stroke_accel", ax, legs)


def save_plots(results, out_dir, *, title=None):
    """Write the standard figures as PNG files.

    ``power.png``: the power of each actuator in its own panel, one above the
    other (the paper's Figs. 3-5); ``force.png``: every force;
    ``stroke.png``: the strokes above the stroke rates. Every figure is
    rendered before any file is written, and each file is written whole or
    not at all, so an error leaves no partial PNG.

    Parameters
    ----------
    results : Results
        Of :meth:`paradyn.Robot.run`.
    out_dir : str or os.PathLike
        An existing folder.
    title : str, optional
        What was run (e.g. the config file), shown at the top of each figure.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order above.
    """
    legs = results.legs
    power = new_figure(7.5, 8.0 if len(legs) <= 3 else 2.4 * len(legs))
    for ax, leg in zip(power.subplots(len(legs), 1, sharex=True, squeeze=False)[:, 0], legs):
        plot_power(results, ax, legs=leg)
    force = new_figure(7.5, 4.5)
    plot_force(results, force.subplots())
    stroke = new_figure(7.5, 6.5)
    stroke_ax, rate_ax = stroke.subplots(2, 1, sharex=True)
    plot_stroke(results, stroke_ax)
    plot_stroke_rate(results, rate_ax)

    pngs = {
        name: png_bytes(figure, title)
        for name, figure in (("power.png", power), ("force.png", force), ("stroke.png", stroke))
    }
    return write_pngs(pngs, out_dir)


# Reactions of the Newton-Euler method: (Results key, joint, line style).
_LEG_FORCES = (("ball_force", "ball joint", "-"), ("prismatic_force", "prismatic joint", "--"),
               ("hooke_force", "Hooke joint", ":"))
_LEG_MOMENTS = (("prismatic_moment", "prismatic joint", "--"), ("hooke_moment", "Hooke joint", ":"))
_PAPER_CHAIN_FORCES = (("passive_prismatic_force", "passive prismatic joint", "-"),
                       ("platform_hooke_force", "platform Hooke joint", "--"))
_PAPER_CHAIN_MOMENTS = (("passive_prismatic_moment", "passive prismatic joint", "-"),
                        ("platform_hooke_moment", "platform Hooke joint", "--"))
_CHAIN_STYLES = ("-", "--", ":", "-.", (0, (5, 1, 1, 1)), (0, (1, 2)))


def save_reactions_plot(results, out_dir, *, title=None):
    """Write ``reactions.png``: the magnitude of every joint reaction against time.

    Four panels: the forces (N) and moments (N m) at the legs' joints, one
    colour per leg and one line style per joint, and those of the passive
    chain's joints (the paper's leg D by its joints' names). `results` must
    come from ``method="newton_euler"``.

    Returns
    -------
    pathlib.Path
        The file written (whole or not at all).
    """
    import numpy as np

    from ..arrays import negligible

    figure = new_figure(11.0, 7.5)
    axes = figure.subplots(2, 2, sharex=True)
    t = results["t"]
    legs = results.legs
    paper = "passive_prismatic_force" in results
    if paper:
        chain_forces, chain_moments, chain = _PAPER_CHAIN_FORCES, _PAPER_CHAIN_MOMENTS, "the passive leg D"
    else:
        chain_forces = tuple((("chain_force", j), f"joint {name}", style)
                             for j, (name, style) in enumerate(zip(results.coordinates, _CHAIN_STYLES)))
        chain_moments = tuple((("chain_moment", j), joint, style) for (_, j), joint, style in chain_forces)
        chain = "the passive chain"
    names = ", ".join(legs)
    panels = (
        (axes[0, 0], _LEG_FORCES, "N", f"Reaction forces at the joints of legs {names}"),
        (axes[0, 1], _LEG_MOMENTS, "N m", f"Reaction moments at the joints of legs {names}"),
        (axes[1, 0], chain_forces, "N", f"Reaction forces at the joints of {chain}"),
        (axes[1, 1], chain_moments, "N m", f"Reaction moments at the joints of {chain}"),
    )
    scale = float(np.max(np.abs(results["force"])))
    for ax, reactions, unit, heading in panels:
        zero = []  # zero by construction (round-off): said, not plotted
        for key, joint, style in reactions:
            if isinstance(key, tuple):  # one joint of the passive chain
                key, joint_index = key
                magnitude = np.linalg.norm(results[key][:, joint_index], axis=-1)
            else:
                magnitude = np.linalg.norm(results[key], axis=-1)
            if negligible(magnitude.max(), scale):
                zero.append(joint)
                continue
            if magnitude.ndim == 1:  # a passive joint: one line
                ax.plot(t, magnitude, color="0.2", linestyle=style, linewidth=1.6, label=joint)
                continue
            for i, leg in enumerate(legs):
                ax.plot(t, magnitude[:, i], color=leg_colour(i), linestyle=style, linewidth=1.6,
                        label=f"{joint}, leg {leg}")
        ax.set_xlim(t[0], t[-1])
        ax.set_xlabel("time $t$ (s)")
        ax.set_ylabel(f"magnitude ({unit})")
        ax.set_title(heading)
        ax.grid(True, alpha=0.3)
        if zero:
            empty = len(zero) == len(reactions)
            ax.text(0.5, 0.5 if empty else 0.04, "zero along the motion (round-off):\n" + ", ".join(zero),
                    transform=ax.transAxes, ha="center", va="center" if empty else "bottom", fontsize="small",
                    color="0.35")
            if empty:
                ax.set_yticks([])
        if len(zero) < len(reactions):
            ax.legend(loc="best", fontsize="x-small", ncol=1 if ax in axes[1] else 3)
    return write_pngs({"reactions.png": png_bytes(figure, title)}, out_dir)[0]


def _plot_legs(results, key, ax, legs):
    """Draw ``results[key][:, leg]`` against ``results["t"]`` for each of `legs`."""
    if ax is None:
        import matplotlib.pyplot as plt

        ax = plt.figure(layout="constrained").subplots()
    quantity, paper_symbol, symbol = _QUANTITIES[key]
    symbol = paper_symbol if "lambda_D" in results else symbol  # the paper's notation for the paper's robot
    unit = "W" if key == "power" else actuator_unit(results.actuator_joints, key).replace("²", "$^2$")
    names = results.legs
    legs = list(names) if legs is None else [legs] if isinstance(legs, str) else list(legs)
    t = results["t"]
    marker = "o" if len(t) <= _MARKED_SAMPLES else None  # few samples: show where they are
    for leg in legs:
        i = names.index(leg)
        ax.plot(t, results[key][:, i], color=leg_colour(i), linewidth=1.8, marker=marker, markersize=3,
                label=f"actuator {leg}")
    ax.axhline(0.0, color="0.6", linewidth=0.8, zorder=0)  # shows the sign at a glance
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel("time $t$ (s)")
    ax.set_ylabel(f"{quantity.lower()} {symbol} ({unit})")
    plural = "s" if len(legs) > 1 else ""
    ax.set_title(f"{quantity} {symbol} of actuator{plural} {', '.join(legs)}")
    ax.grid(True, alpha=0.3)
    if len(legs) > 1:
        ax.legend(loc="best", fontsize="small")
    return ax
