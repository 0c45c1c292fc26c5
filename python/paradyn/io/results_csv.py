"""Results as CSV files: ``results.csv``, one row per sample and one column
per scalar, and ``reactions.csv``, the joint reactions of Newton-Euler.

The columns of the paper's robot, in this order (SI units; legs A, B, C);
another member's are the same with its coordinates and legs by name
(:func:`result_sources`):

==========================================  =================  =======================
column                                      unit               meaning
==========================================  =================  =======================
``t``                                       s                  time
``z, alpha1, alpha2``                       m, rad, rad        platform pose ``q``
``z_dot, alpha1_dot, alpha2_dot``           m/s, rad/s         its rates ``qd``
``z_ddot, alpha1_ddot, alpha2_ddot``        m/s^2, rad/s^2     its accelerations ``qdd``
``lambda_D``                                m                  passive leg's stroke
then for X in A, B, C:
``stroke_X``                                m                  actuator stroke ``lambda32``
``stroke_rate_X``                           m/s                ``v32``
``stroke_accel_X``                          m/s^2              ``gamma32``
``phi10_X, phi21_X``                        rad                base Hooke joint angles
``force_X``                                 N                  actuator force ``f32``
``power_X``                                 W                  actuator power ``p32``
==========================================  =================  =======================

When the config sets an actuator's friction, ``friction_X`` (N), its share
of ``force_X``, follows ``force_X``.

Numbers are written as the shortest text that reads back to the same double
(C++ ``std::to_chars``), so a file read back holds exactly the values
computed. ``paradyn run`` adds the column ``jacobian_cond`` (the Jacobian's
condition number), ``limit_violated`` (0 or 1) with ``on_limit = "warn"``.
"""

import contextlib

import numpy as np

from .. import _core
from ..errors import MotionError
from ..schema import COORDINATES, LEGS
from .atomic import atomic_write
from .csv_table import parse_cell, read_csv_table

_PER_LEG = ("stroke", "stroke_rate", "stroke_accel", "phi10", "phi21", "force", "power")
_PER_LEG_WITH_FRICTION = ("stroke", "stroke_rate", "stroke_accel", "phi10", "phi21", "force", "friction", "power")
_LEG_REACTIONS = ("ball_force", "prismatic_force", "prismatic_moment", "hooke_force", "hooke_moment")
_PAPER_CHAIN_REACTIONS = ("passive_prismatic_force", "passive_prismatic_moment",
                          "platform_hooke_force", "platform_hooke_moment")
_CHAIN_REACTIONS = ("chain_force", "chain_moment")


def result_sources(coordinates, legs, paper, friction=False):
    """The columns of a results file, each as (column, key in Results, index
    after the sample axis or None): ``t``, each coordinate, ``NAME_dot``,
    ``NAME_ddot``, the paper's ``lambda_D``, then for each leg X
    ``stroke_X, stroke_rate_X, stroke_accel_X, phi10_X, phi21_X, force_X``,
    with friction ``friction_X``, and ``power_X``.

    Parameters
    ----------
    coordinates, legs : sequence of str
        The robot's coordinates and legs, in order.
    paper : bool
        Whether it is the paper's robot (which has ``lambda_D``).
    friction : bool
        Whether its actuators have friction (``Robot.has_friction``): the
        share of it in ``force_X`` is then ``friction_X``.
    """
    per_leg = _PER_LEG_WITH_FRICTION if friction else _PER_LEG
    return (
        ("t", "t", None),
        *((name, "q", j) for j, name in enumerate(coordinates)),
        *((f"{name}_dot", "qd", j) for j, name in enumerate(coordinates)),
        *((f"{name}_ddot", "qdd", j) for j, name in enumerate(coordinates)),
        *((("lambda_D", "lambda_D", None),) if paper else ()),
        *((f"{key}_{leg}", key, i) for i, leg in enumerate(legs) for key in per_leg),
    )


def reaction_keys(paper):
    """The reactions in ``reactions.csv``: those of each leg, then of the
    passive chain (the paper's leg D by its own names)."""
    return _LEG_REACTIONS + (_PAPER_CHAIN_REACTIONS if paper else _CHAIN_REACTIONS)


def reaction_sources(coordinates, legs, paper):
    """The columns of ``reactions.csv`` as (column, key, index): ``t``; for
    each leg X its five reactions (x, y, z components); the passive chain's
    (the paper's ``passive_prismatic_*``, ``platform_hooke_*``; for another
    member ``chain_force_NAME_*``, ``chain_moment_NAME_*`` per coordinate);
    then ``newton_euler_force_X``, the actuator forces by Newton-Euler."""
    chain = (
        ((f"{key}_{axis}", key, (j,)) for key in _PAPER_CHAIN_REACTIONS for j, axis in enumerate("xyz")) if paper
        else ((f"{key}_{name}_{axis}", key, (c, j)) for key in _CHAIN_REACTIONS
              for c, name in enumerate(coordinates) for j, axis in enumerate("xyz"))
    )
    return (
        ("t", "t", None),
        *((f"{key}_{leg}_{axis}", key, (i, j)) for i, leg in enumerate(legs) for key in _LEG_REACTIONS
          for j, axis in enumerate("xyz")),
        *chain,
        *((f"newton_euler_force_{leg}", "newton_euler_force", (i,)) for i, leg in enumerate(legs)),
    )


