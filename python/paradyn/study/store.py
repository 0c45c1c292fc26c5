"""A study's results on disk: one row per design in a Parquet dataset,
written batch by batch as results arrive, each file whole or not at all.

The output folder holds ``study.json`` (which study it is: the study file's
fingerprint and the columns) and ``designs.parquet/``, a folder of Parquet
files, one per batch (``part-000000.parquet``...), which pyarrow and pandas
read as one table (``pyarrow.parquet.read_table(folder)``,
``pandas.read_parquet(folder)``). A run that is killed leaves every finished
batch readable and nothing else (a file being written has a hidden
temporary name until it is complete); ``--resume`` reads which designs are
done and evaluates the rest.
"""

from __future__ import annotations

import json
import pathlib
import re

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from ..errors import ParadynError
from ..io.atomic import atomic_path, atomic_write

MANIFEST = "study.json"
DESIGNS = "designs.parquet"
_PART = re.compile(r"part-(\d+)\.parquet")


def schema_of(columns, parameters, objectives) -> pa.Schema:
    """The Parquet schema of a study's rows (see :func:`paradyn.study.evaluate.evaluate_batch`)."""
    types = {"design": pa.int64(), "feasible": pa.bool_(), "status": pa.string(), "reason": pa.string()}
    types.update({name: pa.float64() for name in (*parameters, *objectives)})
    return pa.schema([(name, types[name]) for name in columns])


class Store:
    """The output folder of one study.

    Use :meth:`check` before anything is computed (it writes nothing), then
    :meth:`create`, then :meth:`append` each batch's rows.

    Parameters
    ----------
    folder : pathlib.Path
    fingerprint : str
        The study's (:attr:`paradyn.study.spec.Study.fingerprint`).
    schema : pyarrow.Schema
    """

    def __init__(self, folder, fingerprint, schema):
        self.folder = pathlib.Path(folder)
        self.parts = self.folder / DESIGNS
        self._fingerprint = fingerprint
        self._schema = schema
        self._next = 0

    def check(self, resume: bool, overwrite: bool = False):
        """Raise ParadynError, naming the folder, when it holds results this
        run must not add to: another study's, or with `resume` False an
        earlier run's of this one; with `overwrite`, a study's results are
        to be replaced (:meth:`clear`), anything else still refused."""
        manifest = self.folder / MANIFEST
        if overwrite and manifest.exists():
            return
        if not manifest.exists():
            if self._part_files():
                raise ParadynError(f"{self.folder}: holds {DESIGNS} without {MANIFEST}: not a study's output")
            return
        try:
            recorded = json.loads(manifest.read_text(encoding="utf-8"))
        except (OSError, ValueError) as error:
            raise ParadynError(f"{manifest}: cannot read: {error}") from None
        if recorded.get("fingerprint") != self._fingerprint or recorded.get("columns") != self._schema.names:
            raise ParadynError(f"{self.folder}: holds the results of another study (or of this study file "
                               "before its study or base config changed): --overwrite replaces them; or give "
                               "another --out")
        if not resume and self._part_files():
            raise ParadynError(f"{self.folder}: holds the results of an earlier run of this study: --resume "
                               "continues it, --overwrite starts again")

    def clear(self, outcome_files=()):
        """Remove an earlier study's results from the folder: its rows, its
        manifest and `outcome_files` (names); nothing else the folder holds."""
        for path in self._part_files():
            path.unlink()
        for leftover in self.parts.glob(".part-*") if self.parts.exists() else ():
            leftover.unlink()
        for name in (MANIFEST, *outcome_files):
            (self.folder / name).unlink(missing_ok=True)

    def create(self):
        """Create the folder and its manifest; remove what a killed run left half-written."""
        self.parts.mkdir(parents=True, exist_ok=True)
        for leftover in self.parts.glob(".part-*"):
            leftover.unlink()
        manifest = self.folder / MANIFEST
        if not manifest.exists():
            with atomic_write(manifest, encoding="utf-8") as file:
                json.dump({"fingerprint": self._fingerprint, "columns": self._schema.names}, file, indent=1)
                file.write("\n")
        numbers = [int(_PART.fullmatch(path.name)[1]) for path in self._part_files()]
        self._next = max(numbers, default=-1) + 1

    def append(self, columns: dict) -> pathlib.Path:
        """Write one batch's rows (column name -> array) as the next part file, whole or not at all."""
        table = pa.table({name: pa.array(columns[name], type=self._schema.field(name).type)
                          for name in self._schema.names}, schema=self._schema)
        path = self.parts / f"part-{self._next:06d}.parquet"
        with atomic_path(path) as temporary:
            pq.write_table(table, temporary)
        self._next += 1
        return path

    def read(self, columns=None) -> dict:
        """Every row written so far, by design: column name -> numpy array
        (``status`` and ``reason`` of str), sorted by ``design``."""
        names = list(columns or self._schema.names)
        files = self._part_files()
        if files:
            table = pa.concat_tables(pq.read_table(path, columns=names, schema=self._schema) for path in files)
        else:
            table = self._schema.empty_table().select(names)
        arrays = {name: table.column(name).to_numpy(zero_copy_only=False) for name in names}
        if "design" in arrays:
            order = np.argsort(arrays["design"], kind="stable")
            arrays = {name: array[order] for name, array in arrays.items()}
        return arrays

    def _part_files(self):
        if not self.parts.is_dir():
            return []
        return sorted(path for path in self.parts.iterdir() if _PART.fullmatch(path.name))
