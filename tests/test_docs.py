"""The documentation in docs/ cannot drift from the code: config.md's key
tables are generated from paradyn.schema, whose defaults are checked against
the code's; results.md's tables are generated from OUTPUTS, REACTIONS and
the CSV columns; actuators.md's from the [actuator] keys and sizing.csv's
columns; python-api.md's snippets run; every relative link resolves.

After changing the schema, OUTPUTS, REACTIONS or the CSV columns, regenerate
the tables:

    python tests/test_docs.py
"""

import functools
import math
import pathlib
import re
import shutil
import sys
import tomllib
from dataclasses import fields

import numpy as np
import pytest

import presets
import paradyn
from paradyn import schema
from paradyn.io.config import Trajectory
from paradyn.io.results_csv import reaction_sources, result_sources
from paradyn.io.sizing_csv import DRIVE_COLUMNS, SIZING_COLUMNS
from paradyn.limits import Limits
from paradyn.robot import OUTPUTS, REACTIONS

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
EXAMPLES = ROOT / "examples"
PRESETS = sorted(path.stem for path in EXAMPLES.glob("*.toml") if path.stem != "paper")


def test_the_tests_list_every_preset():
    """tests/presets.py's list, which the tests run, is the examples' configs."""
    assert sorted(presets.PRESETS) == PRESETS
GENERATED = re.compile(r"(<!-- generated: ([\w.]+) -->\n)(.*?)(<!-- end generated -->)", re.DOTALL)

# The columns of results.csv and reactions.csv that are not outputs of the model: unit and meaning.
_MOTION_COLUMNS = {
    "t": ("s", "time"),
    "q": ("m or rad", "the coordinate NAME (a `[[chain]]` name; the paper's `z`, `alpha1`, `alpha2`)"),
    "qd": ("m/s or rad/s", "the rate of NAME"),
    "qdd": ("m/s² or rad/s²", "the acceleration of NAME"),
    "limit_violated": ("—", "1 where a sample passes a `[limits]` limit, else 0 (with `on_limit = \"warn\"` only)"),
}
_RUN_EXTRA = ("jacobian_cond", "limit_violated")  # the columns `paradyn run` adds, in order
_GENERIC = (("NAME",), ("X",))  # a coordinate and a leg, as the tables name them


def _generic_columns(sources, robot):
    """The columns of `sources(coordinates, legs, paper)` for `robot`, each
    paired with its name in the tables (every coordinate NAME, every leg X)."""
    real = sources(robot.coordinates, robot.legs, robot.is_paper)
    generic = sources(_GENERIC[0] * len(robot.coordinates), _GENERIC[1] * len(robot.legs), robot.is_paper)
    return [(column, name) for (column, _, _), (name, _, _) in zip(real, generic)]


@functools.cache
def _robots():
    """The paper's robot and every preset of examples/."""
    return {"paper": paradyn.Robot(), **{path.stem: paradyn.Robot.from_config(path)
                                         for path in sorted(EXAMPLES.glob("*.toml")) if path.stem != "paper"}}


def _cell(text):
    return text.replace("|", "\\|")


def _arrays_table(specs):
    rows = ["| key | shape | unit | meaning |", "| --- | --- | --- | --- |"]
    for key, (shape, unit, meaning) in specs.items():
        inner = shape.strip("()").rstrip(",")
        full = f"(N, {inner})" if inner else "(N,)"
        rows.append(f"| `{key}` | `{full}` | {_cell(unit)} | {_cell(meaning)} |")
    return "\n".join(rows) + "\n"


def _described(key):
    """(unit, meaning) of a column holding `key` of the Results."""
    if key in _MOTION_COLUMNS:
        return _MOTION_COLUMNS[key]
    shape, unit, meaning = {**OUTPUTS, **REACTIONS}[key]
    return unit, meaning


def csv_table():
    """The columns of results.csv, as `result_sources` writes them, for a coordinate NAME and a leg X."""
    rows = ["| column | unit | meaning |", "| --- | --- | --- |"]
    for column, key, _ in (*result_sources(*_GENERIC, True, True), *((name, name, None) for name in _RUN_EXTRA)):
        unit, meaning = _described(key)
        rows.append(f"| `{column}` | {_cell(unit)} | {_cell(meaning)} |")
    return "\n".join(rows) + "\n"


