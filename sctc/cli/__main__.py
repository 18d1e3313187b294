"""``python -m sctc.cli``: the ``sctc`` command."""

import sys

from sctc.cli import main

sys.exit(main())
