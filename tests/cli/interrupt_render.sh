#!/bin/sh
# A trajectory render stopped by SIGTERM, then by SIGINT, part-way through: exit 143 and 130, the one line naming the
# signal, its hidden staging folder gone, and the previous complete output at that path untouched.
# Usage: interrupt_render.sh SOSVR SCRATCH_FOLDER
set -eu
sosvr="$1"
out="$2"
rm -rf "$out"
mkdir -p "$out"
"$sosvr" render --scene room --scene-size 64x32 --size 16x16 --synthetic 2 --out "$out/frames" > /dev/null
ls "$out/frames" > "$out/before.txt"

for signal in TERM INT; do
  "$sosvr" render --scene room --scene-size 128x64 --size 64x64 --synthetic 100000 --out "$out/frames" > "$out/log" 2>&1 &
  pid=$!
  # Until it has staged a frame (at most 60 s).
  waited=0
  while [ -z "$(ls "$out"/.frames.tmp*/ 2> /dev/null)" ]; do
    sleep 0.2
    waited=$((waited + 1))
    if [ "$waited" -gt 300 ]; then echo "no frame staged in 60 s"; cat "$out/log"; kill -9 "$pid"; exit 1; fi
  done
  kill -s "$signal" "$pid"
  code=0
  wait "$pid" || code=$?
  expected=143
  [ "$signal" = INT ] && expected=130
  if [ "$code" -ne "$expected" ]; then echo "SIG$signal: exit $code, expected $expected"; cat "$out/log"; exit 1; fi
  if ! grep -q "^sosvr render: interrupted by SIG$signal; nothing half-written was kept$" "$out/log"; then
    echo "SIG$signal: no one-line message"; cat "$out/log"; exit 1
  fi
  if ls -A "$out" | grep -q '^\.frames'; then echo "SIG$signal: staging left behind:"; ls -A "$out"; exit 1; fi
  ls "$out/frames" > "$out/after.txt"
  if ! cmp -s "$out/before.txt" "$out/after.txt"; then echo "SIG$signal: the previous output changed"; exit 1; fi
done
echo "interrupted renders left nothing behind"
