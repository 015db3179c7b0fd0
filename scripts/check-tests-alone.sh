#!/bin/sh
# Runs every CLI test on its own, each in a test folder as a fresh build leaves it (every test's own folder and the
# fixtures' outputs removed first): a test that reads what another wrote, without requiring it as a fixture, fails
# here. About 4 minutes for the 130 CLI tests. Usage: scripts/check-tests-alone.sh [BUILD] [CTEST-REGEX]
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
selection=${2:-^cli\\.}
[ -f "$build/CTestTestfile.cmake" ] || { echo "check-tests-alone: $build has no tests: build it first" >&2; exit 1; }
cd "$build"
failed=0
total=0
for name in $(ctest -N -R "$selection" | sed -n 's/^ *Test *#[0-9]*: //p'); do
  rm -rf tests/cli_out tests/cli_fixtures && mkdir -p tests/cli_out tests/cli_fixtures
  total=$((total + 1))
  pattern=$(printf '%s' "$name" | sed 's/[.[\]*+?()|^$]/\\&/g')
  if ! ctest -R "^$pattern\$" --output-on-failure --timeout 600 > "Testing/alone.log" 2>&1; then
    echo "check-tests-alone: $name fails when run on its own:" >&2
    tail -20 Testing/alone.log >&2
    failed=$((failed + 1))
  fi
done
echo "check-tests-alone: $((total - failed)) of $total tests pass on their own"
[ "$failed" -eq 0 ]
