#!/usr/bin/env bash
# Installs what is missing and builds the Release preset (tools, tests, benchmarks).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release --parallel "$(nproc)"
