"""Figures of the workspace: 2-D slices of a map across its slice coordinate
(the paper's robot: (alpha1, alpha2) slices at chosen heights; a
Gough-Stewart platform's constant-orientation workspace: (x, y) slices at
chosen heights), and the reachable range of the slice coordinate.

Every slice figure draws the same overlays: the workspace boundary (black),
the platform singular locus ``det J = 0`` (red, dashed) and the Hooke joint
singularities (magenta, dotted); poses outside the joint limits are grey.
Each figure has one colour scale. Revolute coordinates are drawn in degrees,
prismatic ones in m. Matplotlib is imported only when a figure is made::

    from paradyn.viz import workspace_plots
    workspace_plots.save_workspace_plots(grid, slices, home_line, "out")
"""

from __future__ import annotations

import math
import re

import numpy as np

from .figures import new_figure, png_bytes, write_pngs

OUTSIDE_COLOUR = "0.85"
"""Colour of the poses outside the joint limits."""

_BOUNDARY = {"colors": "black", "linewidths": 1.4}
_DET_ZERO = {"colors": "#D62728", "linewidths": 1.4, "linestyles": "dashed"}
_HOOKE = {"colors": "#CC00CC", "linewidths": 1.4, "linestyles": "dotted"}
_GREEK = re.compile(r"(alpha|beta|gamma|delta|theta|phi|psi|lambda)(\d*)")


def _tex(name):
    """A coordinate's name in TeX, without the dollars: a Greek letter with its
    index (alpha1: ``\\alpha_{1}``), a letter, else the name upright."""
    match = _GREEK.fullmatch(name)
    if not match:
        return name if len(name) == 1 else r"\mathrm{%s}" % name.replace("_", r"\_")
    letter, index = match.groups()
    return rf"\{letter}_{{{index}}}" if index else rf"\{letter}"


def _symbol(name):
    """A coordinate's name as drawn: a Greek letter with its index in TeX (alpha1: $\\alpha_1$)."""
    return f"${_tex(name)}$" if _GREEK.fullmatch(name) else name


def over_orientations(grid, home_line) -> bool:
    """Whether the plane of `grid`'s slices is the platform's orientation: two
    revolute coordinates across a prismatic slice coordinate, the platform
    level all along `home_line` (the line with them at home), as for the
    paper's robot. Says how a map is described: "orientations" and "level
    platform" rather than the coordinates' names."""
    tilt = home_line.platform_tilt[home_line.status == 0]
    return (grid.joint_types[grid.slice_axis] == "prismatic"
            and all(grid.joint_types[a] == "revolute" for a in grid.plane) and tilt.size > 0
            and float(tilt.max()) < 1e-12)


def _unit(grid, axis):
    return "deg" if grid.joint_types[axis] == "revolute" else "m"


def _shown(grid, axis):
    """A grid axis in the unit it is drawn in."""
    values = grid.axes[axis]
    return np.degrees(values) if grid.joint_types[axis] == "revolute" else values


def _label(grid, axis):
    return f"{_symbol(grid.coordinates[axis])} ({_unit(grid, axis)})"


def _layout(count):
    """(rows, columns) of `count` slice panels: one row up to 3, else near square."""
    columns = count if count <= 3 else math.ceil(math.sqrt(count))
    return math.ceil(count / columns), columns


def _slice_axes(figure, count):
    rows, columns = _layout(count)
    axes = figure.subplots(rows, columns, sharex=True, sharey=True, squeeze=False).ravel()
    for ax in axes[count:]:
        ax.set_visible(False)
    return axes[:count]


def _in_plane(slice_map, values):
    """A slice's array as a 2-D array over its two plane axes, in order."""
    a, b = slice_map.plane
    return np.asarray(values).reshape(len(slice_map.axes[a]), len(slice_map.axes[b]))


def _draw_slice(ax, slice_map, values, cmap, norm):
    """One slice: `values` over its plane inside the workspace, the
    overlays, and the axes' labels; returns the colour mesh."""
    a, b = slice_map.plane
    x, y = _shown(slice_map, a), _shown(slice_map, b)
    reachable = _in_plane(slice_map, slice_map.reachable)
    values = _in_plane(slice_map, values)
    ax.set_facecolor(OUTSIDE_COLOUR)
    shown = np.ma.masked_where(~reachable | ~np.isfinite(values), values)
    mesh = ax.pcolormesh(x, y, shown.T, cmap=cmap, norm=norm, shading="nearest", rasterized=True)
    if reachable.any() and not reachable.all():
        ax.contour(x, y, reachable.T.astype(float), levels=[0.5], **_BOUNDARY)
    det = _in_plane(slice_map, slice_map.jacobian_det)
    if np.nanmin(det) < 0 < np.nanmax(det):
        ax.contour(x, y, det.T, levels=[0.0], **_DET_ZERO)
    hooke = _in_plane(slice_map, slice_map.hooke_singular)
    if hooke.any():
        ax.contour(x, y, hooke.T.astype(float), levels=[0.5], **_HOOKE)
    if _unit(slice_map, a) == _unit(slice_map, b):
        ax.set_aspect("equal")
    s = slice_map.slice_axis
    ax.set_title(f"{slice_map.coordinates[s]} = {_shown(slice_map, s)[0]:.3g} {_unit(slice_map, s)}",
                 fontsize="medium")
    ax.set_xlabel(_label(slice_map, a))
    ax.set_ylabel(_label(slice_map, b))
    return mesh


