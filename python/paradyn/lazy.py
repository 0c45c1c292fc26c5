"""A package's names imported when first used (PEP 562), so that importing
the package, or one light module of it, does not import its heavy ones
(SciPy's optimisers and linear algebra, cvxpy)."""

import importlib


def lazy_exports(package, exports):
    """The module ``__getattr__`` and ``__dir__`` of `package` (its
    ``__name__``) whose names `exports` maps to the submodule defining each
    (``{"identify": ".estimate"}``)."""
    def __getattr__(name):
        if name not in exports:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(importlib.import_module(exports[name], package), name)

    def __dir__():
        return sorted(exports)

    return __getattr__, __dir__
