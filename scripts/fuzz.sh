#!/bin/sh
# Fuzzes every parser: builds the libFuzzer targets of fuzz/ with clang-14, ASan and UBSan in build-fuzz/, then runs
# each for SECONDS (default 60) from its seed corpus (fuzz/corpus/TARGET, copied: the repository's corpus is not
# changed). Any crash, leak, timeout or sanitizer report fails the script and leaves the input in build-fuzz/.
# Leaks inside libraries are suppressed by tests/sanitizer.supp, each with its reason.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -eu
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
[ $# -gt 0 ] && shift
TARGETS=${*:-"fuzz_blender_manifest fuzz_capture fuzz_csv fuzz_hid_reports fuzz_image fuzz_knobs_json fuzz_raw_yuv fuzz_sos_manifest fuzz_usbmon fuzz_viewer_profile"}

SOSVR_WITH_CLANG=1 ./scripts/setup.sh

# SOSVR_FUZZ_BUILD names an existing sanitizer build to reuse (CI: scripts/sanitize.sh's build-san, which builds
# the targets too); otherwise build-fuzz holds just the libraries and the targets.
BUILD=${SOSVR_FUZZ_BUILD:-build-fuzz}
if [ "$BUILD" = build-fuzz ]; then
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DSOSVR_FUZZ=ON -DSOSVR_BUILD_TESTS=OFF -DSOSVR_BUILD_BENCH=OFF -DSOSVR_WERROR=ON
fi
# shellcheck disable=SC2086
cmake --build "$BUILD" -j2 --target $TARGETS

# One target: its corpus copied, fuzzed for SECONDS_EACH, its stats printed; non-zero on any finding.
fuzz_target() {
  target=$1
  corpus=build-fuzz/corpus/$target
  mkdir -p "$corpus" build-fuzz/findings
  cp fuzz/corpus/"$target"/* "$corpus"/
  log=build-fuzz/findings/$target.log
  # Sanitizer reports go to files: image decoding captures stderr (to fold a library's complaint into one line),
  # and a report written there while captured would be lost with the process.
  reports=$PWD/build-fuzz/findings/$target.sanitizer
  rm -f "$reports".*
  if ! ASAN_OPTIONS=log_path="$reports" UBSAN_OPTIONS=log_path="$reports":print_stacktrace=1 \
      LSAN_OPTIONS=suppressions=tests/sanitizer.supp:print_suppressions=0 "$BUILD"/fuzz/"$target" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix=build-fuzz/findings/"$target"- "$corpus" > "$log" 2>&1; then
    grep -E "^(==|SUMMARY|artifact_prefix|Test unit written)" "$log" | head -20 >&2 || true
    cat "$reports".* 2>/dev/null | grep -E "^(==|SUMMARY|    #[0-9])" | head -30 >&2 || true
    echo "fuzz: $target failed; the input and the full log are in build-fuzz/findings/" >&2
    return 1
  fi
  echo "fuzz: $target for $SECONDS_EACH s: $(grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "$log" | tr '\n' ' ')"
}

# Two targets at a time (libFuzzer runs one process per target, and there are two cores): the same time for each
# target in half the wall time.
set -- $TARGETS
failed=0
while [ $# -gt 0 ]; do
  fuzz_target "$1" & first=$!
  second=""
  if [ $# -gt 1 ]; then fuzz_target "$2" & second=$!; fi
  wait "$first" || failed=1
  if [ -n "$second" ]; then wait "$second" || failed=1; fi
  shift; [ $# -gt 0 ] && shift
done
[ "$failed" -eq 0 ] || exit 1
echo "fuzz: all targets clean"
