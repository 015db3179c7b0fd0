// 1b and the reduce to eye pixels. The splat grew every point by RADIUS pixels on each side: a point's square dilated
// by r covers exactly the pixels whose (2r + 1)² window it touches, so the depth test already took the closing's min
// filter. This pass takes its max filter over the same window, then the nearest of each BIN x BIN block
// (closing_window.glsl). Without a distance the pixel keeps none: kNoDistance, its cleared value.
// MASKED: drawn under close_mask.frag's stencil, and so without a discard (one would turn the early stencil test off);
// the pixels it shades that end with no distance get the stencil class 1 too, and the merge treats them in full,
// which gives what its far-field program gives. Otherwise a pixel with no distance is discarded: it keeps stencil 0,
// and the stencil 1 written elsewhere marks the pixels the merge must treat in full.
#include "closing_window.glsl"

out vec4 oDistance;

void main() {
  ivec2 base = windowBase();
  VALUE v[kSpan * kSpan];
  for (int y = 0; y < kSpan; ++y)
    for (int x = 0; x < kSpan; ++x) v[y * kSpan + x] = READ(base + ivec2(x, y));
  VALUE best = kNone;
  for (int by = 0; by < BIN; ++by) {
    VALUE column[kSpan];
    for (int x = 0; x < kSpan; ++x) {
      VALUE m = v[by * kSpan + x];
      for (int y = 1; y <= 2 * RADIUS; ++y) m = max(m, v[(by + y) * kSpan + x]);
      column[x] = m;
    }
    for (int bx = 0; bx < BIN; ++bx) {
      VALUE m = column[bx];
      for (int x = 1; x <= 2 * RADIUS; ++x) m = max(m, column[bx + x]);
      best = min(best, m);
    }
  }
#ifndef MASKED
  if (NONE(best)) discard;
#endif
#ifdef PACKED
  oDistance = best;
#else
  oDistance = vec4(NONE(best) ? kNoDistance : best / (1.0 - best));
#endif
}