def reactions_csv_table():
    """The columns of reactions.csv, the x, y, z components of a vector in one row; the
    paper's robot's passive chain and another member's, for a coordinate NAME and a leg X."""
    rows = ["| columns | unit | meaning |", "| --- | --- | --- |"]
    columns = {}  # key -> its columns; a member's, the paper's own names after the key before them
    for paper in (False, True):
        previous = None
        for column, key, _ in reaction_sources(*_GENERIC, paper):
            if key not in columns:
                keys = list(columns)
                at = keys.index(previous) + 1 if previous in columns else len(keys)
                columns = {name: columns[name] for name in keys[:at]} | {key: []} \
                    | {name: columns[name] for name in keys[at:]}
            if column not in columns[key]:
                columns[key].append(column)
            previous = key
    for key, names in columns.items():
        unit, meaning = _described(key)
        rows.append(f"| {', '.join(f'`{name}`' for name in names)} | {_cell(unit)} | {_cell(meaning)} |")
    return "\n".join(rows) + "\n"


RESULTS_TABLES = {
    "outputs": lambda: _arrays_table(OUTPUTS),
    "reactions": lambda: _arrays_table(REACTIONS),
    "csv": csv_table,
    "reactions_csv": reactions_csv_table,
}


def _paper_parameters():
    """The paper's robot's parameters as its model resolved them, derived defaults included."""
    return paradyn.Robot().model.paper.parameters


def _default(key):
    """The default column of a key's row; a derived number with its value for the paper's robot."""
    if key.required_for:  # and derived for the others
        return f"required for {' and '.join(key.required_for)}" + (f"; derived: {key.derived}" if key.derived else "")
    if key.derived:
        value = getattr(_paper_parameters(), key.flat) if key.flat else None
        return f"derived: {key.derived}" + (f" ({value:.5g})" if isinstance(value, float) else "")
    if key.shown_default:
        return key.shown_default
    if key.required:
        return "required"
    if isinstance(key.default, str):
        return f'`"{key.default}"`'
    if isinstance(key.default, tuple):
        return "`" + str(np.array(key.default).astype(int).tolist()) + "`"
    return f"{key.default:g}" if isinstance(key.default, int) else repr(key.default)


def keys_table(keys):
    """A markdown table of config keys: key, type, unit, default, meaning."""
    rows = ["| key | type | unit | default | meaning |", "| --- | --- | --- | --- | --- |"]
    for key in keys:
        kind = schema.KINDS[key.kind] + (f", {key.constraint}" if key.constraint else "")
        kind += f", {' and '.join(key.only_for)} only" if key.only_for else ""
        meaning = f"`{key.symbol}`, {key.meaning}" if key.symbol else key.meaning
        rows.append(f"| `{key.path}` | {kind} | {key.unit} | {_cell(_default(key))} | {_cell(meaning)} |")
    return "\n".join(rows) + "\n"


ACTUATOR_KEYS = (*schema.ACTUATOR, *schema.LEG_ACTUATOR, *schema.DRIVE, *schema.LEG_DRIVE)
"""The hydraulic legs' and the electric drives' keys, documented in actuators.md rather than config.md or
mechanisms.md."""


def _elsewhere(key):
    return key in ACTUATOR_KEYS


CONFIG_TABLES = {
    f"keys_{table or 'top'}": (lambda table=table: keys_table(schema.keys_in(schema.PAPER, table).values()))
    for table in ("", *schema.tables_of(schema.PAPER)) if table not in ("actuator", "drive")
}

FAMILY_TABLES = {
    f"family_{table or 'top'}": (lambda table=table: keys_table(
        key for key in schema.keys_in(schema.FAMILY, table).values() if not _elsewhere(key)))
    for table in ("", *schema.tables_of(schema.FAMILY))
    if table not in ("limits", "actuator", "leg.actuator", "drive", "leg.drive")
}

def home_measures_table():
    """The singularity measures of the paper's robot and each preset at its home pose."""
    rows = ["| robot | k | `L_c` (m) | `κ(J)` at home | largest `κ_leg` at home |", "| --- | --- | --- | --- | --- |"]
    for name, robot in _robots().items():
        k = len(robot.coordinates)
        one = robot.evaluate_one(robot.home, np.zeros(k), np.zeros(k))
        label = "the paper's robot" if name == "paper" else f"`{name}.toml`"
        rows.append(f"| {label} | {k} | {robot.model.characteristic_length:.4f} | {float(one['jacobian_cond']):.4f} "
                    f"| {float(np.max(one['leg_cond'])):.4f} |")
    return "\n".join(rows) + "\n"


METHOD_TABLES = {"home_measures": home_measures_table}


