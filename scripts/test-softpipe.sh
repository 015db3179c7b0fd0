#!/bin/sh
# The GL tests on Mesa's softpipe, the second GLES implementation of CI's driver matrix (docs/portability.md): its
# own rasterizer, texture sampler and shader interpreter, in libgl1-mesa-dri beside llvmpipe, chosen by
# GALLIUM_DRIVER. Runs in an existing build folder (default build/, as scripts/test.sh leaves it); each GL test
# program prints the driver it got and fails when it is not softpipe (SOSVR_EXPECT_GL_DRIVER). Softpipe runs
# sosvr's passes 5-10x slower than llvmpipe, hence the longer limits (SOSVR_TIME_FACTOR scales the CLI tests').
# Left out, by name: the OpenXR sessions, which Monado cannot create on softpipe (SOFTPIPE_EXCLUDED in
# scripts/lib/test-selections.sh); the xr tests that need no session run. Options after the script name go to ctest.
# Usage: scripts/test-softpipe.sh [CTEST ARGS...]
set -eu
cd "$(dirname "$0")/.."
. scripts/lib/test-selections.sh
[ -f build/CTestTestfile.cmake ] || { echo "test-softpipe: build/ has no tests: run scripts/test.sh first" >&2; exit 1; }
cd build
GALLIUM_DRIVER=softpipe SOSVR_EXPECT_GL_DRIVER=softpipe SOSVR_TIME_FACTOR=3 \
  ctest -L gl -E "$SOFTPIPE_EXCLUDED" -j2 --output-on-failure --timeout 1200 ${SOSVR_JUNIT_DIR:+--output-junit "$SOSVR_JUNIT_DIR/softpipe.xml"} "$@"
