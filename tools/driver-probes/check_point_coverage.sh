#!/bin/sh
# driver.point_coverage: runs the point_coverage probe and checks the driver against docs/portability.md: every point
# covers the pixels OpenGL ES 3.0.6 section 3.4.1 gives, or, on Mesa 22.3's softpipe, its documented 1/8-pixel bias
# (-0.125 px in x, +0.125 px in y, at every size) and no wrong point once moved by it, as sosvr's splat moves them.
# Usage: check_point_coverage.sh EMULATOR PROBE (EMULATOR may be empty).
set -u
emulator=$1
probe=$2
out=$($emulator "$probe" 2>&1)
status=$?
printf '%s\n' "$out"
driver=$(printf '%s\n' "$out" | head -1)
moved_wrong=$(printf '%s\n' "$out" | grep "moved by" | grep -vc ":    0 of")
case $driver in
  softpipe*)
    steps=$(printf '%s\n' "$out" | grep -c "steps")
    biased=$(printf '%s\n' "$out" | grep -c "steps -0.125 px in x and +0.125 px in y")
    [ "$status" -eq 1 ] && [ "$steps" -gt 0 ] && [ "$biased" -eq "$steps" ] && [ "$moved_wrong" -eq 0 ] && {
      echo "driver.point_coverage: softpipe's documented bias, and moved by it every point is right"
      exit 0
    }
    echo "driver.point_coverage: softpipe no longer rasterizes points as docs/portability.md says: update the page" >&2
    exit 1 ;;
  *)
    [ "$status" -eq 0 ] && [ "$moved_wrong" -eq 0 ] && exit 0
    echo "driver.point_coverage: $driver covers other pixels than the specification's (above)" >&2
    exit 1 ;;
esac
