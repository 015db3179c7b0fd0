// The supersampled eye (eye scale FACTOR = 2, 3 or 4) reduced to the output size, before the hole fill (which then
// runs at the output size, as for an unscaled eye: push-pull is not scale-invariant, and at FACTOR times the pixels
// it spread the occluder's colour further into a disocclusion: study's holes 60% higher in squared error).
// An output pixel whose centre (the centre texel for an odd factor, any of the four around it for an even one) is a
// hole or hidden stays so, for the fill. Otherwise, where the merged distances of two neighbouring covered texels
// differ by more than uStep (a silhouette, or geometry beside the far field), or some of its texels are holes, it is
// the box average of its covered texels, so foreground and background blend by coverage as a camera's pixel does.
// Elsewhere it takes the pixel's centre, the way the unscaled renderer samples: the centre texel for an odd factor,
// Catmull-Rom between the four around the centre for an even one (the box where a Catmull-Rom tap is not covered).
// A box there would blur the texture a second time, the panoramas being prefiltered already.
// The C++ twin is sosvr/core/render/supersampling.hpp.
#include "coverage.glsl"
#include "no_distance.glsl"
#ifndef FACTOR
#define FACTOR 2
#endif

uniform highp sampler2D uImage;     // the merge, FACTOR times the output per axis: rgb, a = coverage
uniform highp sampler2D uDistance;  // the merge's distance at that size
uniform float uStep;  // kSilhouetteStep (sosvr/core/render/supersampling.hpp)

layout(location = 0) out vec4 oColor;     // rgb, a = coverage
layout(location = 1) out float oDistance; // the nearest covered texel's, kNoDistance for none

vec4 texel(ivec2 p) { return texelFetch(uImage, p, 0); }

#if FACTOR == 2 || FACTOR == 4
// Catmull-Rom at the midpoint between texels `a` and `a + 1` on both axes: weights -1/16, 9/16, 9/16, -1/16; its
// alpha is 1 only when every tap is covered.
vec4 centre(ivec2 a) {
  const vec4 w = vec4(-1.0, 9.0, 9.0, -1.0) / 16.0;
  ivec2 hi = textureSize(uImage, 0) - 1;
  vec3 sum = vec3(0.0);
  bool covered = true;
  for (int j = 0; j < 4; ++j) {
    vec3 row = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
      vec4 t = texel(clamp(a + ivec2(i - 1, j - 1), ivec2(0), hi));
      covered = covered && isCovered(t.a);
      row += w[i] * t.rgb;
    }
    sum += w[j] * row;
  }
  return vec4(max(sum, vec3(0.0)), covered ? 1.0 : 0.0);  // the negative lobes can undershoot below black
}
#endif

void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * FACTOR;
#if FACTOR == 2 || FACTOR == 4
  ivec2 a = base + (FACTOR / 2 - 1);
  float c0 = texel(a).a, c1 = texel(a + ivec2(1, 0)).a, c2 = texel(a + ivec2(0, 1)).a, c3 = texel(a + ivec2(1, 1)).a;
  bool centreHole = isHole(c0) || isHole(c1) || isHole(c2) || isHole(c3);
  bool centreCovered = isCovered(c0) && isCovered(c1) && isCovered(c2) && isCovered(c3);
#else
  float c0 = texel(base + FACTOR / 2).a;
  bool centreHole = isHole(c0);
  bool centreCovered = isCovered(c0);
#endif
  if (!centreCovered) {
    oColor = vec4(vec3(0.0), centreHole ? kHole : kHidden);
    oDistance = kNoDistance;
    return;
  }
  // A silhouette is a step between two neighbouring texels of the block: the spread of the whole block would also
  // take a surface seen at a grazing angle, whose distance grows across the pixel, and blur its texture.
  highp float d[FACTOR * FACTOR];
  bool hit[FACTOR * FACTOR];
  highp float lo = kNoDistance;
  vec3 box = vec3(0.0);
  int covered = 0;
  for (int y = 0; y < FACTOR; ++y)
    for (int x = 0; x < FACTOR; ++x) {
      vec4 t = texel(base + ivec2(x, y));
      int i = y * FACTOR + x;
      hit[i] = isCovered(t.a);
      d[i] = texelFetch(uDistance, base + ivec2(x, y), 0).r;
      if (!hit[i]) continue;
      lo = min(lo, d[i]);
      box += t.rgb;
      ++covered;
    }
  bool step = false;
  for (int y = 0; y < FACTOR; ++y)
    for (int x = 0; x < FACTOR; ++x) {
      int i = y * FACTOR + x;
      if (x + 1 < FACTOR && hit[i] && hit[i + 1]) step = step || max(d[i], d[i + 1]) > min(d[i], d[i + 1]) * (1.0 + uStep);
      if (y + 1 < FACTOR && hit[i] && hit[i + FACTOR])
        step = step || max(d[i], d[i + FACTOR]) > min(d[i], d[i + FACTOR]) * (1.0 + uStep);
    }
  vec3 c = box / float(covered);
  if (!step && covered == FACTOR * FACTOR) {
#if FACTOR == 2 || FACTOR == 4
    vec4 cr = centre(a);
    if (cr.a > 0.5) c = cr.rgb;
#else
    c = texel(base + FACTOR / 2).rgb;
#endif
  }
  oColor = vec4(c, kCovered);
  oDistance = lo;
}
