"""The package's layout shows its architecture, and keeps showing it: no
import cycle between paradyn's modules, no private name used outside the
module that defines it, and the model layer does not depend on files,
figures or the command line."""

import ast
import importlib
import pathlib
import re
import subprocess
import sys
import types

import pytest

import paradyn

PACKAGE = pathlib.Path(paradyn.__file__).parent
MODEL = ("actuator", "arrays", "assembly", "errors", "forward", "limits", "mechanism", "motion", "robot", "schema",
         "sizing", "workspace")
"""Modules of the model layer: the robot, its motions and limits, below paradyn.io, .viz and .cli."""
UPPER_LAYERS = ("paradyn.io", "paradyn.viz", "paradyn.export", "paradyn.cli")
PACKAGE_PRIVATE = ("_core", "_core_baseline")
"""Private modules any module of the package may use: the C++ extension."""


def module_name(path):
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(path): ast.parse(path.read_text(encoding="utf-8"), str(path))
           for path in sorted(PACKAGE.rglob("*.py"))}
EXTENSIONS = {f"paradyn.{path.name.split('.')[0]}" for path in PACKAGE.glob("_core*") if path.suffix in (".so", ".pyd")}
"""The builds of the C++ extension: modules without Python source."""


def resolve(module, node):
    """The absolute name of the module a `from ... import` statement in `module` reads from."""
    if node.level == 0:
        return node.module
    is_package = (PACKAGE.parent / module.replace(".", "/") / "__init__.py").exists()
    base = module.split(".")[: len(module.split(".")) - node.level + is_package]
    return ".".join(base + ([node.module] if node.module else []))


def imports(module, tree, top_level_only=False):
    """{imported paradyn module: line} of `module`'s import statements (a
    name imported from a package counts as its submodule when it is one)."""
    found = {}
    nodes = tree.body if top_level_only else ast.walk(tree)
    for node in nodes:
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            source = resolve(module, node)
            names = [f"{source}.{alias.name}" if f"{source}.{alias.name}" in MODULES.keys() | EXTENSIONS else source
                     for alias in node.names]
        else:
            continue
        for name in names:
            if name.split(".")[0] == "paradyn" and name != module:
                found.setdefault(name, node.lineno)
    return found


def test_modules_are_found():
    assert {"paradyn", "paradyn.robot", "paradyn.schema", "paradyn.io.config", "paradyn.viz.plots",
            "paradyn.cli", "paradyn.cli.run"} <= set(MODULES)


def test_the_import_graph_is_acyclic():
    graph = {module: set(imports(module, tree)) & set(MODULES) for module, tree in MODULES.items()}
    state = {}  # module -> "open" while on the path, "done" after

    def visit(module, path):
        state[module] = "open"
        for target in sorted(graph[module]):
            if state.get(target) == "open":
                cycle = path[path.index(target):] + [target]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if target not in state:
                visit(target, path + [target])
        state[module] = "done"

    for module in sorted(graph):
        if module not in state:
            visit(module, [module])


def test_the_cycle_check_finds_a_cycle(monkeypatch):
    """The check above can fail: a planted import of the CLI by the robot module is a cycle."""
    planted = ast.parse("from .cli import main\n" + ast.unparse(MODULES["paradyn.robot"]))
    monkeypatch.setitem(MODULES, "paradyn.robot", planted)
    with pytest.raises(pytest.fail.Exception, match="import cycle: .*paradyn.robot"):
        test_the_import_graph_is_acyclic()


def private_uses(module, tree):
    """Private names of other paradyn modules that `module` imports or reads as attributes."""
    aliases = {}  # local name -> paradyn module it is bound to
    uses = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            source = resolve(module, node)
            if source.split(".")[0] != "paradyn":
                continue
            for alias in node.names:
                target = f"{source}.{alias.name}"
                if target in MODULES or alias.name in PACKAGE_PRIVATE:
                    aliases[alias.asname or alias.name] = target
                elif alias.name.startswith("_") and not alias.name.startswith("__"):
                    uses.append(f"{module}:{node.lineno}: {target}")
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases
                and node.attr.startswith("_") and not node.attr.startswith("__")):
            uses.append(f"{module}:{node.lineno}: {aliases[node.value.id]}.{node.attr}")
    return uses


def test_no_private_name_is_used_outside_its_module():
    uses = [use for module, tree in MODULES.items() for use in private_uses(module, tree)]
    assert uses == []


