#!/usr/bin/env bash
# flexarm installed as a user would install it, and used with the build tree moved away:
#   cmake --install build/release --prefix P, then, with build/release renamed,
#   - examples/cpp and docs/tutorial.md's C++ program built against P with find_package(flexarm)
#     and run,
#   - P/bin/flexarm --version and P/bin/flexarm reproduce (every study, report.html),
#   - import flexarm from P with Debian's python3, and examples/python run,
#   - no installed file names the source or the build tree.
# Usage: tests/install/test_install.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$root/build/release}" && pwd)
work=$(mktemp -d /tmp/flexarm-install-test.XXXXXX)
prefix=$work/prefix
moved=$build.moved-by-install-test

restore() {
  if [[ -d $moved ]]; then
    mv "$moved" "$build"
  fi
  rm -rf "$work"
}
trap restore EXIT

fail() {
  echo "test_install: FAILED: $*" >&2
  exit 1
}

echo "test_install: installing into $prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
[[ -x $prefix/bin/flexarm ]] || fail "no $prefix/bin/flexarm"
[[ -f $prefix/include/flexarm/flexarm.hpp ]] || fail "no public header"
[[ -f $prefix/lib/cmake/flexarm/flexarmConfig.cmake ]] || fail "no CMake package"
[[ -f $prefix/share/flexarm/scenarios/studies/2_semicircle.yaml ]] || fail "no study manifests"
[[ -f $prefix/lib/python3/dist-packages/flexarm/__init__.py ]] || fail "no Python package"
if grep -rIl -e "$root" -e "$build" "$prefix" > "$work/leaks.txt" ||
   grep -rl -e "$root/src" -e "$build" "$prefix/bin" "$prefix/lib" >> "$work/leaks.txt"; then
  fail "installed files name the source or build tree: $(sort -u "$work/leaks.txt" | tr '\n' ' ')"
fi

mv "$build" "$moved"
cd "$work"

echo "test_install: each public header compiles on its own against the prefix"
headers=$(cd "$prefix/include" && find flexarm -name '*.hpp' | sort)
[[ $(echo "$headers" | wc -l) -le 40 ]] || fail "more headers installed than the public API: $headers"
for private in io/yaml_reader.hpp simulate/sundials_operations.hpp studies/study.hpp sweep/sweep.hpp \
               cli/commands.hpp pipeline/derive.hpp common/format.hpp; do
  [[ ! -e $prefix/include/flexarm/$private ]] || fail "a private header is installed: $private"
done
mkdir -p "$work/headers"
echo "$headers" | while read -r header; do
  name=$(echo "$header" | tr '/.' '__')
  printf '#include <%s>\n' "$header" > "$work/headers/$name.cpp"
done
if ! ls "$work"/headers/*.cpp | xargs -P "$(nproc)" -I{} \
    g++ -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -I"$prefix/include" -I/usr/include/eigen3 {} \
    > "$work/headers.log" 2>&1; then
  fail "a public header does not compile alone: $(grep -m3 error "$work/headers.log")"
fi

echo "test_install: building examples/cpp against the prefix"
cmake -S "$root/examples/cpp" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  > "$work/example-configure.log"
cmake --build "$work/example" > "$work/example-build.log"
"$work/example/arm_example" "$prefix/share/flexarm/scenarios/semicircle_flexible.yaml" \
  > "$work/example.out"
grep -q "run: complete, 5001 rows" "$work/example.out" || fail "arm_example: $(cat "$work/example.out")"

echo "test_install: docs/tutorial.md's C++ program against the prefix"
mkdir -p "$work/tutorial"
/usr/bin/python3 - "$root/docs/tutorial.md" "$work/tutorial" <<'PYTHON' || fail "tutorial blocks"
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
cpp = re.findall(r"^```cpp\n(.*?)^```", text, flags=re.S | re.M)
cmake = re.findall(r"^```cmake\n(.*?)^```", text, flags=re.S | re.M)
assert len(cpp) == 1 and len(cmake) == 1, (len(cpp), len(cmake))
open(f"{sys.argv[2]}/tutorial.cpp", "w").write(cpp[0])
open(f"{sys.argv[2]}/CMakeLists.txt", "w").write(cmake[0])
PYTHON
cmake -S "$work/tutorial" -B "$work/tutorial/build" -DCMAKE_PREFIX_PATH="$prefix" \
  > "$work/tutorial-configure.log" || fail "tutorial configure: $(tail -5 "$work/tutorial-configure.log")"
cmake --build "$work/tutorial/build" > "$work/tutorial-build.log" 2>&1 ||
  fail "tutorial build: $(tail -20 "$work/tutorial-build.log")"
"$work/tutorial/build/tutorial" "$prefix/share/flexarm/scenarios/semicircle_flexible.yaml" \
  > "$work/tutorial.out" || fail "tutorial: $(cat "$work/tutorial.out")"
# The deflection-rate term takes some of the bending out: a lower peak than PD alone.
/usr/bin/python3 - "$work/tutorial.out" <<'PYTHON' || fail "tutorial output: $(cat "$work/tutorial.out")"
import re, sys
peaks = [float(x) for x in re.findall(r"peak tip deflection ([0-9.]+) mm", open(sys.argv[1]).read())]
assert len(peaks) == 2 and peaks[1] < peaks[0], peaks
PYTHON

echo "test_install: flexarm --version and reproduce from the prefix"
version=$("$prefix/bin/flexarm" --version)
[[ $version == "flexarm "* ]] || fail "--version printed '$version'"
"$prefix/bin/flexarm" reproduce -o "$work/reproduce" > "$work/reproduce.log" 2>&1 ||
  fail "reproduce: $(tail -5 "$work/reproduce.log")"
grep -q "figures and report in" "$work/reproduce.log" || fail "no report.html: $(tail -3 "$work/reproduce.log")"
[[ -s $work/reproduce/report.html && -s $work/reproduce/report.md ]] || fail "no report"
/usr/bin/python3 - "$work/reproduce/report.html" <<'PYTHON' || fail "report.html does not embed its figures"
import re, sys
page = open(sys.argv[1], encoding="utf-8").read()
images = re.findall(r'<img [^>]*src="([^"]+)"', page)
assert len(images) >= 10, len(images)
assert all(src.startswith("data:image/") for src in images), [s[:40] for s in images]
PYTHON

echo "test_install: the Python package from the prefix"
export PYTHONPATH=$prefix/lib/python3/dist-packages
/usr/bin/python3 -c "import flexarm, sys; assert flexarm.__file__.startswith(sys.argv[1]), flexarm.__file__" \
  "$prefix" || fail "import flexarm"
/usr/bin/python3 "$root/examples/python/payload_study.py" > "$work/payload_study.out"
[[ $(grep -c "peak deflection" "$work/payload_study.out") == 6 ]] ||
  fail "payload_study.py: $(cat "$work/payload_study.out")"
echo "test_install: ok ($version)"
