"""docs/errors.md cannot drift: every error class of paradyn.errors, every
status of the C++ core and every exit code of the CLI is documented there."""

import inspect
import pathlib
import re

import pytest

import paradyn
from paradyn import _core, errors

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "errors.md"
DATA_HPP = ROOT / "core" / "include" / "paradyn" / "data.hpp"
DATA_CPP = ROOT / "core" / "src" / "data.cpp"


def doc_text():
    return DOC.read_text(encoding="utf-8")


def error_classes():
    return [cls for _, cls in inspect.getmembers(errors, inspect.isclass)
            if issubclass(cls, errors.ParadynError) and cls.__module__ == errors.__name__]


def status_names():
    """The enumerators of `enum class Status` in data.hpp, in order."""
    source = DATA_HPP.read_text()
    body = re.search(r"enum class Status\b[^{]*\{(.*?)\};", source, re.DOTALL).group(1)
    body = re.sub(r"//[^\n]*", "", body)
    return [name.strip() for name in body.split(",") if name.strip()]


def test_every_error_class_has_a_section():
    headings = set(re.findall(r"^## (\w+)\s*$", doc_text(), re.MULTILINE))
    classes = error_classes()
    assert {"ParadynError", "ConfigError", "MotionError", "PoseError", "SingularityError", "LimitError"} \
        <= {c.__name__ for c in classes}
    missing = [cls.__name__ for cls in classes if cls.__name__ not in headings]
    assert not missing, f"docs/errors.md has no '## <name>' section for {missing}"


def test_every_error_class_is_in_the_overview_table():
    text = doc_text()
    for cls in error_classes():
        assert f"| [`{cls.__name__}`](#{cls.__name__.lower()}) |" in text, cls.__name__


def test_public_errors_are_exported():
    for cls in error_classes():
        assert getattr(paradyn, cls.__name__) is cls


@pytest.mark.skipif(not DATA_HPP.exists(), reason="C++ sources not beside the tests")
def test_every_core_status_is_documented():
    names = status_names()
    assert names[0] == "ok" and len(names) >= 7, names
    text = doc_text()
    for code, name in enumerate(names):
        assert f"| `{name}` ({code}) |" in text, f"Status::{name} ({code}) missing from docs/errors.md"


@pytest.mark.skipif(not DATA_HPP.exists(), reason="C++ sources not beside the tests")
def test_the_core_names_every_status_by_its_enumerator():
    assert _core.STATUS_CODES == {name: code for code, name in enumerate(status_names())}


@pytest.mark.skipif(not DATA_CPP.exists(), reason="C++ sources not beside the tests")
def test_every_status_description_is_documented():
    """describe() of every status, as data.cpp writes it and as the built
    module gives it, appears verbatim in the page."""
    source = DATA_CPP.read_text()
    describe = source[source.index("const char* describe(Status status) {"):]
    described = dict(re.findall(r'case Status::(\w+): return "([^"]*)";', describe[:describe.index("\n}\n")]))
    assert set(described) == set(status_names())
    text = doc_text()
    for name, line in described.items():
        assert f"`{line}`" in text, f"describe(Status::{name}) = {line!r} missing from docs/errors.md"
    if hasattr(_core, "describe_status"):
        for code, name in enumerate(status_names()):
            assert _core.describe_status(code) == described[name]


def test_exit_codes_are_documented():
    text = doc_text()
    for code in (0, 2, 130):
        assert re.search(rf"^\| {code} \| ", text, re.MULTILINE), f"exit code {code} missing"
    assert "paradyn: error: " in text and "paradyn: interrupted" in text


def test_documented_messages_are_one_line():
    """Every example message in a table is a single line in backticks."""
    text = doc_text()
    rows = [line for line in text.splitlines() if line.startswith("| ") and "`" in line]
    assert len(rows) > 60
    for row in rows:
        assert row.count("`") % 2 == 0, row


def test_the_unknown_command_message_is_the_cli_s(capsys):
    """The documented message lists the commands the CLI has today."""
    from paradyn.cli import main

    assert main(["walk"]) == 2
    message = capsys.readouterr().err.strip()
    assert message.startswith("paradyn: error: argument COMMAND: invalid choice: 'walk'")
    assert f"`{message}`" in doc_text()
