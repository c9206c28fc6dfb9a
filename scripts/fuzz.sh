#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang++, AddressSanitizer and UndefinedBehaviorSanitizer
# into build/fuzz, then runs each for SECONDS (default 300) on a copy of its seed corpus.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]     TARGET: scenario, shaper (default both)
# A finding stops its fuzzer and leaves the input as build/fuzz/findings/<target>/crash-*,
# leak-*, timeout-* or oom-*; the script then exits 1. New inputs that add coverage are kept in
# build/fuzz/corpus/<target> (the seeds in fuzz/corpus stay as they are).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
seconds=${1:-300}
shift || true
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(scenario shaper)
jobs=${FLEXARM_FUZZ_BUILD_JOBS:-$(nproc)}

FLEXARM_WITH_PYTHON=0 scripts/install-deps.sh
if ! command -v clang++ > /dev/null ||
   ! dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed"; then
  echo "flexarm: installing clang and libclang-rt-14-dev (libFuzzer)"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev
fi

build=build/fuzz
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFLEXARM_BUILD_FUZZERS=ON -DFLEXARM_SANITIZE=ON \
  -DFLEXARM_BUILD_TESTS=OFF -DFLEXARM_BUILD_BENCHMARKS=OFF -DFLEXARM_BUILD_PYTHON=OFF > /dev/null
binaries=()
for target in "${targets[@]}"; do
  case "$target" in
    scenario) binaries+=(scenario_fuzzer) ;;
    shaper) binaries+=(shaper_cli_fuzzer) ;;
    *) echo "fuzz.sh: unknown target '$target' (expected scenario or shaper)" >&2; exit 2 ;;
  esac
done
cmake --build "$build" -j "$jobs" --target "${binaries[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for target in "${targets[@]}"; do
  binary=$build/fuzz/$([[ $target == scenario ]] && echo scenario_fuzzer || echo shaper_cli_fuzzer)
  corpus=$build/corpus/$target
  findings=$build/findings/$target
  mkdir -p "$corpus" "$findings"
  cp -n fuzz/corpus/"$target"/* "$corpus"/ 2> /dev/null || true
  dictionary=()
  [[ -f fuzz/$target.dict ]] && dictionary=(-dict="fuzz/$target.dict")
  echo "flexarm: fuzzing $target for $seconds s (log: $build/$target.log)"
  if "$binary" "${dictionary[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=4096 -print_final_stats=1 -artifact_prefix="$findings/" \
       "$corpus" > "$build/$target.log" 2>&1; then
    grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$build/$target.log" | tail -2 || true
  else
    echo "flexarm: the $target fuzzer found a problem:" >&2
    tail -40 "$build/$target.log" >&2
    ls -l "$findings" >&2
    status=1
  fi
done
exit "$status"
