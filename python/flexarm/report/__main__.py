"""``python3 -m flexarm.report DIR``: see flexarm.report."""

import sys

from . import main

sys.exit(main())
