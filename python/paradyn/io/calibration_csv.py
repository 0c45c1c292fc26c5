"""The tables of ``paradyn calibrate``, each written whole or not at all.

- ``parameters.csv``: ``parameter, unit, nominal, calibrated, sigma,
  status``; one row per geometric parameter (docs/calibration.md names
  them), ``status`` ``calibrated`` or ``held`` (redundant with the choice of
  frames or with the others: at its nominal value, ``sigma`` empty).
- ``residuals.csv``: ``pose`` and, for each measured quantity (``stroke_X``,
  the coordinates by name, ``target_x``...), ``NAME_before`` (the config's
  geometry, the poses fitted to it alone) and ``NAME_after`` (calibrated):
  measured less modelled, m or rad.
- ``accuracy.csv``: ``pose, position_config, position_calibrated`` (m) and,
  when the pose is measured in the coordinates, ``orientation_config,
  orientation_calibrated`` (rad): the forward kinematics' error at each
  validation pose.

Numbers are the shortest text that reads back to the same double.
"""

import csv

import numpy as np

from .atomic import atomic_write
from .results_csv import write_number_table

PARAMETER_COLUMNS = ("parameter", "unit", "nominal", "calibrated", "sigma", "status")


def write_calibration_parameters(path, calibration):
    """Write ``parameters.csv`` (module docstring); return `path`."""
    geometry = calibration.geometry
    with atomic_write(path, encoding="utf-8", newline="") as file:
        writer = csv.writer(file, lineterminator="\n")
        writer.writerow(PARAMETER_COLUMNS)
        for name, unit, nominal, value, sigma, identified in zip(geometry.names, geometry.units, geometry.nominal,
                                                                 calibration.values, calibration.sigma,
                                                                 calibration.identified):
            writer.writerow((name, unit, repr(float(nominal)), repr(float(value)),
                             repr(float(sigma)) if identified else "", "calibrated" if identified else "held"))
    return path


def write_residuals(path, calibration, robot):
    """Write ``residuals.csv`` (module docstring); return `path`."""
    groups = ([f"stroke_{leg}" for leg in robot.legs], list(robot.coordinates), ["target_x", "target_y", "target_z"])
    names, columns = ["pose"], [np.arange(len(calibration.q), dtype=np.float64)]
    for group, before, after in zip(groups, calibration.before, calibration.after):
        if before is None:
            continue
        for j, name in enumerate(group):
            names += [f"{name}_before", f"{name}_after"]
            columns += [before[:, j], after[:, j]]
    write_number_table(path, names, np.column_stack(columns))
    return path


def write_accuracy(path, accuracy):
    """Write ``accuracy.csv`` (module docstring); return `path`."""
    names = ["pose", "position_config", "position_calibrated"]
    columns = [np.arange(len(accuracy.position), dtype=np.float64), accuracy.position[:, 0], accuracy.position[:, 1]]
    if accuracy.orientation is not None:
        names += ["orientation_config", "orientation_calibrated"]
        columns += [accuracy.orientation[:, 0], accuracy.orientation[:, 1]]
    write_number_table(path, names, np.column_stack(columns))
    return path
