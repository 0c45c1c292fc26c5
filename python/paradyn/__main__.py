"""``python -m paradyn``: the ``paradyn`` command."""

import sys

from .cli import main

sys.exit(main())
