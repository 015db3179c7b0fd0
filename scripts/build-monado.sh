#!/bin/sh
# Builds Monado, the OpenXR runtime the xr tests talk to, once into BUILD_DIR/monado (default build/monado): its
# source is ../shared/third_party/monado/ (not packaged for Debian 12; NOTES.md there says what and why), built with
# only what a headless test needs: the null compositor on Mesa's lavapipe and the simulated HMD, no service. A test
# dependency only: sosvr never links it. CTest finds it at BUILD_DIR/monado/openxr_monado-dev.json.
# Usage: scripts/build-monado.sh [BUILD_DIR]
set -eu
cd "$(dirname "$0")/.."
build_dir=$(cd "${1:-build}" 2>/dev/null && pwd) || { echo "build-monado: ${1:-build} is not a build folder" >&2; exit 1; }
third_party=${SOSVR_THIRD_PARTY:-$(pwd)/../shared/third_party}/monado
tarball=$third_party/monado-f8e58ef6.tar.xz
patch_file=$third_party/null-compositor-only.patch
[ -f "$tarball" ] || { echo "build-monado: $tarball not found" >&2; exit 1; }

SOSVR_WITH_MONADO=1 ./scripts/setup.sh

out=$build_dir/monado
manifest=$out/build/openxr_monado-dev.json
stamp=$out/source.sha256
sum=$(cat "$tarball" "$patch_file" | sha256sum | cut -d' ' -f1)
if [ -f "$manifest" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$sum" ]; then
  echo "build-monado: $manifest is current"
  exit 0
fi

rm -rf "$out" && mkdir -p "$out/src"
tar -xJf "$tarball" -C "$out/src" --strip-components=1
(cd "$out/src" && patch -p1 -s < "$patch_file")

off=""
for d in ANDROID ARDUINO DAYDREAM DEPTHAI EUROC HANDTRACKING HDK HYDRA ILLIXR NS OHMD OPENGLOVES PSMV PSVR QWERTY REALSENSE \
         REMOTE RIFT_S SIMULAVR SURVIVE TWRAP ULV2 VF VIVE WMR; do
  off="$off -DXRT_BUILD_DRIVER_$d=OFF"
done
# Through ccache where installed (cmake/Ccache.cmake says why), paths hashed relative to the checkout's parent.
launcher=""
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="$(cd .. && pwd)" CCACHE_NOHASHDIR=1
  launcher="-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
fi
# shellcheck disable=SC2086
cmake -S "$out/src" $launcher -B "$out/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DXRT_FEATURE_SERVICE=OFF -DXRT_FEATURE_IPC=OFF -DXRT_FEATURE_COMPOSITOR_MAIN=OFF -DXRT_FEATURE_COMPOSITOR_NULL=ON \
  -DXRT_HAVE_EGL=ON -DXRT_HAVE_OPENGLES=ON -DXRT_HAVE_OPENGL=ON -DXRT_BUILD_DRIVER_SIMULATED=ON $off \
  -DXRT_FEATURE_STEAMVR_PLUGIN=OFF -DXRT_BUILD_SAMPLES=OFF -DBUILD_TESTING=OFF -DXRT_HAVE_SDL2=OFF -DXRT_HAVE_OPENCV=OFF \
  -DXRT_FEATURE_WINDOW_PEEK=OFF -DXRT_HAVE_GST=OFF -DXRT_HAVE_FFMPEG=OFF -DXRT_HAVE_LIBUVC=OFF -DXRT_HAVE_JPEG=OFF > "$out/configure.log"
cmake --build "$out/build" -j2 > "$out/build.log" || { tail -40 "$out/build.log" >&2; exit 1; }
[ -f "$manifest" ] || { echo "build-monado: the build did not make $manifest" >&2; exit 1; }
echo "$sum" > "$stamp"
echo "build-monado: built $manifest"
