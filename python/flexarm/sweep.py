"""``python3 -m flexarm.sweep SPEC -o DIR [--scheduler tcp://HOST:PORT]``: a sweep on Dask.

This module is only the command line; the function is :func:`flexarm.sweep` (``flexarm._sweep``).
Import the package (``import flexarm``), not this module: importing ``flexarm.sweep`` as a module
would shadow the function of the same name.
"""

import sys

from ._sweep import main

if __name__ == "__main__":
    sys.exit(main())
