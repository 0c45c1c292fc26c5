"""The report's interactive 3-D animation: the robot as ``draw`` draws it
(:func:`paradyn.viz.drawing.scene`), along its motion, in plotly.

plotly because it is the field's library for interactive figures that
live in one HTML file: its JavaScript is inlined (no network), the scene
turns and zooms with the mouse, and its animation frames come with a time
slider and a play button of its own. Legs are coloured by their actuator
force on ``draw``'s scale (blue pulls, red pushes).
"""

from __future__ import annotations

import numpy as np

from ..robot import ACTUATOR_UNITS
from .drawing import FORCE_COLORMAP, animation_frames, force_norm, scene

FRAMES = 60
"""Samples of the motion the animation shows, evenly spaced."""


def plotly_available() -> bool:
    """Whether plotly is installed (``paradyn[view]``)."""
    import importlib.util

    return importlib.util.find_spec("plotly") is not None


def _rgb(rgba):
    return "rgb({:.0f}, {:.0f}, {:.0f})".format(*(255 * np.asarray(rgba[:3])))


def _traces(robot, results, index, colours, norm):
    """The plotly traces of the robot at sample `index`: base, platform, legs, joints."""
    import plotly.graph_objects as go

    drawn = scene(robot, results, index)

    def closed(points):
        return np.vstack([points, points[:1]])

    def line(points, colour, width, name):
        x, y, z = np.asarray(points).T
        return go.Scatter3d(x=x, y=y, z=z, mode="lines", line={"color": colour, "width": width}, name=name,
                            showlegend=False, hoverinfo="name")

    traces = [line(closed(drawn.base), "rgb(140, 140, 140)", 4, "base"),
              line(closed(drawn.platform), "rgb(90, 90, 110)", 6, "platform")]
    for i, leg in enumerate(drawn.legs):
        colour = _rgb(colours(norm(results["force"][index, i])))
        force = results["force"][index, i]
        for body, points in leg.segments:
            traces.append(line(points, colour, 9 if body != "piston" else 6,
                               f"leg {leg.name} {body}: {force:.1f} {ACTUATOR_UNITS[robot.actuator_joints[i]]['force']}"))
        if leg.rail is not None:
            traces.append(line(leg.rail, "rgb(160, 160, 160)", 3, f"leg {leg.name} rail"))
    if drawn.chain is not None:
        traces.append(line(drawn.chain, "rgb(30, 30, 30)", 5, "passive chain"))
    joints = np.array(list(drawn.joints.values()))
    traces.append(go.Scatter3d(x=joints[:, 0], y=joints[:, 1], z=joints[:, 2], mode="markers",
                               marker={"size": 3, "color": "rgb(20, 20, 20)"}, text=list(drawn.joints),
                               hoverinfo="text", showlegend=False, name="joints"))
    return traces


def animation_html(robot, results, *, frames=FRAMES, element_id="robot-animation"):
    """A ``<div>`` with the animation and plotly's JavaScript inlined, for the report."""
    import plotly.graph_objects as go
    from matplotlib import colormaps

    colours, norm = colormaps[FORCE_COLORMAP], force_norm(results)
    t = results["t"]
    indices = animation_frames(len(t), frames)
    names = [f"{t[k]:.3f}" for k in indices]
    figure = go.Figure(data=_traces(robot, results, indices[0], colours, norm),
                       frames=[go.Frame(data=_traces(robot, results, k, colours, norm), name=name)
                               for k, name in zip(indices, names)])
    step = {"mode": "immediate", "frame": {"duration": 0, "redraw": True}, "transition": {"duration": 0}}
    play = {"frame": {"duration": 1000.0 * (t[-1] - t[0]) / max(len(indices), 1), "redraw": True},
            "fromcurrent": True, "transition": {"duration": 0}}
    figure.update_layout(
        scene={"aspectmode": "data", "xaxis_title": "x (m)", "yaxis_title": "y (m)", "zaxis_title": "z (m)",
               "camera": {"eye": {"x": 1.4, "y": -1.8, "z": 0.9}}},
        margin={"l": 0, "r": 0, "t": 10, "b": 0}, height=620, uirevision="robot",
        updatemenus=[{"type": "buttons", "x": 0.02, "y": 0.02, "xanchor": "left", "yanchor": "bottom",
                      "buttons": [{"label": "Play", "method": "animate", "args": [None, play]},
                                  {"label": "Pause", "method": "animate", "args": [[None], step]}]}],
        sliders=[{"x": 0.18, "len": 0.8, "y": 0.02, "yanchor": "bottom",
                  "currentvalue": {"prefix": "t = ", "suffix": " s"},
                  "steps": [{"label": name, "method": "animate", "args": [[name], step]} for name in names]}])
    return figure.to_html(full_html=False, include_plotlyjs=True, div_id=element_id,
                          config={"displaylogo": False, "responsive": True})
