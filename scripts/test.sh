#!/usr/bin/env bash
# The whole test suite: installs and builds what it needs, then runs every test: the C++ suite
# (CTest), the Python package's (pytest, with Debian's python3), and the installed package used
# with the build tree moved away (tests/install/test_install.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/build.sh
ctest --preset release -j "$(nproc)"
PYTHONPATH=build/release/python /usr/bin/python3 -m pytest -q python/tests
tests/install/test_install.sh build/release
