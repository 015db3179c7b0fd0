#!/bin/sh
# ARM deployment check (and CI's second stage): installs the aarch64 cross toolchain, qemu and the arm64 -dev
# packages beside the host's, cross-builds sosvr into build-arm64/, and runs the test suite on arm64 under qemu,
# GL tests on arm64 llvmpipe included (less five image-quality measurements: see below). Runs as root or through
# sudo.
# With --fetch-only it only downloads the packages it would install (CI does that in the background while the native
# stages build, then installs from apt's cache).
set -eu
cd "$(dirname "$0")/.."
. scripts/lib/test-selections.sh
fetch_only=0
if [ "${1:-}" = "--fetch-only" ]; then fetch_only=1; shift; fi

if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi

# Host tools (CMake and Ninja drive the build, glslangValidator checks the shaders offline) and the
# architecture-independent headers (GLM, nlohmann-json, CLI11); then the cross compiler, qemu and the arm64 libraries.
PACKAGES="
  cmake ninja-build pkg-config glslang-tools libglm-dev nlohmann-json3-dev libcli11-dev fonts-dejavu-core xvfb
  g++-aarch64-linux-gnu qemu-user
  libegl-dev:arm64 libgles-dev:arm64 libgl1-mesa-dri:arm64
  libopenimageio-dev:arm64 libhidapi-dev:arm64 libusb-1.0-0-dev:arm64 zlib1g-dev:arm64
  libgtest-dev:arm64 libgmock-dev:arm64
  libx11-dev:arm64 libxrandr-dev:arm64
  libopenxr-dev:arm64
  libavformat-dev:arm64 libavcodec-dev:arm64 libavutil-dev:arm64
"
missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then missing="$missing $p"; fi
done
if [ -n "$missing" ]; then
  echo "cross-arm64: installing$missing"
  # Multiarch: arm64 packages install next to amd64 (apt upgrades amd64 libc6 and Mesa to matching versions). The
  # one exception: arm64 OpenImageIO replaces the amd64 one (their GDAL and OpenCV dependencies cannot coexist);
  # scripts/setup.sh swaps it back for native builds.
  $SUDO dpkg --add-architecture arm64
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
  [ "$fetch_only" -eq 1 ] && download="--download-only" || download=""
  # shellcheck disable=SC2086
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $download $missing
fi
[ "$fetch_only" -eq 0 ] || exit 0

cmake -S . -B build-arm64 -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$PWD/toolchains/aarch64-linux-gnu.cmake" \
  -DSOSVR_WERROR=ON -DSOSVR_BUILD_BENCH=OFF
cmake --build build-arm64 -j2

qemu-aarch64 build-arm64/apps/sosvr --version
echo "cross-arm64: sosvr probe on arm64 under qemu:"
qemu-aarch64 build-arm64/apps/sosvr probe > build-arm64/probe.txt
head -4 build-arm64/probe.txt

cd build-arm64
# Under qemu, what can differ by architecture (the rest runs natively, on two drivers): every CPU test (geometry,
# parsers, metrics and fusion in arm64's floating point; the umockdev tests skip, since the arm64 program cannot load
# umockdev's host preload library), the GL tests that hold arm64 llvmpipe's shaders and limits to the
# double-precision CPU reference and to what the renderer requires, and `sosvr selftest` as an integrator runs it
# (ARM64_GL_TESTS in scripts/lib/test-selections.sh). The image-quality, window, player and work-counting
# GL tests test what the native run's shaders share with these; they took 1973 test-seconds here, about 16 minutes.
# Options after the script name go to both ctest runs.
ctest -j2 --output-on-failure -L cpu ${SOSVR_JUNIT_DIR:+--output-junit "$SOSVR_JUNIT_DIR/arm64-cpu.xml"} "$@"
# `sosvr selftest` takes as long under qemu as the other GL tests together (182 s against 199 s here), and a fresh
# tree gives ctest no costs to order by: it runs on one core while the rest run on the other.
ctest --output-on-failure -L gl -R '^cli\.selftest$' ${SOSVR_JUNIT_DIR:+--output-junit "$SOSVR_JUNIT_DIR/arm64-selftest.xml"} "$@" &
selftest=$!
status=0
ctest --output-on-failure -L gl -R "$ARM64_GL_TESTS" -E '^cli\.selftest$' ${SOSVR_JUNIT_DIR:+--output-junit "$SOSVR_JUNIT_DIR/arm64-gl.xml"} "$@" \
  || status=$?
wait "$selftest" || status=$?
exit "$status"
