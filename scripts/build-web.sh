#!/usr/bin/env bash
# Builds the page of docs/web.md into build/web/:
#   index.html   the page (uPlot, its CSS and script and the shipped scenarios inlined)
#   flexarm.js   the simulator compiled to WebAssembly (the wasm embedded as base64) and the
#                `flexarm` JavaScript API (web/api.js)
# Steps: the wasm dependencies (scripts/build-web-deps.sh: Debian's emscripten, SUNDIALS and
# yaml-cpp from Debian's source packages, once), the npm packages of web/package-lock.json into
# build/web-npm/ (npm ci: the pinned versions, each checked against its integrity hash), the
# CMake build of web/CMakeLists.txt in build/web-cmake/ (the same sources as the native build),
# then the page. A second run rebuilds only what changed.
# FLEXARM_WEB_JOBS: parallel compile jobs (default 2); compiles run under `nice -n 10`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=${FLEXARM_WEB_JOBS:-2}
log() { printf 'build-web: %s\n' "$*"; }
start=$SECONDS

scripts/build-web-deps.sh
# shellcheck source=/dev/null
source build/web-deps/env.sh

# --- npm: uPlot, pinned and checked ---------------------------------------------------------------
npm_dir=build/web-npm
uplot_dist=$npm_dir/node_modules/uplot/dist
if ! cmp -s web/package-lock.json "$npm_dir/package-lock.json" || [[ ! -f $uplot_dist/uPlot.iife.min.js ]]; then
  if ! command -v npm > /dev/null; then
    log "error: npm is missing (Debian: apt-get install npm; or NodeSource's nodejs)"
    exit 1
  fi
  log "npm ci in $npm_dir (web/package-lock.json)"
  rm -rf "$npm_dir"
  mkdir -p "$npm_dir"
  cp web/package.json web/package-lock.json "$npm_dir/"
  # npm ci installs exactly the lock file's versions and refuses a tarball whose sha512 differs
  # from the lock's integrity; no scripts run.
  (cd "$npm_dir" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
fi

# --- The WebAssembly module -----------------------------------------------------------------------
cmake_dir=build/web-cmake
if [[ ! -f $cmake_dir/CMakeCache.txt ]]; then
  log "configuring $cmake_dir"
  # emcmake's default emulator is "node;--experimental-wasm-threads", which node 20 rejects.
  nice -n 10 emcmake cmake -S web -B "$cmake_dir" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_FIND_ROOT_PATH="$FLEXARM_WEB_PREFIX" -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node \
    -DFLEXARM_WEB_EH_FLAG="$FLEXARM_WEB_EH_FLAG" > "$root/build/web-cmake.configure.log" 2>&1 ||
    { tail -30 "$root/build/web-cmake.configure.log"; exit 1; }
fi
log "building the module in $cmake_dir"
nice -n 10 cmake --build "$cmake_dir" --parallel "$jobs"

# --- The page -------------------------------------------------------------------------------------
out=build/web
mkdir -p "$out"
cp "$cmake_dir/flexarm.js" "$out/flexarm.js"
node web/build-page.mjs "$root" "$uplot_dist" "$out"
total=$(du -cb "$out"/* | tail -1 | cut -f1)
log "done after $((SECONDS - start)) s: $out ($(cd "$out" && echo *): $total bytes)"
if [[ $total -gt 2000000 ]]; then
  log "error: build/web holds $total bytes, more than the 2 MB the page may take"
  exit 1
fi