def sizing_csv_table():
    """The columns of sizing.csv."""
    rows = ["| column | unit | meaning |", "| --- | --- | --- |"]
    rows += [f"| `{name}` | {_cell(unit)} | {_cell(meaning)} |" for name, (unit, meaning, _) in SIZING_COLUMNS.items()]
    return "\n".join(rows) + "\n"


def drive_csv_table():
    """The columns of sizing.csv with a [drive]."""
    rows = ["| column | unit | meaning |", "| --- | --- | --- |"]
    rows += [f"| `{name}` | {_cell(unit)} | {_cell(meaning)} |" for name, (unit, meaning, _) in DRIVE_COLUMNS.items()]
    return "\n".join(rows) + "\n"


ACTUATOR_TABLES = {
    "keys_actuator": lambda: keys_table(schema.ACTUATOR),
    "keys_leg.actuator": lambda: keys_table(schema.LEG_ACTUATOR),
    "sizing_csv": sizing_csv_table,
    "keys_drive": lambda: keys_table(schema.DRIVE),
    "keys_leg.drive": lambda: keys_table(schema.LEG_DRIVE),
    "drive_csv": drive_csv_table,
}

PAGES = {"results.md": RESULTS_TABLES, "config.md": CONFIG_TABLES, "mechanisms.md": FAMILY_TABLES,
         "method.md": METHOD_TABLES, "actuators.md": ACTUATOR_TABLES}


def regenerate(text, tables):
    """`text` with every generated block replaced by its current table of `tables`."""
    return GENERATED.sub(lambda m: m.group(1) + tables[m.group(2)]() + m.group(4), text)


# --- config.md --------------------------------------------------------------------------------


def accepted_keys():
    """Every dotted key load_config accepts (those of the schema it reads) but the
    hydraulic legs', which actuators.md lists."""
    return {key.path for key in schema.PAPER if not _elsewhere(key)}


@pytest.mark.parametrize("page", ["config.md", "mechanisms.md", "method.md", "actuators.md"])
def test_tables_are_generated_from_the_code(page):
    text = (DOCS / page).read_text(encoding="utf-8")
    assert {m.group(2) for m in GENERATED.finditer(text)} == set(PAGES[page])
    assert regenerate(text, PAGES[page]) == text, f"docs/{page} is out of date: run python tests/test_docs.py"


def test_mechanisms_md_lists_every_key_of_a_family_member():
    text = (DOCS / "mechanisms.md").read_text(encoding="utf-8").split("\n## The config, key by key\n")[1]
    documented = set(re.findall(r"^\| `([\w.]+)` \|", text, re.MULTILINE))
    assert documented == {key.path for key in schema.FAMILY if key.table != "limits" and not _elsewhere(key)}


def test_actuators_md_lists_every_key_of_the_hydraulic_legs():
    text = (DOCS / "actuators.md").read_text(encoding="utf-8")
    documented = set(re.findall(r"^\| `([\w.]+)` \| [^|]*\| [^|]*\| [^|]*\| [^|]*\|$", text, re.MULTILINE))
    assert documented == {key.path for key in ACTUATOR_KEYS}


def test_mechanisms_md_presets_are_the_examples():
    """The table of presets lists every preset of examples/ with its coordinates,
    legs and leg kind, and the page shows a picture of each."""
    text = (DOCS / "mechanisms.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| \[(\w+)\.toml\]\(\.\./examples/\1\.toml\) \| `([^`]*)` \| `([^`]*)` \| (\w+) \|$",
                      text, re.MULTILINE)
    assert sorted(name for name, *_ in rows) == PRESETS
    for name, coordinates, legs, kind in rows:
        robot = _robots()[name]
        assert tuple(coordinates.split(", ")) == robot.coordinates, name
        assert tuple(legs.split(", ")) == robot.legs, name
        assert set(robot.leg_kinds) == {kind}, name
        assert f"](img/preset_{name}.png)" in text, name


