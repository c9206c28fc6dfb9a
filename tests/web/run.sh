#!/usr/bin/env bash
# The page's tests (docs/web.md), after scripts/build-web.sh and the native Release build:
#   1. the WebAssembly build's number text (src/flexarm/common/shortest_digits.hpp) against the
#      native std::to_chars on a million-odd doubles (tests/web/shortest_check.cpp, built natively);
#   2. build/web/index.html in headless Chromium (Debian's /usr/bin/chromium, driven by
#      puppeteer-core from npm, pinned by tests/web/package-lock.json and installed into
#      build/web-test/): study 2's flexarm run against the native `flexarm run` on the same
#      scenario (as shipped, and integrated at rtol 1e-10), modes and shaper against the native
#      commands, errors, a slider, the time of a run (tests/web/test_page.mjs).
# Usage: tests/web/run.sh [NATIVE_BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
native=$(cd "${1:-build/release}" && pwd)
log() { printf 'web tests: %s\n' "$*"; }
start=$SECONDS

for needed in build/web/index.html build/web/flexarm.js "$native/flexarm" /usr/bin/chromium; do
  if [[ ! -e $needed ]]; then
    log "error: $needed is missing (scripts/build-web.sh, scripts/build.sh; chromium: apt-get install chromium)"
    exit 1
  fi
done

# --- 1. Number text -------------------------------------------------------------------------------
work=$(mktemp -d /tmp/flexarm-web-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
dragonbox=$(dpkg -L libdragonbox-dev 2>/dev/null | grep '/dragonbox/dragonbox\.h$' | head -1 || true)
if [[ -z $dragonbox ]]; then
  log "error: libdragonbox-dev is missing (scripts/build-web-deps.sh installs it)"
  exit 1
fi
g++ -std=c++20 -O2 -Wall -Wextra -Wpedantic -Isrc -isystem "$(dirname "$(dirname "$dragonbox")")" \
  tests/web/shortest_check.cpp -o "$work/shortest_check"
"$work/shortest_check" 1000000

# --- 2. The page in Chromium ----------------------------------------------------------------------
modules=build/web-test
if ! cmp -s tests/web/package-lock.json "$modules/package-lock.json" ||
   [[ ! -d $modules/node_modules/puppeteer-core ]]; then
  log "npm ci in $modules (tests/web/package-lock.json)"
  rm -rf "$modules"
  mkdir -p "$modules"
  cp tests/web/package.json tests/web/package-lock.json "$modules/"
  # The lock's versions exactly, each tarball checked against its sha512; no install scripts (so
  # no browser download: the test drives Debian's chromium).
  (cd "$modules" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
fi

# The native references: `flexarm run`, `flexarm modes`, `flexarm shaper` and a refusal.
scenario=scenarios/semicircle_flexible.yaml
"$native/flexarm" run "$scenario" -o "$work/native" -q
# The same scenario integrated tightly: where the two builds' rounding no longer shows.
sed -e 's/^  rtol: .*/  rtol: 1.0e-10/' -e 's/^  atol: .*/  atol: 1.0e-12/' "$scenario" > "$work/tight.yaml"
if ! grep -q '^  rtol: 1.0e-10' "$work/tight.yaml" || ! grep -q '^  atol: 1.0e-12' "$work/tight.yaml"; then
  log "error: $scenario has no simulation.rtol/atol lines to tighten"
  exit 1
fi
"$native/flexarm" run "$work/tight.yaml" -o "$work/tight" -q
"$native/flexarm" modes "$scenario" --theta 0.3,-0.6 > "$work/modes.json"
"$native/flexarm" shaper --type zvd --frequency 1.5 --damping 0.05 --json > "$work/shaper.json"
printf 'arm:\n  links: [\n' > "$work/broken.yaml"
if "$native/flexarm" run "$work/broken.yaml" -o "$work/broken" 2> "$work/broken.txt"; then
  log "error: the native tool ran a broken scenario"
  exit 1
fi

FLEXARM_WEB_TEST_MODULES=$root/$modules/node_modules node tests/web/test_page.mjs \
  --page "$root/build/web/index.html" --scenario "$scenario" --native "$work/native" \
  --tight-scenario "$work/tight.yaml" --tight-native "$work/tight" \
  --modes "$work/modes.json" --shaper "$work/shaper.json" \
  --broken "$work/broken.yaml" --broken-message "$work/broken.txt"
log "passed in $((SECONDS - start)) s"
