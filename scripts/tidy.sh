#!/usr/bin/env bash
# clang-tidy with the repository's .clang-tidy on the C++ sources (the Release build's
# compile_commands.json): the files given, or those changed since the ref in $FLEXARM_TIDY_BASE
# (default: origin/main if it exists, else HEAD~1), or every source with --all. Exits non-zero
# when clang-tidy reports a warning.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
database=build/release
if [[ ! -f $database/compile_commands.json ]]; then
  scripts/build.sh
fi
files=()
if [[ $# -gt 0 && $1 == --all ]]; then
  mapfile -t files < <(git ls-files 'src/*.cpp' 'python/src/*.cpp')
elif [[ $# -gt 0 ]]; then
  files=("$@")
else
  base=${FLEXARM_TIDY_BASE:-}
  if [[ -z $base ]]; then
    base=$(git rev-parse --verify -q origin/main || git rev-parse HEAD~1)
  fi
  mapfile -t files < <(git diff --name-only --diff-filter=d "$base" -- 'src/*.cpp' 'python/src/*.cpp')
fi
if [[ ${#files[@]} -eq 0 ]]; then
  echo "tidy: no C++ sources to check"
  exit 0
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
for file in "${files[@]}"; do
  clang-tidy -p "$database" --quiet "$file" >>"$log" 2>/dev/null || status=1
done
if grep -q "warning:" "$log"; then
  grep -A3 "warning:" "$log"
  exit 1
fi
echo "tidy: ${#files[@]} files clean"
exit $status
