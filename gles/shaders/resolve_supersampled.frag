// The supersampled eye (eye scale FACTOR = 2, 3 or 4) reduced to the output size; the sRGB8 target encodes on write.
// Where the merged distances under an output pixel (its FACTOR x FACTOR texels) spread by more than the depth
// tolerance (a silhouette, or geometry beside the far field) the pixel is their box average, so foreground and
// background blend by coverage as a camera's pixel does. Elsewhere it takes the pixel's centre, the way the
// unscaled renderer samples: the centre texel for an odd factor, Catmull-Rom between the four around the centre for
// an even one. A box there would blur the texture a second time, the panoramas being prefiltered already.
// The C++ twin is sosvr/core/render/supersampling.hpp. BOTTOM_UP: the output's rows in GL's order (a mirror).
#include "no_distance.glsl"
#ifndef FACTOR
#define FACTOR 2
#endif

uniform highp sampler2D uImage;     // the composite, FACTOR times the output per axis
uniform highp sampler2D uDistance;  // the merge's distance at the composite's size
uniform float uTolerance;

out vec4 oColor;

vec3 texel(ivec2 p) { return texelFetch(uImage, p, 0).rgb; }

#if FACTOR == 2 || FACTOR == 4
// Catmull-Rom at the midpoint between texels `a` and `a + 1` on both axes: weights -1/16, 9/16, 9/16, -1/16.
vec3 centre(ivec2 a) {
  const vec4 w = vec4(-1.0, 9.0, 9.0, -1.0) / 16.0;
  ivec2 hi = textureSize(uImage, 0) - 1;
  vec3 sum = vec3(0.0);
  for (int j = 0; j < 4; ++j) {
    vec3 row = vec3(0.0);
    for (int i = 0; i < 4; ++i) row += w[i] * texel(clamp(a + ivec2(i - 1, j - 1), ivec2(0), hi));
    sum += w[j] * row;
  }
  return max(sum, vec3(0.0));  // the negative lobes can undershoot below black
}
#endif

void main() {
  ivec2 out_ = ivec2(gl_FragCoord.xy);
#ifdef BOTTOM_UP
  out_.y = textureSize(uImage, 0).y / FACTOR - 1 - out_.y;
#endif
  ivec2 base = out_ * FACTOR;
  highp float lo = kNoDistance, hi = 0.0;
  vec3 box = vec3(0.0);
  for (int y = 0; y < FACTOR; ++y)
    for (int x = 0; x < FACTOR; ++x) {
      highp float d = texelFetch(uDistance, base + ivec2(x, y), 0).r;
      lo = min(lo, d);
      hi = max(hi, d);
      box += texel(base + ivec2(x, y));
    }
  vec3 c;
  if (hi > lo * (1.0 + uTolerance)) {
    c = box / float(FACTOR * FACTOR);
  } else {
#if FACTOR == 2 || FACTOR == 4
    c = centre(base + (FACTOR / 2 - 1));
#else
    c = texel(base + FACTOR / 2);
#endif
  }
  oColor = vec4(c, 1.0);
}
