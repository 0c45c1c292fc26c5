"""Reading a CSV file of numbers: its header, its rows, and each cell as a
finite float, with one-line errors naming the file, the line and the column.

Shared by the readers of motions (:mod:`paradyn.io.motion_csv`), results
(:mod:`paradyn.io.results_csv`) and measurements (:mod:`paradyn.identify`,
:mod:`paradyn.calibrate`), so that a malformed file gives the same messages
in all.
"""

import codecs
import csv
import math
import os
import pathlib
from dataclasses import dataclass

import numpy as np

from ..errors import MotionError


@dataclass(frozen=True)
class CsvTable:
    """The non-blank lines of a CSV file, split into cells.

    Attributes
    ----------
    label : str
        The file's path as given, which messages start with.
    header_line : int
        Line number (from 1) of the header.
    header : list of str
        The header's cells, as read.
    rows : list of (int, list of str)
        Line number and cells of each row after the header.
    """

    label: str
    header_line: int
    header: list
    rows: list


def read_csv_table(path):
    """Read the lines of a UTF-8 CSV file, blank lines left out.

    A UTF-8 byte-order mark and LF, CRLF or CR line ends are accepted; line
    numbers count every line, blank ones included.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    CsvTable

    Raises
    ------
    MotionError
        One line naming the file (and line): unreadable, binary, not UTF-8,
        malformed CSV, or empty.
    """
    label = os.fspath(path)
    lines = _read_lines(pathlib.Path(path), label)
    rows = [
        (number, row) for number, row in _csv_rows(lines, label)
        if any(cell.strip() for cell in row)
    ]
    if not rows:
        raise MotionError(f"{label}: empty file")
    (header_line, header), *rest = rows
    return CsvTable(label, header_line, header, rest)


def column_values(table, names):
    """The finite numbers of the columns `names` of every row of `table`,
    shape (rows, len(names)); a MotionError naming the line (and column) of
    a row of the wrong length or a cell that is not a finite number. The
    header's cells are taken stripped; `names` must all be among them."""
    header = [cell.strip() for cell in table.header]
    columns = {name: j for j, name in enumerate(header)}
    values = np.empty((len(table.rows), len(names)))
    for i, (number, row) in enumerate(table.rows):
        if len(row) != len(header):
            raise MotionError(f"{table.label}: line {number}: expected {len(header)} values, got {len(row)}")
        for c, name in enumerate(names):
            values[i, c] = parse_cell(row[columns[name]], f"{table.label}: line {number}, column {name}")
    return values


def _read_lines(path, label):
    """Return the lines of a UTF-8 text file (BOM dropped), or raise MotionError."""
    try:
        data = path.read_bytes()
    except OSError as err:
        raise MotionError(f"{label}: cannot read: {err.strerror or err}") from None
    if b"\0" in data:
        raise MotionError(f"{label}: binary content, not a CSV text file")
    body = data.removeprefix(codecs.BOM_UTF8)
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as err:
        offset = len(data) - len(body) + err.start
        raise MotionError(
            f"{label}: not UTF-8 text (byte 0x{data[offset]:02x} at offset {offset})"
        ) from None
    # splitlines() handles LF, CRLF and CR, and keeps line numbers exact.
    return text.splitlines()


def _csv_rows(lines, label):
    """Yield (line number, cells) for each line, numbering from 1."""
    for number, line in enumerate(lines, start=1):
        try:
            yield number, next(csv.reader([line], skipinitialspace=True), [])
        except csv.Error as err:
            raise MotionError(f"{label}: line {number}: {err}") from None


def is_number(text):
    """Whether `text` reads as a float (``"1e3"``, ``" nan"``...)."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def parse_cell(text, where):
    """The finite number in a CSV cell.

    Parameters
    ----------
    text : str
        The cell; surrounding blanks are ignored.
    where : str
        The start of the message, e.g. ``"motion.csv: line 7, column z"``.

    Returns
    -------
    float

    Raises
    ------
    MotionError
        ``<where>: empty cell``, ``<where>: not a number: '...'`` or
        ``<where>: not finite: 'nan'``.
    """
    text = text.strip()
    if not text:
        raise MotionError(f"{where}: empty cell")
    try:
        value = float(text)
    except ValueError:
        raise MotionError(f"{where}: not a number: {_quoted(text)}") from None
    if not math.isfinite(value):  # float() made it a real number
        raise MotionError(f"{where}: not finite: {_quoted(text)}")
    return value


def _quoted(text):
    return repr(text if len(text) <= 40 else text[:37] + "...")
