"""One self-contained HTML report of a run of any member of the family, for reading offline.

The report holds the robot's parameters (the paper's robot: those the config
set and the defaults, derived ones included; another member: one table per
part, the platform, each chain joint and each leg), a 3-D view, the motion,
the legs' strokes, stroke rates and accelerations, forces and powers, the
joint reactions of the Newton-Euler method, a table of peaks, the
singularity measure along the motion, workspace slices through the motion
(a six-coordinate member's at its mean orientation), the joint limits (the core's report) and a
verification section: the power balance, the Newton-Euler residual and the
agreement of the two inverse-dynamics methods, all computed by the library.
Images are PNG data URIs and ``results.csv`` is embedded as a download link:
the page loads no script, font or file from anywhere::

    from paradyn.viz import report
    report.write_report("report.html", robot, config, results, reactions, title="my run")
"""

import base64
import dataclasses
import html
import math
import pathlib
import re
import tempfile

import numpy as np

from .. import __version__
from ..io.atomic import atomic_write
from ..io.results_csv import reaction_keys, result_sources, write_results_csv
from ..limits import BOUNDS, LimitMonitor
from ..robot import REACTIONS, actuator_unit
from ..schema import FAMILY, PAPER_ROBOT, keys_in
from ..workspace import slice_axis, workspace_map
from . import drawing, plots, report_animation, sizing_report
from .figures import new_figure, png_bytes

VERIFICATION_TOLERANCE = 1e-9
"""Relative size below which a verification check is reported as passed."""

SLICE_POINTS = 41
"""Grid points along each of the two axes of a workspace slice."""

# Report figures are narrower than those of `paradyn run`, to fit the page.
_WIDTH = 7.5
_COORDINATE_COLOURS = ("black", "#CC79A7", "#56B4E9", "#009E73", "#E69F00", "#D55E00")
_UNITS = {"prismatic": ("m", "m/s", "m/s$^2$"), "revolute": ("rad", "rad/s", "rad/s$^2$")}

_STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2em auto;
       max-width: 62em; padding: 0 1em; color: #222; line-height: 1.45; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