def test_the_private_name_check_finds_one():
    tree = ast.parse("from . import plots\nfrom ..io.atomic import _hidden\nfigure = plots._figure(1, 2)\n")
    assert private_uses("paradyn.viz.report", tree) == [
        "paradyn.viz.report:2: paradyn.io.atomic._hidden", "paradyn.viz.report:3: paradyn.viz.plots._figure"]


@pytest.mark.parametrize("name", MODEL)
def test_the_model_does_not_import_io_viz_or_the_cli(name):
    """At import time; ``Robot.from_config`` reads a file through paradyn.io when called."""
    module = f"paradyn.{name}"
    above = {target: line for target, line in imports(module, MODULES[module], top_level_only=True).items()
             if target.startswith(UPPER_LAYERS)}
    assert above == {}


ROOT = pathlib.Path(__file__).resolve().parent.parent
LEG_KIND_FILES = ("core/src/legs", "core/include/paradyn/legs.hpp", "core/include/paradyn/mechanism.hpp")
"""Where the C++ chooses by a leg's kind: each kind's kernels, its types, the list of kinds."""


def test_the_core_chooses_a_leg_kind_in_its_dispatch_files_only():
    # A branch on the kind compares it (== LegKind::ups, case LegKind::pus)
    # or asks the variant which one it holds; everywhere else a stage reaches
    # the kind's kernel through legs::visit, which fails to compile for a
    # kind without one.
    branch = re.compile(r"[=!]=\s*LegKind::|case\s+LegKind::|get_if<\s*\w+Leg\s*>|get<\s*\w+Leg\s*>"
                        r"|holds_alternative|\.index\(\)\s*[=!]=")
    found = []
    for folder in ("core/src", "core/include", "bindings"):
        for path in sorted((ROOT / folder).rglob("*.[ch]pp")):
            relative = path.relative_to(ROOT).as_posix()
            if relative.startswith(LEG_KIND_FILES):
                continue
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                if branch.search(line.split("//")[0]):
                    found.append(f"{relative}:{number}: {line.strip()}")
    assert not found, "a leg-kind branch outside the dispatch files:\n" + "\n".join(found)


def test_each_per_kind_table_holds_every_kind_of_the_core():
    from paradyn import _core, sizing
    from paradyn.calibrate import geometry
    from paradyn.export import mjcf
    from paradyn.io import config_writer
    from paradyn.viz import drawing, report

    for table in (mjcf.LEG_BODIES, config_writer.LEG_KEYS, sizing.BUCKLING_LENGTH, report.LEG_RESOLVED, report.LEG_DERIVED,
                  drawing.LEG_DRAWINGS, geometry.LEG_GEOMETRY):
        assert set(table) == set(_core.LEG_KINDS)


def test_the_package_does_not_branch_on_a_leg_kind():
    # Per-kind knowledge sits in tables keyed by the kind (above); a test of
    # a kind's name against a literal is a branch that a new kind would pass
    # through unnoticed.
    kinds = set(paradyn._core.LEG_KINDS)
    found = []
    for module, tree in MODULES.items():
        for node in ast.walk(tree):
            if isinstance(node, ast.Compare):
                literals = [c.value for c in [node.left, *node.comparators] if isinstance(c, ast.Constant)]
                if kinds & {value for value in literals if isinstance(value, str)}:
                    found.append(f"{module}:{node.lineno}")
    assert not found, "a comparison with a leg kind's name: " + ", ".join(found)


def test_import_paradyn_leaves_scipy_and_matplotlib_for_later():
    # Each takes a large part of a second to import: a command imports what it needs when it needs it.
    code = "import sys, paradyn; print(sorted(m for m in ('scipy', 'matplotlib') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_the_command_line_s_help_leaves_scipy_matplotlib_and_tqdm_for_later():
    # Every command's parser is built for --help; each imports what it computes with when it runs.
    code = ("import sys\nfrom paradyn.cli import main\ntry:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
            "print(sorted(m for m in ('scipy', 'matplotlib', 'tqdm', 'cvxpy') if m in sys.modules), file=sys.stderr)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stderr.strip() == "[]"


@pytest.mark.parametrize("package", ["paradyn.identify", "paradyn.calibrate"])
def test_a_lazily_imported_name_is_what_its_module_defines_once_every_module_is_imported(package):
    # Importing a submodule binds its name on the package: a name that is also a submodule's would then be the module.
    module = importlib.import_module(package)
    for path in sorted(pathlib.Path(module.__file__).parent.glob("*.py")):
        importlib.import_module(f"{package}.{path.stem}")
    for name in module.__all__:
        assert not isinstance(getattr(module, name), types.ModuleType), f"{package}.{name} is a module"
