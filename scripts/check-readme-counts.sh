#!/bin/sh
# Keeps the test figures that README.md and docs/ state true: counts what CTest registers in BUILD (default build/)
# and compares each count with the sentence that states it; exits 1 naming every figure that is off. A native build
# checks the suite's totals, the OpenXR, Blender and softpipe figures and the bad-input matrix; a cross build
# (scripts/cross-arm64.sh's build-arm64/) checks the arm64 stage's. CI runs it on both; so does the test
# docs.readme_counts_are_current. Usage: scripts/check-readme-counts.sh [BUILD]
set -eu
cd "$(dirname "$0")/.."
. scripts/lib/test-selections.sh
build=${1:-build}
[ -f "$build/CTestTestfile.cmake" ] || { echo "check-readme-counts: $build has no tests: build it first" >&2; exit 1; }

count() { (cd "$build" && ctest -N "$@" | sed -n 's/^Total Tests: //p'); }
# stated FILE SED-REGEX: the number the regex's group captures in FILE, read as one line (a sentence may wrap). The
# match is greedy from the left: a regex must not begin with its number (".*" would leave it only the last digit).
stated() { tr '\n' ' ' < "$1" | tr -s ' ' | sed -n "s/.*$2.*/\1/p" | head -1; }
status=0
# check WHAT FILE SED-REGEX ACTUAL
check() {
  figure=$(stated "$2" "$3")
  if [ -z "$figure" ]; then
    echo "check-readme-counts: $2 no longer states $1 where this script looks ('$3'): update one or the other" >&2
    status=1
  elif [ "$figure" != "$4" ]; then
    echo "check-readme-counts: $2 says $figure $1; $build registers $4" >&2
    status=1
  fi
}

if grep -q '^CMAKE_TOOLCHAIN_FILE:' "$build/CMakeCache.txt"; then
  arm64=$(($(count -L cpu) + $(count -L gl -R "$ARM64_GL_TESTS")))
  check "tests in the arm64 stage under qemu" README.md ' \([0-9][0-9]*\) tests: [0-9.]* minutes of CPU tests' "$arm64"
else
  check "tests in the suite" README.md 'runs everything: \([0-9][0-9]*\) tests (' "$(count)"
  check "CPU tests" README.md 'runs everything: [0-9]* tests (\([0-9][0-9]*\) CPU' "$(count -L cpu)"
  check "GL tests" README.md 'runs everything: [0-9]* tests ([0-9]* CPU, \([0-9][0-9]*\) GL)' "$(count -L gl)"
  check "Blender tests (those that run Blender)" README.md 'the \([0-9][0-9]*\) Blender tests skip' "$(count -R '^Blender(Room|Views|Animation)\.')"
  check "OpenXR tests" README.md 'the \([0-9][0-9]*\) OpenXR tests run against' "$(count -R '^OpenXr\.')"
  check "GL tests on softpipe" docs/portability.md 'all \([0-9][0-9]*\) GL tests it runs pass' "$(count -L gl -E "$SOFTPIPE_EXCLUDED")"
  check "CLI tests run alone" README.md 'check-tests-alone.sh` runs all \([0-9][0-9]*\) that way' "$(count -R '^cli\.')"
  cases=$(grep -c '^| `' docs/bad-input.md)
  check "bad-input cases" docs/bad-input.md '# Bad input: .* \([0-9][0-9]*\) cases\. | test |' "$cases"
  check "bad-input cases" README.md 'is the matrix of every CLI misuse and malformed input (\([0-9][0-9]*\) cases' "$cases"
fi
[ "$status" -eq 0 ] && echo "check-readme-counts: every test figure matches $build"
exit "$status"