def test_mechanisms_md_writes_the_paper_s_robot_as_a_member():
    """The page's config of the paper's robot in the family's keys is the paper's robot."""
    text = (DOCS / "mechanisms.md").read_text(encoding="utf-8")
    block = re.search(r"<!-- the paper's robot in the family's keys -->\n```toml\n(.*?)```", text, re.DOTALL)
    config = paradyn.config_from_document(tomllib.loads(block.group(1)), label="mechanisms.md")
    member, paper = paradyn.Robot.from_config(config), paradyn.Robot()
    assert member.coordinates == paper.coordinates and member.legs == paper.legs
    motion = paradyn.cosine_motion(np.linspace(0.0, 3.0, 301), home_height=paper.home_height)
    assert config.trajectory.amplitudes == paradyn.load_config(None).trajectory.amplitudes
    expected = paper.run(motion, method="newton_euler")
    got = member.run(motion, method="newton_euler")
    scale = np.abs(expected.force).max()
    for key in ("force", "stroke", "ball_force", "hooke_moment"):
        np.testing.assert_allclose(got[key], expected[key], rtol=0, atol=1e-13 * max(scale, 1.0), err_msg=key)


def config_rows():
    """{dotted key: (type, unit, default, meaning)} of the tables in config.md."""
    rows = {}
    for line in (DOCS / "config.md").read_text(encoding="utf-8").splitlines():
        match = re.fullmatch(r"\| `([\w.]+)` \| (.*?) \| (.*?) \| (.*?) \| (.*) \|", line)
        if match:
            assert match.group(1) not in rows, f"{match.group(1)} listed twice"
            rows[match.group(1)] = match.groups()[1:]
    return rows


def test_config_md_lists_exactly_the_accepted_keys():
    documented = set(config_rows())
    accepted = accepted_keys()
    assert documented - accepted == set(), "documented but not accepted"
    assert accepted - documented == set(), "accepted but not documented"
    assert set(schema.ROBOT_KEYS.values()) | set(trajectory_defaults()) \
        | {f"limits.{f.name}" for f in fields(Limits)} == accepted


def test_config_md_units_are_those_of_the_report():
    rows = config_rows()
    for key in schema.PAPER_ROBOT:  # the report's parameter table shows these units
        assert rows[key.path][1] == key.unit, key.path


def _number(text):
    text = text.strip("`")
    try:
        return float(text)
    except ValueError:
        return None


def trajectory_defaults():
    """{dotted key: default} of the [trajectory] table, from a default Trajectory."""
    trajectory = Trajectory()
    defaults = {f"trajectory.{f.name}": getattr(trajectory, f.name) for f in fields(Trajectory)}
    amplitudes = defaults.pop("trajectory.amplitudes")
    return defaults | {f"trajectory.{name}_amplitude": value for name, value in amplitudes.items()}


def test_config_md_defaults_are_the_code_s():
    rows = config_rows()
    parameters = _paper_parameters()
    for flat, dotted in schema.ROBOT_KEYS.items():
        default = rows[dotted][2]
        derived = re.search(r"\(([\d.]+)\)$", default)
        if default.startswith("derived") and derived:  # the paper's robot's value, in brackets
            value = np.asarray(getattr(parameters, flat))
            assert float(derived.group(1)) == pytest.approx(value, rel=1e-4), dotted
        elif _number(default) is not None:
            assert _number(default) == getattr(parameters, flat), dotted
    for dotted, expected in trajectory_defaults().items():
        default = rows[dotted][2]
        if default.startswith("π/"):
            assert math.pi / float(default[2:]) == expected, dotted
        elif _number(default) is not None:
            assert _number(default) == expected, dotted
    for f in fields(Limits):
        default, expected = rows[f"limits.{f.name}"][2], getattr(Limits(), f.name)
        assert (default == "not checked") == (expected is None), f.name
        if isinstance(expected, float):
            assert _number(default) == expected, f.name
        elif isinstance(expected, str):
            assert default == f'`"{expected}"`', f.name


# --- results.md -------------------------------------------------------------------------------


def test_results_md_tables_are_generated_from_the_code():
    text = (DOCS / "results.md").read_text(encoding="utf-8")
    assert {m.group(2) for m in GENERATED.finditer(text)} == set(RESULTS_TABLES)
    assert regenerate(text, RESULTS_TABLES) == text, "docs/results.md is out of date: run python tests/test_docs.py"


@pytest.mark.parametrize("name", ["paper", *PRESETS])
def test_results_md_csv_tables_cover_every_column(name):
    """Every column the run of a robot writes is a row of the tables, under its generic name."""
    robot = _robots()[name]
    table = csv_table() + reactions_csv_table()
    run_columns = [(extra, extra) for extra in _RUN_EXTRA]
    for column, generic in _generic_columns(result_sources, robot) + run_columns:
        assert f"`{generic}`" in table, column
    for column, generic in _generic_columns(reaction_sources, robot):
        assert f"`{generic}`" in table, column


# --- notation.md ------------------------------------------------------------------------------

