// 1b and the reduce to eye pixels. The splat grew every point by RADIUS pixels on each side: a point's square dilated
// by r covers exactly the pixels whose (2r + 1)² window it touches, so the depth test already took the closing's min
// filter. This pass takes its max filter over the same window, then the nearest of each BIN x BIN block. The guard
// band keeps every window inside the target (no bounds tests).
//   PACKED: the splat target holds every hypothesis, distance k in channel k (kNoDistance: none), all closed at once;
//   else:   one hypothesis, read from the splat's depth buffer itself, which holds t / (t + 1) (1.0: none); that is
//           monotonic in t, so min and max commute with decoding.
// A pixel with no distance in any channel is discarded: it keeps its cleared kNoDistance and stencil 0, and the
// stencil 1 written elsewhere marks the pixels the merge must treat in full.
#include "no_distance.glsl"
#ifndef RADIUS
#define RADIUS 2
#endif
#ifndef BIN
#define BIN 2
#endif

uniform highp sampler2D uSplat;
uniform int uOffset;  // guard band, binned pixels

out vec4 oDistance;

#ifdef PACKED
#define VALUE vec4
#define READ(texel) texelFetch(uSplat, texel, 0)
const vec4 kNone = vec4(kNoDistance);
#else
#define VALUE float
#define READ(texel) texelFetch(uSplat, texel, 0).r
const float kNone = 1.0;
#endif

const int kSpan = BIN + 2 * RADIUS;

void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * BIN + (uOffset - RADIUS);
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
#ifdef PACKED
  if (all(greaterThanEqual(best, vec4(kFiniteLimit)))) discard;
  oDistance = best;
#else
  if (!(best < 1.0)) discard;
  oDistance = vec4(best / (1.0 - best));
#endif
}
