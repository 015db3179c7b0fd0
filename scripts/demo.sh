#!/bin/sh
# Quick start, part one: installs what is needed, builds, and runs the main job on the built-in default.
# Today the main job is `sosvr probe` (is this GL driver fit for the renderer?); the renderer turns it into a real demo.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
./build/apps/sosvr probe --no-extensions