def _legend(figure):
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [
        Line2D([], [], color="black", linewidth=1.4, label="workspace boundary"),
        Line2D([], [], color="#D62728", linewidth=1.4, linestyle="--", label=r"$\det J = 0$ (platform singular)"),
        Line2D([], [], color="#CC00CC", linewidth=1.4, linestyle=":", label="Hooke joint singular"),
        Patch(facecolor=OUTSIDE_COLOUR, edgecolor="0.6", label="outside the joint limits"),
    ]
    figure.legend(handles=handles, loc="outside lower center", ncols=4, fontsize="small", frameon=False)


def _slices_figure(slices, values, cmap, norm, label, title, ticks=None):
    rows, columns = _layout(len(slices))
    figure = new_figure(4.0 * columns + 1.6, 3.9 * rows + 1.0)
    axes = _slice_axes(figure, len(slices))
    mesh = None
    for ax, slice_map in zip(axes, slices):
        mesh = _draw_slice(ax, slice_map, values(slice_map), cmap, norm)
        ax.label_outer()  # panels share their axes: label them once, on the outside
    bar = figure.colorbar(mesh, ax=list(axes), label=label, shrink=0.9)
    if ticks is not None:
        bar.set_ticks(ticks, labels=[f"{t:g}" for t in ticks])
        bar.minorticks_off()
    _legend(figure)
    return figure, title


def _finite_range(slices, values):
    chosen = [values(s)[s.reachable & np.isfinite(values(s))] for s in slices]
    chosen = np.concatenate(chosen) if chosen else np.array([])
    return (float(chosen.min()), float(chosen.max())) if chosen.size else (0.0, 1.0)


def jacobian_cond_figure(slices, title=None):
    """The singularity measure of ``J`` over the workspace in each slice, on
    the scale of its values there (up to 1e3): a log scale when they span a
    decade or more, else a linear one (1.18 to 1.29 would be one colour of a
    1-to-10 log scale)."""
    from matplotlib.colors import LogNorm, Normalize

    def values(s):
        return s.jacobian_cond

    low, top = _finite_range(slices, values)
    low, top = max(low, 1.0), min(top, 1e3)
    top = max(top, low * (1.0 + 1e-6))  # one value everywhere: still a scale
    if top < 10.0 * low:
        return _slices_figure(slices, values, "viridis", Normalize(low, top), "singularity measure of $J$",
                              title or "Workspace slices: singularity measure of the Jacobian")
    ticks = [t for t in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000) if low <= t <= top]
    return _slices_figure(slices, values, "viridis", LogNorm(low, top), "singularity measure of $J$ (log scale)",
                          title or "Workspace slices: singularity measure of the Jacobian", ticks)


def determinant_figure(slices, title=None):
    """``det J`` over the workspace in each slice (m^r/rad^r for r revolute coordinates)."""
    from matplotlib.colors import TwoSlopeNorm

    def values(s):
        return s.jacobian_det

    low, high = _finite_range(slices, values)
    size = max(abs(low), abs(high), 1e-12)
    norm = TwoSlopeNorm(vcenter=0.0, vmin=-size, vmax=size)
    turns = sum(kind == "revolute" for kind in slices[0].joint_types)
    unit = "" if turns == 0 else " (m/rad)" if turns == 1 else f" (m$^{turns}$/rad$^{turns}$)"
    return _slices_figure(slices, values, "RdBu_r", norm, rf"$\det J${unit}",
                          title or "Workspace slices: determinant of the Jacobian")


def payload_figure(slices, gravity, title=None):
    """Static payload capacity at ``G`` (kg with gravity, else N) in each slice."""
    from matplotlib.colors import Normalize

    unit, scale = ("kg", 1.0 / gravity) if gravity > 0 else ("N", 1.0)

    def values(s):
        return s.payload * scale

    _, high = _finite_range(slices, values)
    force_max = slices[0].limits.force_max
    bound = "unbounded forces" if force_max is None else f"|f| <= {force_max:g} N"
    return _slices_figure(slices, values, "cividis", Normalize(0.0, max(high, 1e-9)),
                          f"payload capacity at G ({unit})",
                          title or f"Workspace slices: largest vertical payload at G with {bound}")