HEADERS = ROOT / "core" / "include" / "paradyn"
_NAME = re.compile(r"[A-Za-z_][\w.:]*")


def notation_cells(column):
    """Every name in backticks in the cells of `column` of notation.md's tables
    (names only: an index such as `[:, a, j]` is not one)."""
    names = []
    header = None
    for line in (DOCS / "notation.md").read_text(encoding="utf-8").splitlines():
        if not line.startswith("| "):
            header = None
            continue
        cells = [cell.strip() for cell in line.strip().strip("|").split(" | ")]
        if header is None:
            header = cells
        elif column in header and not set(line) <= set("|- "):
            cell = cells[header.index(column)]
            names += [name for name in re.findall(r"`([^`]*)`", cell) if _NAME.fullmatch(name)]
    return names


def test_notation_md_python_names_exist():
    names = notation_cells("Python")
    assert len(names) > 60
    robot = paradyn.Robot()
    for name in names:
        if name.startswith("robot."):
            value = robot
            for attribute in name.split(".")[1:]:
                value = getattr(value, attribute)  # AttributeError names it
        else:
            assert name in {**OUTPUTS, **REACTIONS} or name in ("t", "q", "qd", "qdd"), name


def test_notation_md_csv_and_config_names_exist():
    columns = csv_table() + reactions_csv_table()
    names = notation_cells("CSV")
    assert len(names) > 15
    for name in names:
        assert f"`{name}`" in columns, name
    keys = {key.path for key in (*schema.PAPER, *schema.FAMILY)}
    for name in notation_cells("config key"):
        assert name in keys, name


@pytest.mark.skipif(not HEADERS.exists(), reason="C++ sources not beside the tests")
def test_notation_md_cpp_names_exist():
    """Every `Type::member` is a member of a struct or class of the core's
    headers (or of one a `using` names), every other name a function or
    field there."""
    headers = "\n".join(path.read_text() for path in HEADERS.glob("*.hpp"))
    names = notation_cells("C++") + notation_cells("C++ (`Chain`)") + notation_cells("C++ (`Parameters`)")
    assert len(names) > 50
    for name in names:
        owner, _, member = name.rpartition("::")
        if owner:
            assert re.search(rf"\b(struct|class) {owner}\b|\busing {owner} = ", headers), name
        assert re.search(rf"\b{member}\b", headers), name


# --- python-api.md ----------------------------------------------------------------------------


def run_python_blocks(page, tmp_path, monkeypatch):
    """Run the ```python blocks of docs/`page`, in order, in one namespace, in
    a temporary folder that holds examples/ as the repository's root does,
    failing with the block that fails; return the page's text and the blocks."""
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    monkeypatch.chdir(tmp_path)
    text = (DOCS / page).read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.DOTALL)
    namespace = {}
    for number, block in enumerate(blocks, start=1):
        try:
            exec(compile(block, f"{page} block {number}", "exec"), namespace)
        except Exception as error:  # name the block that failed
            pytest.fail(f"block {number} of docs/{page}: {type(error).__name__}: {error}\n{block}")
    return text, blocks


def test_python_api_snippets_run(tmp_path, monkeypatch, capsys):
    """Every block of python-api.md runs, and prints what the page shows."""
    text, blocks = run_python_blocks("python-api.md", tmp_path, monkeypatch)
    assert len(blocks) >= 5
    printed = capsys.readouterr().out
    for shown in re.findall(r"```text\n(.*?)```", text, re.DOTALL):
        for line in shown.strip().splitlines():
            assert line in printed, line


@pytest.mark.parametrize("page", ["control.md", "calibration.md", "errors.md"])
def test_a_page_s_python_runs_as_pasted(tmp_path, monkeypatch, page):
    """None of the page's Python is a fragment."""
    _, blocks = run_python_blocks(page, tmp_path, monkeypatch)
    assert blocks


# --- every page -------------------------------------------------------------------------------


@pytest.mark.parametrize("page", sorted(path.name for path in DOCS.glob("*.md")))
def test_relative_links_resolve(page):
    text = (DOCS / page).read_text(encoding="utf-8")
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
        if "://" not in target:
            assert (DOCS / target).exists(), f"{page}: {target}"


if __name__ == "__main__":
    for page, tables in PAGES.items():
        path = DOCS / page
        path.write_text(regenerate(path.read_text(encoding="utf-8"), tables), encoding="utf-8")
        print(f"regenerated the tables of {path}", file=sys.stderr)
