#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (the `sanitize`
# preset, build/sanitize). Any report of either sanitizer fails the test that triggered it.
# Usage: scripts/test-sanitize.sh [JOBS]   (JOBS defaults to 2)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=${1:-$(nproc)}
FLEXARM_WITH_PYTHON=0 scripts/install-deps.sh
# Leaks are errors (detect_leaks=1 is ASan's default on Linux; said here so it stays so), and any
# undefined behaviour aborts with a stack trace instead of a warning that a test could miss.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cmake --preset sanitize > /dev/null
cmake --build --preset sanitize -j "$jobs"
ctest --preset sanitize -j "$jobs"