def slice_range_figure(grid, home_line, title=None):
    """Left: the reachable area of each slice against the slice coordinate,
    with its reachable range with the plane coordinates at home; right: the
    reachable span of the slice coordinate at each point of the plane.

    Parameters
    ----------
    grid : WorkspaceMap
        The map over the slice coordinate and its plane.
    home_line : WorkspaceMap
        A line along the slice coordinate, the plane coordinates at home.
    """
    s, (a, b) = grid.slice_axis, grid.plane
    name, unit, quantity = grid.coordinates[s], _unit(grid, s), grid.slice_name
    tex = _tex(name)
    pair = rf"$({_tex(grid.coordinates[a])}, {_tex(grid.coordinates[b])})$"
    oriented = over_orientations(grid, home_line)
    each = "orientation" if oriented else f"point of {pair}"
    figure = new_figure(11.0, 4.6)
    area_ax, span_ax = figure.subplots(1, 2, width_ratios=[1.0, 1.15])
    area_ax.plot(_shown(grid, s), grid.slice_area, color="#0072B2", linewidth=1.8,
                 label="any orientation" if oriented else f"any {pair}")
    low, high = home_line.slice_range
    if not math.isnan(low):
        low, high = (math.degrees(low), math.degrees(high)) if unit == "deg" else (low, high)
        at_home = "level platform" if oriented else f"{pair} at home"
        area_ax.axvspan(low, high, color="#E69F00", alpha=0.25, label=f"{at_home}: {low:.3g} .. {high:.3g} {unit}")
    area_ax.set_xlabel(f"height ${tex}$ of G (m)" if quantity == "height" else _label(grid, s))
    units = {_unit(grid, a), _unit(grid, b)}
    area_unit = "rad$^2$" if units == {"deg"} else "m$^2$" if units == {"m"} else "m rad"
    area_ax.set_ylabel(f"reachable {pair} area ({area_unit})")
    area_ax.set_title(f"Reachable {'orientations' if oriented else pair} at each "
                      + ("height" if quantity == "height" else _symbol(name)), fontsize="medium")
    area_ax.grid(True, alpha=0.3)
    area_ax.legend(loc="best", fontsize="small")

    reachable = np.moveaxis(grid.reachable, s, 0).reshape(len(grid.axes[s]), len(grid.axes[a]),
                                                         len(grid.axes[b]))
    values = _shown(grid, s)[:, None, None]
    with np.errstate(invalid="ignore"):
        top = np.where(reachable, values, -np.inf).max(axis=0)
        bottom = np.where(reachable, values, np.inf).min(axis=0)
        span = np.where(reachable.any(axis=0), top - bottom, np.nan)
    span_ax.set_facecolor(OUTSIDE_COLOUR)
    mesh = span_ax.pcolormesh(_shown(grid, a), _shown(grid, b), np.ma.masked_invalid(span).T, cmap="viridis",
                              shading="nearest", rasterized=True)
    term = tex if "_" not in tex else f"{{{tex}}}"
    figure.colorbar(mesh, ax=span_ax, label=f"reachable {quantity} span ${term}_{{max}} - {term}_{{min}}$ ({unit})")
    if _unit(grid, a) == _unit(grid, b):
        span_ax.set_aspect("equal")
    span_ax.set_xlabel(_label(grid, a))
    span_ax.set_ylabel(_label(grid, b))
    span_ax.set_title(f"Reachable {quantity} span of each {each} (grey: none)", fontsize="medium")
    return figure, title or f"Reachable {quantity} range"


def save_workspace_plots(grid, slices, home_line, out_dir, *, gravity=9.81, title=None):
    """Write the workspace figures as PNG files, each whole or not at all.

    ``workspace.png`` (slices coloured by the singularity measure of ``J``),
    ``determinant.png``, ``payload.png`` (when the slices have statics) and
    ``<slice>_range.png`` (``height_range.png`` when the slice coordinate is
    a height, as for the paper's robot).

    Parameters
    ----------
    grid : WorkspaceMap
        The 3-D map (for the range of the slice coordinate).
    slices : list of WorkspaceMap
        One value of the slice coordinate each, in the order to draw them.
    home_line : WorkspaceMap
        A line along the slice coordinate with the plane coordinates at home.
    out_dir : str or os.PathLike
        An existing folder.
    gravity : float, optional
        m/s^2, to give the payload in kg.
    title : str, optional
        What was mapped (e.g. the config file), added to every title.

    Returns
    -------
    list of pathlib.Path
        The files written.

    Raises
    ------
    ValueError
        When `grid` does not map three coordinates (a slice coordinate and
        two across each slice).
    """
    if len(grid.plane) != 2:
        raise ValueError(f"the workspace figures draw maps of three coordinates; this one maps "
                         f"{len(grid.mapped)} ({', '.join(grid.coordinates[a] for a in grid.mapped)})")
    figures = {"workspace.png": jacobian_cond_figure(slices), "determinant.png": determinant_figure(slices)}
    if not np.isnan(slices[0].payload).all():
        figures["payload.png"] = payload_figure(slices, gravity)
    figures[f"{grid.slice_name}_range.png"] = slice_range_figure(grid, home_line)
    pngs = {name: png_bytes(figure, f"{heading}: {title}" if title else heading)
            for name, (figure, heading) in figures.items()}
    return write_pngs(pngs, out_dir)
