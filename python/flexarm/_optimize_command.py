"""`python3 -m flexarm._optimize_command SCENARIO -o DIR`: the back end of `flexarm optimize`
(flexarm._optimize.main), apart from the package's own import of flexarm._optimize."""

import sys

from ._optimize import main

if __name__ == "__main__":
    sys.exit(main())
