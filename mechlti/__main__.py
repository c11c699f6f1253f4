"""``python -m mechlti``: the same as the ``mechlti`` console script."""

import sys

from .cli import main

sys.exit(main())
