"""paradyn's C++ core, in the build that suits this CPU.

The extension is built twice on x86-64: ``_core_baseline`` runs on any
x86-64 CPU, ``_core_x86_64_v3`` needs AVX2 and FMA (most CPUs since 2015)
and takes about 15 % less time per sample. This module imports the second
when the CPU has them, else the first; ``PARADYN_CORE=baseline`` in the
environment forces the first. ``build`` names the one in use.
"""

import os

from . import _core_baseline

if os.environ.get("PARADYN_CORE") != "baseline" and _core_baseline.cpu_has_x86_64_v3():
    try:
        from ._core_x86_64_v3 import *  # noqa: F403
        from ._core_x86_64_v3 import build
    except ImportError:  # a build for another platform has no such module
        from ._core_baseline import *  # noqa: F403
        from ._core_baseline import build
else:
    from ._core_baseline import *  # noqa: F403
    from ._core_baseline import build
