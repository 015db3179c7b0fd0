#!/bin/sh
# Quick start, part one: installs what is needed, builds (Release), and runs the main job on the built-in default:
# checks the GL driver, ray-traces the paper's `study` scene into an SOS, renders a short stereo head trajectory with
# the 6-DoF renderer, writes the frames to out/demo and prints per-stage timing and quality against ground truth.
set -eu
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
./build/apps/sosvr probe --no-extensions
./build/apps/sosvr make-scene --scene study --size 2048x1024 --out out/study
./build/apps/sosvr render --sos out/study --synthetic 6 --out out/demo --gt
