"""Peak actuator power against platform mass and platform edge.

Runs the paper's robot over a grid of platform masses m4 and edges l, each
following the paper's motion (eq. 5), and draws the largest |power| any
actuator needs as a contour plot:

    python examples/design_study.py design_study.png

A heavier platform needs more power; a wider one moves its ball joints
further from the axis of the tilts, and changes the legs' geometry (the
default base radius l0 follows l).
"""

import sys

import numpy as np
from matplotlib.figure import Figure

import paradyn

MASSES = np.linspace(2.0, 12.0, 11)  # m4, kg
EDGES = np.linspace(0.5, 1.0, 11)  # l, m
TIMES = np.linspace(0.0, 3.0, 301)  # s, the paper's sampling


def peak_power(platform_mass, platform_edge):
    """Largest |actuator power| (W) over the paper's motion, any actuator."""
    robot = paradyn.Robot(platform_mass=platform_mass, platform_edge=platform_edge)
    motion = paradyn.cosine_motion(TIMES, home_height=robot.home_height)
    return float(np.abs(robot.run(motion, threads=1).power).max())


def main(out):
    peaks = np.array([[peak_power(mass, edge) for mass in MASSES] for edge in EDGES])
    figure = Figure(figsize=(7.0, 5.2), dpi=120, layout="constrained")
    ax = figure.subplots()
    filled = ax.contourf(MASSES, EDGES, peaks, levels=12, cmap="viridis")
    lines = ax.contour(MASSES, EDGES, peaks, levels=filled.levels[::2], colors="white", linewidths=0.8)
    ax.clabel(lines, fmt="%.0f W", fontsize="small")
    ax.plot(5.0, 0.75, marker="*", markersize=15, color="white", markeredgecolor="black", linestyle="",
            label="the paper's robot (m4 = 5 kg, l = 0.75 m)")
    figure.colorbar(filled, ax=ax, label="peak actuator power |p32| (W)")
    ax.set_xlabel("platform mass $m_4$ (kg)")
    ax.set_ylabel("platform edge $l$ (m)")
    ax.set_title("Peak actuator power over the motion of eq. (5)")
    ax.legend(loc="upper left", fontsize="small")
    figure.savefig(out)
    paper = peaks[np.argmin(abs(EDGES - 0.75)), np.argmin(abs(MASSES - 5.0))]
    print(f"peak power: {peaks.min():.2f} .. {peaks.max():.2f} W over {peaks.size} designs; "
          f"the paper's robot: {paper:.2f} W")
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python examples/design_study.py OUT.png")
    main(sys.argv[1])
