"""``parameters.csv`` of ``paradyn identify``: the base parameters found and
the physically consistent standard set.

Columns ``kind, parameter, config, identified, sigma, relative_sigma``; one
row per base parameter (``kind`` = ``base``, ``parameter`` its combination
of standard parameters, ``sigma`` its standard deviation and
``relative_sigma`` = ``sigma / |identified|``), then one per standard
parameter (``kind`` = ``standard``, the consistent set; ``sigma`` and
``relative_sigma`` empty: a standard parameter alone is not identified).
SI units; numbers are the shortest text that reads back to the same double.
"""

import csv

import numpy as np

from .atomic import atomic_write

COLUMNS = ("kind", "parameter", "config", "identified", "sigma", "relative_sigma")


def _number(value):
    return repr(float(value))


def write_parameters_csv(path, identification):
    """Write `identification`'s parameters (module docstring), whole or not at all; return `path`."""
    result = identification
    with atomic_write(path, encoding="utf-8", newline="") as file:
        writer = csv.writer(file, lineterminator="\n")
        writer.writerow(COLUMNS)
        for b, name in enumerate(result.base.descriptions):
            value, sigma = result.base_values[b], result.base_sigma[b]
            relative = sigma / abs(value) if value != 0.0 else np.inf
            writer.writerow(("base", name, _number(result.base_config[b]), _number(value), _number(sigma),
                             _number(relative)))
        for name, config, value in zip(result.base.names, result.standard_config, result.standard):
            writer.writerow(("standard", name, _number(config), _number(value), "", ""))
    return path
