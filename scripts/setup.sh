#!/bin/sh
# Installs exactly the Debian packages sosvr needs to build and test. Idempotent; runs as root or through sudo.
set -eu

PACKAGES="
  cmake ninja-build pkg-config g++ ccache
  libegl-dev libgles-dev libgl1-mesa-dri
  libglm-dev libopenimageio-dev nlohmann-json3-dev
  libhidapi-dev libusb-1.0-0-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev
  glslang-tools umockdev
  fonts-dejavu-core
  libx11-dev libxrandr-dev xvfb
  libopenxr-dev
  libavformat-dev libavcodec-dev libavutil-dev
"

# SOSVR_WITH_BLENDER=1 (CI sets it) adds Debian's Blender, about 100 MB, for the tests that check sosvr against
# Cycles (tests/blender/); without it those tests skip and say so.
if [ "${SOSVR_WITH_BLENDER:-0}" = "1" ]; then
  PACKAGES="$PACKAGES blender"
fi
# SOSVR_WITH_CLANG=1 (scripts/fuzz.sh, scripts/sanitize.sh) adds clang-14 with libFuzzer and the sanitizer runtimes.
if [ "${SOSVR_WITH_CLANG:-0}" = "1" ]; then
  PACKAGES="$PACKAGES clang-14 libclang-rt-14-dev"
fi

# SOSVR_WITH_MONADO=1 (scripts/build-monado.sh) adds what building Monado, the OpenXR runtime of the xr tests, needs
# (../shared/third_party/monado/NOTES.md): Vulkan headers, lavapipe and the runtime's own libraries.
if [ "${SOSVR_WITH_MONADO:-0}" = "1" ]; then
  PACKAGES="$PACKAGES build-essential python3 libeigen3-dev libvulkan-dev mesa-vulkan-drivers libgl-dev libxcb-randr0-dev
    libudev-dev libegl1-mesa-dev libgles2-mesa-dev libgbm-dev libwayland-dev libxxf86vm-dev libbsd-dev libcjson-dev libglvnd-dev"
fi

# Installed for this machine's architecture (or architecture-independent): an arm64 copy from the cross build
# (scripts/cross-arm64.sh) does not count, and where the two cannot coexist (OpenImageIO) apt swaps them back.
native=$(dpkg --print-architecture)
missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status} ${Architecture}\n' "$p" 2>/dev/null | grep -Eq "install ok installed ($native|all)$"; then
    missing="$missing $p"
  fi
done

# ccache keeps builds of the project's clones (CI's included) on this machine: room for the native, sanitizer and
# arm64 builds together.
cache_size() { command -v ccache > /dev/null && ccache --max-size=8G > /dev/null || true; }

if [ -z "$missing" ]; then
  cache_size
  echo "setup: all packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
echo "setup: installing$missing"
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
# shellcheck disable=SC2086
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
cache_size
