#!/usr/bin/env bash
# The whole test suite: installs and builds what it needs, then runs every test: the C++ suite
# (CTest), the Python package's (pytest, with Debian's python3), the installed package used
# with the build tree moved away (tests/install/test_install.sh), and the page (docs/web.md:
# scripts/build-web.sh, then tests/web/run.sh in headless Chromium) when emscripten and chromium
# are installed (scripts/install-deps.sh adds them; FLEXARM_WEB=0 skips the page, and it says so).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/build.sh
ctest --preset release -j "$(nproc)"
PYTHONPATH=build/release/python /usr/bin/python3 -m pytest -q python/tests
tests/install/test_install.sh build/release
if [[ "${FLEXARM_WEB:-1}" != 0 ]] && command -v emcc > /dev/null && [[ -x /usr/bin/chromium ]]; then
  FLEXARM_WEB_JOBS=${FLEXARM_WEB_JOBS:-$(nproc)} scripts/build-web.sh
  tests/web/run.sh build/release
else
  echo "test.sh: SKIPPED the page's tests (docs/web.md): $([[ "${FLEXARM_WEB:-1}" == 0 ]] &&
    echo "FLEXARM_WEB=0" || echo "emscripten or chromium is not installed (scripts/install-deps.sh)")"
fi
