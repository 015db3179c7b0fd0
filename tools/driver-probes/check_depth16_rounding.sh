#!/bin/sh
# driver.depth16_rounding: runs the depth16_rounding probe: every stored code one of the two OpenGL ES 3.0.6 section
# 2.1.6.2 allows, and on Mesa 22.3's softpipe rounded toward zero, as docs/portability.md says (llvmpipe rounds to
# nearest). Usage: check_depth16_rounding.sh EMULATOR PROBE (EMULATOR may be empty).
set -u
out=$($1 "$2" 2>&1)
status=$?
printf '%s\n' "$out"
[ "$status" -eq 0 ] || { echo "driver.depth16_rounding: a depth code neither neighbour of the value (above)" >&2; exit 1; }
case $(printf '%s\n' "$out" | head -1) in
  softpipe*)
    printf '%s\n' "$out" | grep -q " 0 rounded to nearest and 85 toward zero" && exit 0
    echo "driver.depth16_rounding: softpipe no longer rounds toward zero as docs/portability.md says: update the page" >&2
    exit 1 ;;
esac
exit 0
