#!/bin/sh
# Shows that the fuzz targets' invariants can fire: plants one bug per invariant in the code under test (a copy of
# the line, changed, in the working tree, restored on exit however the script ends), rebuilds that target in the
# sanitizer build (scripts/sanitize.sh's build-san; ccache makes it one file and a link), fuzzes it from its corpus,
# and fails unless libFuzzer reports the planted bug within SECONDS (default 60). Usage: scripts/fuzz-mutation.sh [SECONDS]
set -eu
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
BUILD=${SOSVR_FUZZ_BUILD:-build-san}
[ -f "$BUILD/build.ninja" ] || { echo "fuzz-mutation: $BUILD is not a sanitizer build (run scripts/sanitize.sh first)" >&2; exit 1; }

# TARGET FILE ORIGINAL PLANTED: the invariant each planted bug breaks.
#  knobs: the JSON reader returns an eye scale 100 times what it read, beyond the knob's range (validate() rejects it).
#  manifest: the writer doubles the radius, so a manifest written, read and written again is other text.
MUTATIONS='fuzz_knobs_json|core/src/render/knob_table.cpp|    setKnob(s, knob, text);|    setKnob(s, knob, text); if (key == "eye_scale") s.eyeScale *= 100;
fuzz_sos_manifest|core/src/data/sos_manifest.cpp|  doc["radius"] = m.params.radius;|  doc["radius"] = 2 * m.params.radius;'

restore() { for f in core/src/render/knob_table.cpp core/src/data/sos_manifest.cpp; do [ -f "$f.unplanted" ] && mv "$f.unplanted" "$f"; done; return 0; }
trap restore EXIT INT TERM

failed=0
printf '%s\n' "$MUTATIONS" | while IFS='|' read -r target file original planted; do
  cp "$file" "$file.unplanted"
  python3 - "$file" "$original" "$planted" <<'PY'
import sys
path, original, planted = sys.argv[1:4]
text = open(path).read()
if text.count(original) != 1: sys.exit(f"fuzz-mutation: {path} no longer holds the line it plants a bug in: {original!r}")
open(path, "w").write(text.replace(original, planted))
PY
  cmake --build "$BUILD" -j2 --target "$target" > /dev/null
  mkdir -p build-fuzz/mutation/"$target"
  cp fuzz/corpus/"$target"/* build-fuzz/mutation/"$target"/
  if "$BUILD"/fuzz/"$target" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix=build-fuzz/mutation/"$target"- build-fuzz/mutation/"$target" > build-fuzz/mutation/"$target".log 2>&1; then
    echo "fuzz-mutation: $target did not find the bug planted in $file within $SECONDS_EACH s" >&2
    exit 1
  fi
  echo "fuzz-mutation: $target found the bug planted in $file: $(grep -m1 'fuzz invariant broken' build-fuzz/mutation/"$target".log)"
  mv "$file.unplanted" "$file"
  cmake --build "$BUILD" -j2 --target "$target" > /dev/null
done || failed=1
[ "$failed" -eq 0 ] || exit 1
echo "fuzz-mutation: every invariant found its planted bug"
