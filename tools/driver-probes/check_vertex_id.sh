#!/bin/sh
# driver.vertex_id: runs the vertex_id probe and checks the driver against docs/portability.md: every draw form right,
# or, on Mesa 22.3's softpipe, exactly the three long or offset glDrawArrays wrong (its documented bug) and the
# indexed and instanced forms sosvr uses right. Usage: check_vertex_id.sh EMULATOR PROBE (EMULATOR may be empty).
set -u
emulator=$1
probe=$2
out=$($emulator "$probe" 2>&1)
status=$?
printf '%s\n' "$out"
driver=$(printf '%s\n' "$out" | head -1)
wrong=$(printf '%s\n' "$out" | grep WRONG | sed 's/:.*//' | tr -s ' ')
case $driver in
  softpipe*)
    known=$(printf '%s\n' "glDrawArrays first 0 count 4097 instances 0" "glDrawArrays first 0 count 262144 instances 0" \
      "glDrawArrays first 100000 count 20000 instances 0")
    [ "$status" -eq 1 ] && [ "$wrong" = "$known" ] && { echo "driver.vertex_id: softpipe's documented bug, and only it"; exit 0; }
    echo "driver.vertex_id: softpipe no longer fails exactly as docs/portability.md says: update the page" >&2
    exit 1 ;;
  *)
    [ "$status" -eq 0 ] && exit 0
    echo "driver.vertex_id: $driver counts gl_VertexID against the specification (above)" >&2
    exit 1 ;;
esac
