"""The example configs of examples/ by name: one list for every test that
runs them (test_docs checks it against the files)."""

import pathlib

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent / "examples"

PRESETS = ("gough_stewart", "tricept", "hexaglide", "pus3_paper_leg", "rus_stewart", "delta")
"""The family's presets, examples/NAME.toml, in the order the tests seed them."""

WITH_PAPER = ("paper", *PRESETS)
"""The paper's example, examples/paper.toml, and the presets."""
