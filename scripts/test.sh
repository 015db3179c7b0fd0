#!/bin/sh
# Quick start, part two (and CI): installs what is needed, builds with warnings as errors, runs the whole test suite.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh -DSOSVR_WERROR=ON
cd build
ctest -j2 --output-on-failure --timeout 600