h3 { font-size: 1.05em; margin-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.config td { background: #fff7e0; } .ok { color: #0a6e31; font-weight: bold; }
.failed { color: #b00020; font-weight: bold; } .note { color: #555; font-size: 0.92em; }
img { max-width: 100%; height: auto; display: block; margin: 0.6em 0; }
code { background: #f4f4f4; padding: 0 0.2em; }
"""


def report_html(robot, config, results, reactions, *, title):
    """The report as HTML text.

    Parameters
    ----------
    robot : Robot
        The robot evaluated: the paper's or any member of the family.
    config : Config
        Its config: which robot keys it set (the paper's), its mechanism (a
        member's), the trajectory and the limits.
    results : Results
        Of ``robot.run(motion)`` (virtual powers).
    reactions : Results
        Of ``robot.run(motion, method="newton_euler")``, the same motion.
    title : str
        What was run, the page's heading.

    Returns
    -------
    str
        A complete HTML document with every image and the results embedded.
    """
    with tempfile.TemporaryDirectory() as folder:
        # The figures and the CSV file exactly as `paradyn run` writes them.
        folder = pathlib.Path(folder)
        run_pngs = {path.name: path.read_bytes() for path in plots.save_plots(results, folder)}
        reactions_png = plots.save_reactions_plot(reactions, folder).read_bytes()
        write_results_csv(folder / "results.csv", results,
                          result_sources(robot.coordinates, robot.legs, robot.is_paper, robot.has_friction),
                          ("jacobian_cond",))
        csv_bytes = (folder / "results.csv").read_bytes()

    if robot.is_paper:
        what = "the 3-DOF parallel robot with prismatic actuators (Zhang &amp; Staicu)"
        parameters = _paper_parameters(robot, config.robot)
        powers = "Actuator powers (the paper's Figs. 3–5)"
    else:
        what = (f"a parallel robot of the family: {len(robot.coordinates)} coordinates "
                f"({_e(', '.join(robot.coordinates))}), {len(robot.legs)} legs "
                f"({_e(', '.join(f'{leg} {kind}' for leg, kind in zip(robot.legs, robot.leg_kinds)))})")
        parameters = _member_parameters(robot, config.mechanism)
        powers = "Actuator powers"
    broken = _limits_broken(robot, config.limits, results)
    sections = [
        f"<h1>{_e(title)}</h1>",
        f'<p class="note">paradyn {_e(__version__)}: inverse kinematics and dynamics of {what}. '
        "SI units throughout. "
        f'<a download="results.csv" href="data:text/csv;base64,{_b64(csv_bytes)}">'
        "Download results.csv</a> (every sample, as <code>paradyn run</code> writes it).</p>",
        _section("The answer", _answer(robot, config.limits, broken, results, run_pngs["force.png"])),
        _section("3-D view", _view(robot, results)),
        _section("Motion", _motion_text(robot, config.trajectory, results)
                 + _img(_motion_png(robot, results), "the coordinates with their rates and accelerations")),
        _section("Strokes, stroke rates and accelerations",
                 _img(_strokes_png(results), "strokes, stroke rates and stroke accelerations")),
        _section(powers, _img(run_pngs["power.png"], "power of each actuator")),
        _section("Joint reactions (Newton–Euler)",
                 '<p class="note">Magnitudes of the reaction force and moment at each joint; each is '
                 "what the first body of its chain applies to the next, in base axes.</p>"
                 + _img(reactions_png, "joint reaction magnitudes")),
        _section("Peaks", _peaks_table(results) + _reaction_peaks_tables(robot, reactions)),
        _section("Singularity measure", _singularity(robot, results)),
        _section("Workspace slice through the motion", _workspace_slice(robot, config.limits, results)),
        _section("Joint limits", _limits_text(config.limits, broken)),
        sizing_report.sizing_section(robot, config, results),
        _section("Verification", _verification(results, reactions)),
        _section("Robot parameters", "<details><summary>what the config sets and what the model derives from it"
                 f"</summary>{parameters}</details>"),
    ]
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{_e(title)}</title>\n<style>{_STYLE}</style>\n</head>\n<body>\n"
            + "\n".join(sections) + "\n</body>\n</html>\n")


def write_report(path, robot, config, results, reactions, *, title):
    """Write :func:`report_html` to `path`, whole or not at all.

    Returns
    -------
    pathlib.Path
        `path`.
    """
    text = report_html(robot, config, results, reactions, title=title)
    with atomic_write(path, "w", encoding="utf-8") as file:
        file.write(text)
    return pathlib.Path(path)


def verification(results, reactions):
    """The self-checks of a run, each as (absolute, scale, relative).

    Parameters
    ----------
    results, reactions : Results
        Of the same motion by virtual powers and by Newton-Euler.

    Returns
    -------
    dict of str to tuple of float
        ``power_balance``: max over the run of
        ``|mechanical_power - sum of the actuator powers|`` (W), against the
        peak actuator ``|power|``; ``newton_euler``: max of
        ``newton_euler_residual`` (N, N m), against the peak ``|force|``;
        ``methods``: max ``|force (virtual powers) - newton_euler_force|``
        (N), against the peak ``|force|``.
    """
    peak_power = float(np.max(np.abs(results["power"])))
    peak_force = float(np.max(np.abs(results["force"])))
    checks = {
        "power_balance": (_power_residual(results), peak_power),
        "newton_euler": (reactions["newton_euler_residual"], peak_force),
        "methods": (_methods_difference(results, reactions), peak_force),
    }
    largest = {name: float(np.max(np.abs(value))) for name, (value, _) in checks.items()}
    return {name: (largest[name], scale, largest[name] / scale if scale else math.nan)
            for name, (_, scale) in checks.items()}


SLICE_WIDENINGS = 4
"""Times the workspace slices' plane is widened (by 1.6 each) while the reachable region reaches its edge."""


def slice_axes(robot, results, points=SLICE_POINTS):
    """The grid of :func:`paradyn.workspace_map` for the workspace slices
    through the motion.

    Three coordinates are mapped: all of a member of three, else its
    prismatic ones first (a Gough-Stewart platform's ``x, y, z``: its
    constant-orientation workspace), then those the motion moves most (a
    revolute one's range times ``L_c``); the others stay at their mean over
    the motion. Of the mapped ones, the slices go across
    :func:`paradyn.workspace.slice_axis` (the paper's ``z``), at its
    smallest, mean and largest value over the motion (one slice when it does
    not move); the other two span, around their mean over the motion, twice
    the motion's range, and at least ±0.5 rad (revolute) or ±0.5 L_c
    (prismatic), so that the slices show how far the motion is from the
    workspace's boundary (the report widens them further while the
    reachable region reaches their edge, :data:`SLICE_WIDENINGS` times at most).

    Returns
    -------
    axes : tuple of ndarray
        One grid axis per coordinate (m or rad).
    across : int
        The coordinate the slices go across.
    plane : tuple of 2 int
        The coordinates spanning each slice, in order.
    """
    q = results["q"]
    length = robot.model.characteristic_length
    revolute = [kind == "revolute" for kind in robot.joint_types]
    reach = [float(np.ptp(q[:, j])) * (length if revolute[j] else 1.0) for j in range(q.shape[1])]
    mapped = sorted(sorted(range(q.shape[1]), key=lambda j: (revolute[j], -reach[j]))[:3])
    across = slice_axis(robot, mapped)
    plane = tuple(j for j in mapped if j != across)
    axes = [np.array([q[:, j].mean()]) for j in range(q.shape[1])]
    values = np.unique(np.array([q[:, across].min(), q[:, across].mean(), q[:, across].max()]))
    axes[across] = values[np.concatenate(([True], np.diff(values) > 1e-12 * max(1.0, float(np.abs(values).max()))))]
    for j in plane:
        half = max(float(np.ptp(q[:, j])), 0.5 if revolute[j] else 0.5 * length)
        middle = float(q[:, j].mean())
        axes[j] = np.linspace(middle - half, middle + half, points)
    return tuple(axes), across, plane


def _power_residual(results):
    """The bodies' power less the actuators', the friction's taken out."""
    power = results["power"]
    if "friction" in results:
        power = power - results["friction"] * results["stroke_rate"]
    return results["mechanical_power"] - power.sum(axis=1)


def _methods_difference(results, reactions):
    return results["force"] - reactions["newton_euler_force"]


def _paper_parameters(robot, given):
    """The paper's robot's parameters (:data:`paradyn.schema.PAPER_ROBOT`), marking those `given` by the config."""
    paper = robot.model.paper
    rows = []
    for key in PAPER_ROBOT:
        name = key.flat
        value = getattr(paper.parameters, name)  # derived defaults resolved by the Model
        if name in given:
            origin = "set by the config"
        elif key.derived:
            origin = f"default, derived: {key.symbol} = {key.derived}"
        else:
            origin = "default (the paper's value)" if key.paper else "default"
        row_class = ' class="config"' if name in given else ""
        rows.append(f"<tr{row_class}><td>{_e(key.symbol)}</td><td><code>{_e(name)}</code></td>"
                    f'<td class="num">{_e(_value(value))}</td><td>{_e(key.unit)}</td><td>{_text(key.meaning)}</td>'
                    f"<td>{_e(origin)}</td></tr>")
    derived = [
        ("l4", "platform radius G A4 = l / √3", paper.platform_radius, "m"),
        ("l1 + l6", "height of G at home", paper.home_height, "m"),
        *((f"β_{leg}", f"home elevation of leg {leg}", elevation, "rad")
          for leg, elevation in zip(robot.legs, _home_elevations(robot))),
    ]
    derived_rows = "".join(f"<tr><td>{_e(symbol)}</td><td>{_e(meaning)}</td>"
                           f'<td class="num">{_e(_value(value))}</td><td>{_e(unit)}</td></tr>'
                           for symbol, meaning, value, unit in derived)
    return ('<p class="note">Rows shaded yellow were set by the config; the others are defaults, '
            "some derived from the parameters above them (docs/mechanism.md).</p>"
            "<table><tr><th>symbol</th><th>parameter</th><th>value</th><th>unit</th><th>meaning</th>"
            f"<th>origin</th></tr>{''.join(rows)}</table>"
            "<p>Derived, never set:</p><table><tr><th>symbol</th><th>meaning</th><th>value</th>"
            f"<th>unit</th></tr>{derived_rows}</table>")


def _home_elevations(robot):
    """Each leg's elevation above the base plane at home (rad), from the Model's geometry."""
    model = robot.model
    legs = np.asarray(model.platform_origin) + np.asarray(model.leg_platform) - np.asarray(model.leg_base)
    return np.arctan2(legs[:, 2], np.hypot(legs[:, 0], legs[:, 1]))


LEG_RESOLVED = {
    "UPS": lambda own: {"closed_length": own.closed_length, "cylinder.length": own.cylinder_length,
                        "piston.length": own.piston_length},
    "PUS": lambda own: {},
    "RUS": lambda own: {},
}
"""Leg kind -> its keys' values as the model resolved them (defaults included)."""

LEG_DERIVED = {
    "UPS": lambda own: [],
    "PUS": lambda own: [("rod", "the rod's length, |ball joint − Hooke centre| at home", own.rod_length, "m")],
    "RUS": lambda own: [("rod", "the rod's length, |ball joint − crank tip| at home", own.rod_length, "m"),
                        ("r", "the crank's radius, the crank tip's distance from the motor axis", own.crank_radius,
                         "m")],
}
"""Leg kind -> (symbol, meaning, value, unit) the model derives for it and no key sets.
Both tables have one entry per kind of the core (tests/test_layout.py)."""


def _member_parameters(robot, mechanism):
    """A member's parameters: one table per part, its keys (:data:`paradyn.schema.FAMILY`) and values."""
    model = robot.model
    points = np.asarray(model.chain_points)
    parts = [("Platform", [(key.name, key, getattr(mechanism.platform, key.name), None, key.unit)
                           for key in keys_in(FAMILY, "platform").values()])]
    for j, joint in enumerate(mechanism.chain):
        rows = []
        for key in keys_in(FAMILY, "chain").values():
            resolved = points[j] if key.name == "point" else None  # the Model's, default or given
            unit = _UNITS[joint.joint][0] if key.unit == "m or rad" else key.unit
            rows.append((key.name, key, getattr(joint, key.name), resolved, unit))
        parts.append((f"Chain joint {joint.name} ({joint.joint})", rows))
    for i, leg in enumerate(mechanism.legs):
        resolved = LEG_RESOLVED[leg.kind](model.leg(i).parameters)
        rows = []
        for key in keys_in(FAMILY, "leg").values():
            if not key.applies_to(leg.kind):
                continue
            if key.kind != "table":
                rows.append((key.name, key, getattr(leg, key.name), resolved.get(key.name), key.unit))
                continue
            body = getattr(leg, key.name)
            for inner in keys_in(FAMILY, key.path).values():
                name = f"{key.name}.{inner.name}"
                value = None if body is None else getattr(body, inner.name)
                rows.append((name, inner, value, resolved.get(name), inner.unit))
        parts.append((f"Leg {leg.name} ({leg.kind})", rows))
    tables = []
    for heading, rows in parts:
        # What the config sets or the model derives: not a leg's actuator key left to [actuator]'s.
        cells = "".join(_parameter_row(*row) for row in rows
                        if not (row[2] is None and row[3] is None and row[1].derived is None))
        tables.append(f"<h3>{_e(heading)}</h3><table><tr><th>key</th><th>value</th><th>unit</th>"
                      f"<th>meaning</th></tr>{cells}</table>")
    derived = (f"<tr><td>L_c</td><td>the singularity measure's length: rms distance of the ball joints from G"
               f'</td><td class="num">{model.characteristic_length:.6g}</td><td>m</td></tr>'
               + "".join(f"<tr><td>{symbol} {_e(leg)}</td><td>{meaning}</td>"
                         f'<td class="num">{value:.6g}</td><td>{unit}</td></tr>'
                         for i, (leg, kind) in enumerate(zip(robot.legs, robot.leg_kinds))
                         for symbol, meaning, value, unit in LEG_DERIVED[kind](model.leg(i).parameters)))
    return ('<p class="note">The config\'s keys, part by part (docs/mechanisms.md). A key left out takes '
            "its default; a default the model derives is shown as the model resolved it where it "
            "exposes it, else by its rule.</p>" + "".join(tables)
            + "<p>Derived, never set:</p><table><tr><th>symbol</th><th>meaning</th><th>value</th>"
            f"<th>unit</th></tr>{derived}</table>")


def _parameter_row(name, key, value, resolved, unit):
    """One row of a member's part: the key, its value (or the Model's resolved default), unit and meaning."""
    if value is None and resolved is not None:
        shown = f"{_value(resolved)} (default)"
    elif value is None:
        shown = f"default: {key.derived}" if key.derived else "default"
    else:
        shown = value if isinstance(value, str) else _value(value)
    return (f"<tr><td><code>{_e(name)}</code></td><td class=\"num\">{_e(shown)}</td><td>{_e(unit)}</td>"
            f"<td>{_text(key.meaning)}</td></tr>")


def _view(robot, results):
    """The drawing of the robot at the sample of the largest actuator force."""
    index = int(np.unravel_index(np.argmax(np.abs(results["force"])), results["force"].shape)[0])
    figure = drawing.robot_figure(robot, results, index, width=_WIDTH + 1.0, height=6.0)
    still = (f"<p>The robot at t = {results['t'][index]:.4g} s, the sample of the largest actuator "
             "|force|, drawn by <code>paradyn draw</code>; the axes hold the whole motion.</p>"
             + _img(png_bytes(figure, None), "the robot in 3-D"))
    if not report_animation.plotly_available():
        return still + ('<p class="note">With plotly installed (<code>pip install "paradyn[view]"</code>), the '
                        "report also holds the robot's motion in 3-D, to turn and play.</p>")
    return (still + "<p>The motion in 3-D: drag to turn, scroll to zoom, play or scrub it with the slider (legs "
            f"coloured by their force, as above; {report_animation.FRAMES} samples of the motion).</p>"
            + report_animation.animation_html(robot, results))


def _motion_text(robot, trajectory, results):
    t = results["t"]
    if trajectory.kind == "csv":
        what = (f"Samples read from <code>{_e(str(trajectory.file))}</code> (derivatives as given, "
                "or of the quintic spline through the samples).")
    else:
        amplitudes = ", ".join(f"{_e(name)}* = {trajectory.amplitudes[name]:.6g} {unit}" for name, unit in
                               zip(robot.coordinates, (_UNITS[kind][0] for kind in robot.joint_types)))
        what = ("The trajectory of eq. (5): each coordinate q = q_home + q* (1 − cos 2πt/T), with "
                f"{amplitudes}, T = {trajectory.period:g} s.")
    home = ", ".join(f"{_e(name)} = {value:.6g}" for name, value in zip(robot.coordinates, robot.home))
    return f"<p>{what} Home: {home}. {len(t)} samples, t = {t[0]:g} … {t[-1]:g} s.</p>"


def _motion_png(robot, results):
    """The coordinates, rates and accelerations: prismatic ones (m) and revolute ones (rad) in two columns."""
    kinds = [kind for kind in ("prismatic", "revolute") if kind in robot.joint_types]
    figure = new_figure(_WIDTH + 2.5 if len(kinds) == 2 else _WIDTH, 7.5)
    axes = figure.subplots(3, len(kinds), sharex=True, squeeze=False)
    t = results["t"]
    for row, (key, what) in enumerate((("q", ""), ("qd", " rate"), ("qdd", " acceleration"))):
        for column, kind in enumerate(kinds):
            ax = axes[row, column]
            for j, (name, joint) in enumerate(zip(robot.coordinates, robot.joint_types)):
                if joint == kind:
                    ax.plot(t, results[key][:, j], color=_COORDINATE_COLOURS[j], linewidth=1.8, label=name)
            unit = _UNITS[kind][row]
            ax.set_ylabel(f"{kind}{what} ({unit})")
            ax.set_title(f"{kind.capitalize()} coordinates{what} ({unit})")
            ax.legend(loc="best", fontsize="small")
    for ax in axes.flat:
        ax.set_xlim(t[0], t[-1])
        ax.set_xlabel("time $t$ (s)")
        ax.grid(True, alpha=0.3)
    return png_bytes(figure, None)


def _strokes_png(results):
    figure = new_figure(_WIDTH, 8.5)
    for ax, plot in zip(figure.subplots(3, 1, sharex=True),
                        (plots.plot_stroke, plots.plot_stroke_rate, plots.plot_stroke_accel)):
        plot(results, ax)
    return png_bytes(figure, None)


def _singularity(robot, results):
    """The singularity measures of the Jacobian and of each leg along the motion, against the threshold."""
    threshold = robot.model.singularity_condition
    t = results["t"]
    jacobian, legs = results["jacobian_cond"], results["leg_cond"]
    k, i = int(np.argmax(jacobian)), np.unravel_index(int(np.argmax(legs)), legs.shape)
    text = (f"<p>The singularity measure (docs/method.md): the normalised condition number of the Jacobian "
            f"J (1 when isotropic, infinite when singular) and of each leg's Hooke-joint system; a pose is "
            f"singular above <code>limits.singularity_condition</code> = {threshold:g}. Largest along the "
            f"motion: J {jacobian[k]:.4g} at t = {t[k]:.4g} s; leg {_e(robot.legs[i[1]])} "
            f"{legs[i]:.4g} at t = {t[i[0]]:.4g} s.</p>")
    figure = new_figure(_WIDTH, 4.5)
    ax = figure.subplots()
    ax.plot(t, jacobian, color="black", linewidth=1.8, label="Jacobian $J$")
    for j, leg in enumerate(robot.legs):
        ax.plot(t, legs[:, j], color=plots.leg_colour(j), linewidth=1.2, linestyle="--", label=f"leg {leg}")
    top = max(float(jacobian.max()), float(legs.max()))
    if top > threshold / 100:  # the threshold in view only when the motion comes near it
        ax.axhline(threshold, color="#b00020", linewidth=1.2, label="singularity_condition")
    log = top > 10.0  # a log scale only when the measure spans decades
    if log:
        ax.set_yscale("log")
    else:
        ax.set_ylim(1.0 - 0.02 * (top - 1.0), top + 0.08 * (top - 1.0) + 1e-3)
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel("time $t$ (s)")
    ax.set_ylabel("singularity measure" + (" (log scale)" if log else ""))
    ax.set_title("Singularity measure along the motion")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="best", fontsize="small", ncol=2)
    return text + _img(png_bytes(figure, None), "singularity measures against time")


def _workspace_slice(robot, limits, results):
    """Slices of the workspace map through the motion (:func:`slice_axes`)."""
    names, kinds = robot.coordinates, robot.joint_types
    ws, axes, across, plane, bounds = workspace_slices(robot, limits, results)
    units = [_UNITS[kind][0] for kind in kinds]
    checked = ", ".join(f"<code>limits.{key}</code>" for key, value in bounds.items() if value is not None)
    reachable, condition, _ = _slices(ws, across)
    figure = _slice_figure(robot, ws, results, units, across, plane)
    rows = "".join(f'<tr><td class="num">{_e(names[across])} = {value:.4g} {units[across]}</td>'
                   f'<td class="num">{100 * reachable[s].mean():.1f} %</td>'
                   f'<td class="num">{_largest(condition[s][reachable[s]])}</td></tr>'
                   for s, value in enumerate(axes[across]))
    held = [j for j in range(len(names)) if j != across and j not in plane]
    fixed = ("; " + ", ".join(f"{_e(names[j])} = {axes[j][0]:.4g} {units[j]}" for j in held)
             + ", their mean over the motion") if held else ""
    return (f"<p>Slices of the workspace (<code>paradyn.workspace_map</code>) in the plane of "
            f"{_e(names[plane[0]])} and {_e(names[plane[1]])}, at the smallest, mean and largest "
            f"{_e(names[across])} of the motion, around the motion's mean of the others{fixed}; "
            f"{SLICE_POINTS} × {SLICE_POINTS} poses each. A pose is reachable when "
            "the legs can take it, it is not singular and within the joint limits "
            f"({checked or 'none set'}; not the actuator forces). The motion is drawn projected on each "
            "slice, with the workspace's boundary and, where det J changes sign, the singular locus "
            "det J = 0 (the measure is infinite there; a grid passes beside it).</p>"
            "<table><tr><th>slice</th><th>reachable</th><th>largest measure of J there</th></tr>"
            f"{rows}</table>" + _img(png_bytes(figure, None), "workspace slices through the motion"))


def workspace_slices(robot, limits, results):
    """The report's workspace slices through the motion: the map of
    :func:`slice_axes`' grid, its plane widened (by 1.6, :data:`SLICE_WIDENINGS`
    times at most) while the reachable region reaches its edge.

    Returns
    -------
    ws, axes, across, plane, bounds
        The map, its grid, the slice and plane coordinates, the joint limits checked.
    """
    axes, across, plane = slice_axes(robot, results)
    bounds = {key: getattr(limits, key) for key in BOUNDS if key != "force_max"}
    for _ in range(SLICE_WIDENINGS + 1):
        ws = workspace_map(robot, *axes, statics=False, slice_along=robot.coordinates[across], **bounds)
        edges = [np.take(ws.reachable, [0, -1], axis=j).any() for j in plane]
        if not any(edges):
            break
        axes = list(axes)
        for j, edge in zip(plane, edges):
            if edge:
                middle, half = (axes[j][0] + axes[j][-1]) / 2, (axes[j][-1] - axes[j][0]) / 2
                axes[j] = np.linspace(middle - 1.6 * half, middle + 1.6 * half, len(axes[j]))
        axes = tuple(axes)
    return ws, axes, across, plane, bounds


def _slices(ws, across):
    """reachable, jacobian_cond and jacobian_det of `ws` as (slices, plane 0, plane 1) arrays."""
    shape = (len(ws.axes[across]), *(len(ws.axes[j]) for j in ws.plane))
    return tuple(np.moveaxis(values, across, 0).reshape(shape)
                 for values in (ws.reachable, ws.jacobian_cond, ws.jacobian_det))


def _largest(values):
    return f"{float(values.max()):.4g}" if values.size else "—"


def _slice_figure(robot, ws, results, units, across, plane):
    from matplotlib.colors import LogNorm, Normalize

    names = robot.coordinates
    first, second = plane
    reachable_slices, condition, determinant = _slices(ws, across)
    figure = new_figure(3.6 * len(ws.axes[across]) + 1.6, 4.4)
    axes = figure.subplots(1, len(ws.axes[across]), sharex=True, sharey=True, squeeze=False)[0]
    reachable = condition[reachable_slices & np.isfinite(condition)]
    low, top = (float(reachable.min()), float(reachable.max())) if reachable.size else (1.0, 10.0)
    top = min(top, 1e3)  # beyond, the pose is near singular: the colour saturates
    norm = LogNorm(vmin=low, vmax=top) if top > 10 * low else Normalize(vmin=low, vmax=max(top, low + 1e-3))
    mesh = None
    for s, ax in enumerate(axes):
        ax.set_facecolor("0.85")
        inside = reachable_slices[s]
        shown = np.ma.masked_where(~inside | ~np.isfinite(condition[s]), condition[s])
        mesh = ax.pcolormesh(ws.axes[first], ws.axes[second], shown.T, cmap="viridis", norm=norm, shading="nearest",
                             rasterized=True)
        if inside.any() and not inside.all():
            ax.contour(ws.axes[first], ws.axes[second], inside.T.astype(float), levels=[0.5], colors="black",
                       linewidths=1.4)
        det = determinant[s]
        if np.nanmin(det) < 0 < np.nanmax(det):
            ax.contour(ws.axes[first], ws.axes[second], det.T, levels=[0.0], colors="#D62728", linewidths=1.4,
                       linestyles="dashed")
        ax.plot(results["q"][:, first], results["q"][:, second], color="white", linewidth=2.6)
        ax.plot(results["q"][:, first], results["q"][:, second], color="#D55E00", linewidth=1.4)
        ax.set_title(f"{names[across]} = {ws.axes[across][s]:.4g} {units[across]}", fontsize="medium")
        ax.set_xlabel(f"{names[first]} ({units[first]})")
        ax.label_outer()
    axes[0].set_ylabel(f"{names[second]} ({units[second]})")
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color="#D55E00", linewidth=1.4, label="the motion (projected)"),
               Line2D([], [], color="black", linewidth=1.4, label="workspace boundary"),
               Line2D([], [], color="#D62728", linewidth=1.4, linestyle="--", label=r"$\det J = 0$ (singular)")]
    figure.legend(handles=handles, loc="outside lower center", ncols=3, fontsize="small", frameon=False)
    figure.colorbar(mesh, ax=list(axes), label="singularity measure of $J$\n(grey: not reachable)", shrink=0.9)
    return figure


def _verification_png(results, reactions):
    figure = new_figure(_WIDTH, 8.0)
    power_ax, ne_ax, methods_ax = figure.subplots(3, 1, sharex=True)
    t = results["t"]
    power_ax.plot(t, _power_residual(results), color="black", linewidth=1.2)
    power_ax.set_ylabel("residual (W)")
    power_ax.set_title("Power balance: mechanical power − Σ actuator powers")
    ne_ax.plot(t, reactions["newton_euler_residual"], color="black", linewidth=1.2)
    ne_ax.set_ylabel("residual (N, N m)")
    ne_ax.set_title("Newton–Euler residual: largest over every body's equations")
    difference = _methods_difference(results, reactions)
    for i, leg in enumerate(results.legs):
        methods_ax.plot(t, difference[:, i], color=plots.leg_colour(i), linewidth=1.2, label=f"actuator {leg}")
    methods_ax.set_ylabel("difference (N)")
    methods_ax.set_title("Force by virtual powers − force by Newton–Euler")
    methods_ax.legend(loc="best", fontsize="small", ncol=2 if len(results.legs) > 3 else 1)
    for ax in (power_ax, ne_ax, methods_ax):
        ax.set_xlim(t[0], t[-1])
        ax.set_xlabel("time $t$ (s)")
        ax.grid(True, alpha=0.3)
    return png_bytes(figure, None)


def _verification(results, reactions):
    checks = verification(results, reactions)
    labels = {
        "power_balance": ("power balance: max |mechanical power − Σ p_i|", "W", "peak |p_i|"),
        "newton_euler": ("Newton–Euler residual: max over the run", "N, N m", "peak |f_i|"),
        "methods": ("agreement of the methods: max |f_i (virtual powers) − f_i (Newton–Euler)|", "N",
                    "peak |f_i|"),
    }
    rows = []
    for name, (absolute, scale, relative) in checks.items():
        what, unit, against = labels[name]
        passed = relative < VERIFICATION_TOLERANCE
        verdict = '<span class="ok">passed</span>' if passed else '<span class="failed">FAILED</span>'
        rows.append(f"<tr><td>{_e(what)}</td><td class=\"num\">{absolute:.3e} {_e(unit)}</td>"
                    f'<td class="num">{_e(against)} = {scale:.4g}</td><td class="num">{relative:.3e}</td>'
                    f"<td>{verdict}</td></tr>")
    return (f"<p>Three independent checks of the numbers above; each passes when its relative size is "
            f"below {VERIFICATION_TOLERANCE:g}.</p>"
            "<table><tr><th>check</th><th>largest</th><th>relative to</th><th>relative</th>"
            f"<th>result</th></tr>{''.join(rows)}</table>"
            + _img(_verification_png(results, reactions), "residuals of the three checks against time"))


def _answer(robot, limits, broken, results, force_png):
    """What the report finds, first: the limits honoured or the first sample
    and leg past one (`broken`, :func:`_limits_broken`), the worst singularity
    measure, each actuator's peak force, power and stroke range, and the forces' plot."""
    if not limits.checked:
        verdict = "<p>The config sets no joint limit: none is checked.</p>"
    else:
        verdict = _violations(broken, "Every sample is within the joint limits the config sets.")
    measure = np.maximum(results["jacobian_cond"], results["leg_cond"].max(axis=1))
    k = int(np.argmax(measure))
    rows = "".join(
        f"<tr><td>{_e(leg)}</td><td class=\"num\">{np.abs(results['force'][:, i]).max():.2f}</td>"
        f"<td class=\"num\">{np.abs(results['power'][:, i]).max():.3f}</td>"
        f"<td class=\"num\">{results['stroke'][:, i].min():.4f} … {results['stroke'][:, i].max():.4f}</td></tr>"
        for i, leg in enumerate(robot.legs))
    return (verdict
            + f"<p>Largest singularity measure {measure[k]:.4g} at t = {results['t'][k]:.3f} s (singular above "
            f"{robot.model.singularity_condition:g}; 1 is isotropic).</p>"
            f"<table><tr><th>actuator</th><th>peak |force| ({actuator_unit(robot.actuator_joints, 'force')})</th>"
            f"<th>peak |power| (W)</th><th>stroke range ({actuator_unit(robot.actuator_joints, 'stroke')})</th></tr>"
            f"{rows}</table>" + _img(force_png, "actuator forces"))


def _peaks_table(results):
    t = results["t"]
    rows = []
    for key, label, unit, digits in (("force", "peak |force|", "N", 2), ("power", "peak |power|", "W", 3),
                                     ("stroke_rate", "peak |stroke rate|", "m/s", 4),
                                     ("stroke_accel", "peak |stroke acceleration|", "m/s²", 4)):
        peaks = np.argmax(np.abs(results[key]), axis=0)
        cells = "".join(f'<td class="num">{abs(results[key][k, i]):.{digits}f} at {t[k]:.3f} s</td>'
                        for i, k in enumerate(peaks))
        rows.append(f"<tr><td>{label} ({unit})</td>{cells}</tr>")
    for key, unit, digits in (("force", "N", 2), ("stroke", "m", 4)):
        cells = "".join(f'<td class="num">{low:.{digits}f} … {high:.{digits}f}</td>'
                        for low, high in zip(results[key].min(axis=0), results[key].max(axis=0)))
        rows.append(f"<tr><td>{key} range ({unit})</td>{cells}</tr>")
    return ("<table><tr><th>actuator</th>" + "".join(f"<th>{_e(leg)}</th>" for leg in results.legs) + "</tr>"
            + "".join(rows) + "</table>")


def _reaction_peaks_tables(robot, reactions):
    """Peak magnitude of each joint reaction of ``reactions.csv``: the legs' by leg, the chain's by joint."""
    t = reactions["t"]
    peak_force = float(np.max(np.abs(reactions["force"])))

    def peak(magnitude):
        k = int(np.argmax(magnitude))
        return f'<td class="num">{magnitude[k]:.2f} at {t[k]:.3f} s</td>'

    leg_rows, chain_rows, meanings, chain_peaks = [], [], {}, []
    for key in reaction_keys(robot.is_paper):
        shape, unit, meaning = REACTIONS[key]
        magnitude = np.linalg.norm(reactions[key], axis=-1)
        label = f"<td><code>{_e(key)}</code> ({_e(unit)})</td>"
        meanings[key] = meaning
        if shape.startswith("(leg,"):
            leg_rows.append(f"<tr>{label}{''.join(peak(magnitude[:, i]) for i in range(magnitude.shape[1]))}</tr>")
            continue
        chain_peaks.append(float(magnitude.max()))
        if shape.startswith("(coordinate,"):
            chain_rows += [f"<tr><td><code>{_e(key)}</code> at joint {_e(name)} ({_e(unit)})</td>"
                           f"{peak(magnitude[:, j])}</tr>" for j, name in enumerate(reactions.coordinates)]
        else:  # one joint, by its name in the paper
            chain_rows.append(f"<tr>{label}{peak(magnitude)}</tr>")
    legs = "".join(f"<th>leg {_e(leg)}</th>" for leg in reactions.legs)
    text = ("<p>Peak magnitude of each reaction at the legs' joints:</p>"
            f"<table><tr><th>reaction</th>{legs}</tr>{''.join(leg_rows)}</table>")
    if max(chain_peaks) <= VERIFICATION_TOLERANCE * peak_force:
        text += ("<p>Every reaction at the passive chain's joints is zero along the motion (below "
                 f"{VERIFICATION_TOLERANCE:g} of the peak actuator force): the chain constrains nothing, it "
                 "parametrises the platform's pose.</p>")
    else:
        text += ("<p>Peak magnitude of each reaction at the passive chain's joints:</p>"
                 f"<table><tr><th>reaction</th><th>peak</th></tr>{''.join(chain_rows)}</table>")
    listed = "".join(f"<li><code>{_e(key)}</code>: {_text(meaning)}</li>" for key, meaning in meanings.items())
    return text + f'<ul class="note">{listed}</ul>'


def _limits_broken(robot, limits, results):
    """The lines of the core's limit report of the motion (as ``on_limit = "warn"``); none without a limit."""
    if not limits.checked:
        return []
    warn = dataclasses.replace(limits, on_limit="warn")
    checked = robot.evaluate(results["q"], results["qd"], results["qdd"], t=results["t"], limits=warn,
                             outputs=("force",))
    monitor = LimitMonitor(warn, robot.legs)
    monitor.update(checked)
    return monitor.report()


def _violations(broken, none):
    """The lines of `broken`, each flagged, or the sentence `none`."""
    if not broken:
        return f'<p class="ok">{_e(none)}</p>'
    return "<ul>" + "".join(f'<li class="failed">{_e(line)}</li>' for line in broken) + "</ul>"


def _limits_text(limits, broken):
    """The config's limits and the samples past each (`broken`, :func:`_limits_broken`)."""
    active = {name: getattr(limits, name) for name in BOUNDS if getattr(limits, name) is not None}
    if not active:
        return "<p>The config sets no joint limit (<code>[limits]</code>).</p>"
    listed = "".join(f"<li><code>limits.{_e(name)}</code> = {value:g}</li>" for name, value in active.items())
    return (f"<p>Limits set by the config, checked at every sample by the core:</p><ul>{listed}</ul>"
            + _violations(broken, "No sample passes a limit."))


def _section(heading, body):
    anchor = "-".join(word.lower() for word in heading.split() if word.isalpha())
    return f'<section id="{_e(anchor)}"><h2>{_e(heading)}</h2>\n{body}\n</section>'


def _img(png, alt):
    return f'<img alt="{_e(alt)}" src="data:image/png;base64,{_b64(png)}">'


def _b64(data):
    return base64.b64encode(data).decode("ascii")


def _e(text):
    return html.escape(str(text))


def _text(text):
    """`text` as HTML, its backticked spans as code."""
    return re.sub(r"`([^`]*)`", r"<code>\1</code>", _e(text))


def _value(value):
    """A parameter's value as text: a number, a vector or a 3x3 matrix."""
    array = np.asarray(value, dtype=float)
    if array.ndim == 0:
        return f"{float(array):.6g}"
    if array.ndim == 1:
        return "[" + ", ".join(f"{v:.6g}" for v in array) + "]"
    return "[" + "; ".join(", ".join(f"{v:.6g}" for v in row) for row in array) + "]"
