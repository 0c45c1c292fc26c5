"""Figures of identification: the measured forces against those the config
and the identified model predict (``paradyn identify``), and an
excitation's coordinates (``paradyn excite``). Matplotlib is imported only
when a figure is made."""

from __future__ import annotations

from .figures import new_figure, png_bytes


def plot_forces(identification, legs, figure):
    """One panel per leg: the measured force, the config's and the
    identified model's, against time (every sample identification used)."""
    axes = figure.subplots(len(legs), 1, sharex=True, squeeze=False)[:, 0]
    result = identification
    for i, (ax, leg) in enumerate(zip(axes, legs)):
        ax.plot(result.t, result.force[:, i], color="0.2", lw=1.6, label="measured")
        ax.plot(result.t, result.predicted_config[:, i], color="tab:red", lw=1.0, ls="--", label="config")
        ax.plot(result.t, result.predicted[:, i], color="tab:blue", lw=1.0, label="identified")
        ax.set_ylabel(f"f {leg} (N)")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize="small", ncols=3)
    axes[-1].set_xlabel("t (s)")
    axes[0].set_title(f"RMS residual: config {result.rms_config:.4g} N, identified {result.rms:.4g} N",
                      fontsize="small")
    return axes


def forces_png(identification, legs, title=None):
    """PNG bytes of :func:`plot_forces`."""
    figure = new_figure(7.5, 1.0 + 1.4 * len(legs))
    plot_forces(identification, legs, figure)
    return png_bytes(figure, title)


def excitation_png(motion, units, title=None):
    """PNG bytes of an excitation's coordinates against time, one panel each,
    `units` the coordinates' ("m" or "rad")."""
    figure = new_figure(7.5, 1.0 + 1.2 * len(motion.names))
    axes = figure.subplots(len(motion.names), 1, sharex=True, squeeze=False)[:, 0]
    for j, (ax, name) in enumerate(zip(axes, motion.names)):
        ax.plot(motion.t, motion.q[:, j], color="tab:blue", lw=1.0)
        ax.set_ylabel(f"{name} ({units[j]})")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    return png_bytes(figure, title)
