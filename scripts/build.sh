#!/bin/sh
# Configures (Release) and builds sosvr in build/, two jobs. Extra arguments go to CMake's configure step.
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j2
