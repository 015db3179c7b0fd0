#!/bin/sh
# The whole test suite (CPU and GL tests) under AddressSanitizer + UndefinedBehaviorSanitizer: builds build-san with
# clang-14 (the fuzz targets too, which scripts/fuzz.sh can then reuse: SOSVR_FUZZ_BUILD=build-san), runs ctest, and
# fails on any report. The GL tests run with every optional extension masked, so this run also covers the fallback
# paths (the plain suite covers the extensions). Usage: scripts/sanitize.sh [CTEST ARGS...]
set -eu
cd "$(dirname "$0")/.."

SOSVR_WITH_CLANG=1 ./scripts/setup.sh

# The xr tests talk to the Monado of the plain build tree (scripts/build-monado.sh), built once, not instrumented.
# Reports need file and line, not full debug information: -gline-tables-only compiles faster than -g.
cmake -S . -B build-san -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DSOSVR_FUZZ=ON -DSOSVR_BUILD_TESTS=ON -DSOSVR_BUILD_BENCH=OFF -DSOSVR_WERROR=ON \
  -DSOSVR_MONADO_MANIFEST="$PWD/build/monado/build/openxr_monado-dev.json"
cmake --build build-san -j2

# Mesa's software driver, preloaded so that it stays resident: eglTerminate would otherwise unload it before the
# leak check, and its live allocations would be reported as leaks from an unknown module (tests/sanitizer.supp).
driver=/usr/lib/"$(gcc -print-multiarch)"/dri/swrast_dri.so  # from libgl1-mesa-dri
[ -f "$driver" ] || { echo "sanitize: $driver not found (libgl1-mesa-dri)" >&2; exit 1; }
cd build-san
# Reports also go to files: image decoding captures stderr for a moment, and a report written while captured would
# be lost with the process (the test would fail without saying why). umockdev's preload library intercepts the same
# calls as ASan and the fake device's scripted reads stall under it; those three tests run in the plain suite.
reports=$PWD/sanitizer-reports
rm -rf "$reports" && mkdir -p "$reports"
status=0
LD_PRELOAD="$driver" \
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:log_path="$reports/report" \
LSAN_OPTIONS=suppressions="$PWD/../tests/sanitizer.supp":print_suppressions=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:log_path="$reports/report" \
SOSVR_DISABLE_GL_EXTENSIONS=GL_KHR_debug,GL_EXT_disjoint_timer_query,GL_OES_texture_float_linear \
  ctest -j2 --output-on-failure --timeout 900 -E '^hmd\.umockdev\.|^OpenXr\.' \
    ${SOSVR_JUNIT_DIR:+--output-junit "$SOSVR_JUNIT_DIR/sanitize.xml"} "$@" || status=$?
# The OpenXR tests load the OpenXR loader and Monado (and, through Vulkan, lavapipe) into sosvr's processes; those
# unload themselves at xrDestroyInstance and leave allocations behind whose frames are then "<unknown module>" (the
# loader 1.0.20 keeps 1.2 kB of its own per instance too), so there the leak check is off; ASan's memory errors and
# UBSan stay on.
LD_PRELOAD="$driver" \
ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:log_path="$reports/report" \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:log_path="$reports/report" \
SOSVR_DISABLE_GL_EXTENSIONS=GL_KHR_debug,GL_EXT_disjoint_timer_query,GL_OES_texture_float_linear \
  ctest -j2 --output-on-failure --timeout 900 -R '^OpenXr\.' ${SOSVR_JUNIT_DIR:+--output-junit "$SOSVR_JUNIT_DIR/sanitize-xr.xml"} "$@" \
  || status=$?
if grep -l -E "ERROR|runtime error" "$reports"/* > /dev/null 2>&1; then
  grep -h -E "^(==|SUMMARY|    #[0-9])|runtime error" "$reports"/* | head -60 >&2
  echo "sanitize: sanitizer reports above (all of them in build-san/sanitizer-reports/)" >&2
  exit 1
fi
[ "$status" -eq 0 ] || exit "$status"
echo "sanitize: the suite is clean under ASan + UBSan"