_PAPER_SOURCES = result_sources(COORDINATES, LEGS, True)
COLUMNS = tuple(name for name, _, _ in _PAPER_SOURCES)
"""The columns of the paper's robot's results file, in order."""

REACTION_COLUMNS = tuple(name for name, _, _ in reaction_sources(COORDINATES, LEGS, True))
"""The columns of the paper's robot's ``reactions.csv``."""


def results_table(results, sources=_PAPER_SOURCES, extra=()):
    """The columns `sources` (:func:`result_sources` or :func:`reaction_sources`)
    and the per-sample scalars `extra` (``jacobian_cond``, ``limit_violated``...)
    of `results` as one (N, columns) float64 table."""
    def column(key, index):
        values = results[key]
        return values if index is None else values[(slice(None), *np.atleast_1d(index))]

    return np.column_stack([np.asarray(column(key, index), dtype=np.float64)
                            for _, key, index in (*sources, *((name, name, None) for name in extra))])


def format_rows(table):
    """CSV rows of a float64 table as bytes: the shortest text of each double
    that reads back to the same bits."""
    return _core.format_csv_rows(np.ascontiguousarray(table, dtype=np.float64))


def write_number_table(path, names, table):
    """Write a header of `names` and the float64 `table` (N, len(names)) as
    CSV (:func:`format_rows`), whole or not at all."""
    with atomic_write(path, "wb") as file:
        file.write((",".join(names) + "\n").encode())
        file.write(format_rows(table))


def write_results_csv(path, results, sources=_PAPER_SOURCES, extra=()):
    """Write the scalar results of an evaluation to a CSV file, atomically.

    The file is written to a temporary file in the same folder, then moved
    onto `path`: a reader sees the old file or the complete new one, and on
    any error `path` is left as it was and no temporary file remains.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file; its folder must exist.
    results : Results or Mapping
        As returned by :meth:`paradyn.Robot.run`, each array with a leading
        axis of N samples.
    sources : tuple, optional
        The columns, as :func:`result_sources` gives them; default the
        paper's robot's :data:`COLUMNS`.
    extra : sequence of str, optional
        Per-sample scalars of `results` to add as columns.

    Raises
    ------
    OSError
        If the file cannot be written; ``filename`` is `path`.
    """
    # Gather every column first, so that a bad `results` fails before any file is opened.
    table = results_table(results, sources, extra)
    with atomic_write(path, "wb") as file:
        file.write(_header(sources, extra))
        file.write(format_rows(table))


def _header(sources, extra):
    return (",".join((*(name for name, _, _ in sources), *extra)) + "\n").encode()


@contextlib.contextmanager
def run_files(folder, layout, extra=(), reactions=False):
    """``results.csv`` (and, with `reactions`, ``reactions.csv``) of a run
    written chunk by chunk into `folder` (which must exist).

    Yields ``write(results)``, which appends the rows of one chunk (a
    Results-like mapping with the keys of `extra` too). Each file is moved
    into place, whole, when the block ends without an error; otherwise the
    files of an earlier run are left as they were.

    Parameters
    ----------
    folder : pathlib.Path
    layout : tuple
        ``(coordinates, legs, paper, friction)`` of the robot, as :func:`result_sources` takes them.
    extra : sequence of str
        Per-sample scalars to add to ``results.csv`` (``jacobian_cond``...).
    reactions : bool

    Raises
    ------
    OSError
        If a file cannot be written.
    """
    coordinates, legs, paper, friction = layout
    tables = [("results.csv", result_sources(coordinates, legs, paper, friction), tuple(extra))]
    if reactions:
        tables.append(("reactions.csv", reaction_sources(coordinates, legs, paper), ()))
    with contextlib.ExitStack() as stack:
        files = []
        for name, sources, columns in tables:
            file = stack.enter_context(atomic_write(folder / name, "wb"))
            file.write(_header(sources, columns))
            files.append((file, sources, columns))

        def write(results):
            for file, sources, columns in files:
                file.write(format_rows(results_table(results, sources, columns)))

        yield write


def read_results_csv(path):
    """Read a CSV file of results, such as one written by :func:`write_results_csv`.

    Parameters
    ----------
    path : str or os.PathLike
        A comma-separated UTF-8 file whose first row names the columns; any
        column names are accepted. Blank lines are skipped.

    Returns
    -------
    dict of str to ndarray
        One float64 array of shape (N,) per column, in the file's order.

    Raises
    ------
    MotionError
        One line naming the file and line: unreadable or empty file, a
        duplicated or empty column name, a row of the wrong length, or a
        cell that is not a finite number.
    """
    # The checks and messages of a malformed CSV file are those of a motion file.
    table = read_csv_table(path)
    label, rows = table.label, table.rows
    names = [cell.strip() for cell in table.header]
    if "" in names or len(set(names)) != len(names):
        raise MotionError(f"{label}: line {table.header_line}: empty or duplicated column name")
    values = np.empty((len(rows), len(names)))
    for k, (number, row) in enumerate(rows):
        if len(row) != len(names):
            raise MotionError(
                f"{label}: line {number}: expected {len(names)} values, got {len(row)}"
            )
        values[k] = [parse_cell(cell, f"{label}: line {number}, column {name}")
                     for name, cell in zip(names, row)]
    return {name: values[:, j].copy() for j, name in enumerate(names)}
