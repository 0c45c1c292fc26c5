"""Figures of calibration (``paradyn calibrate``): the residuals of the
nominal and the calibrated geometry, and the forward kinematics' pose
error on validation poses. Matplotlib is imported only when a figure is
made."""

from __future__ import annotations

import numpy as np

from .figures import new_figure, png_bytes

def _panels(calibration):
    """(label, unit, before, after) of each measured quantity, in µm or µrad:
    the strokes, the prismatic coordinates, the revolute ones, the target."""
    strokes, coordinates, targets = zip(calibration.before, calibration.after)
    revolute = np.array(calibration.geometry.robot.joint_types) == "revolute"
    panels = [("stroke residual", "µm", *(1e6 * r for r in strokes))]
    if coordinates[0] is not None:
        for mask, label, unit in ((~revolute, "position coordinates' residual", "µm"),
                                  (revolute, "angle coordinates' residual", "µrad")):
            if mask.any():
                panels.append((label, unit, *(1e6 * r[:, mask] for r in coordinates)))
    if targets[0] is not None:
        panels.append(("target residual", "µm", *(1e6 * r for r in targets)))
    return panels


def _bins(*samples):
    values = np.concatenate([np.abs(s).ravel() for s in samples])
    values = values[values > 0.0]
    low, high = (values.min(), values.max()) if values.size else (1e-3, 1e3)
    return np.geomspace(low / 1.5, high * 1.5, 40)


def residuals_png(calibration, title=None):
    """PNG bytes: one panel per measured quantity, histograms of the
    residuals' magnitudes with the config's geometry and the calibrated
    one, on a log scale (they differ by orders of magnitude)."""
    panels = _panels(calibration)
    figure = new_figure(7.5, 0.8 + 2.2 * len(panels))
    axes = figure.subplots(len(panels), 1, squeeze=False)[:, 0]
    for ax, (label, unit, before, after) in zip(axes, panels):
        bins = _bins(before, after)
        rms = [float(np.sqrt(np.mean(r ** 2))) for r in (before, after)]
        if rms[0] > 0.0:  # none when the config's poses are the measured ones
            ax.hist(np.abs(before).ravel(), bins=bins, color="tab:red", alpha=0.6, label="config")
        ax.hist(np.abs(after).ravel(), bins=bins, color="tab:blue", alpha=0.6, label="calibrated")
        ax.set_xscale("log")
        ax.set_xlabel(f"|{label}| ({unit})")
        ax.set_ylabel("count")
        ax.grid(True, alpha=0.3)
        ax.set_title(f"{label}: RMS config {rms[0]:.3g} {unit}, calibrated {rms[1]:.3g} {unit}", fontsize="small")
        ax.legend(loc="upper center", fontsize="small", ncols=2)
    return png_bytes(figure, title)


def accuracy_png(accuracy, title=None):
    """PNG bytes: the forward kinematics' position (and orientation) error
    at each validation pose, with the config's and the calibrated geometry."""
    from matplotlib.ticker import MaxNLocator

    panels = [("position error (µm)", accuracy.position * 1e6)]
    if accuracy.orientation is not None:
        panels.append(("orientation error (µrad)", accuracy.orientation * 1e6))
    figure = new_figure(7.5, 0.8 + 2.2 * len(panels))
    axes = figure.subplots(len(panels), 1, sharex=True, squeeze=False)[:, 0]
    poses = np.arange(len(accuracy.position))
    for ax, (label, values) in zip(axes, panels):
        shown = np.where(values > 0.0, values, np.nan)  # a log scale has no zero
        ax.semilogy(poses, shown[:, 0], "o", color="tab:red", ms=4, label="config")
        ax.semilogy(poses, shown[:, 1], "o", color="tab:blue", ms=4, label="calibrated")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="center right", fontsize="small", ncols=2)
    axes[-1].set_xlabel("validation pose")
    axes[-1].xaxis.set_major_locator(MaxNLocator(integer=True))
    return png_bytes(figure, title)
