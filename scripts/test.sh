#!/bin/sh
# Quick start, part two (and CI): installs what is needed, builds with warnings as errors, builds the OpenXR runtime
# the xr tests talk to (Monado, from ../shared/third_party: once, about 2 minutes), runs the whole test suite.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh -DSOSVR_WERROR=ON
./scripts/build-monado.sh build
cd build
# SOSVR_JUNIT_DIR (CI's stage tally) collects the results as JUnit.
ctest -j2 --output-on-failure --timeout 600 ${SOSVR_JUNIT_DIR:+--output-junit "$SOSVR_JUNIT_DIR/native.xml"}
