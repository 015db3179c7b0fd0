// 3. Push: each coarser texel averages its (up to) four finer texels; missing ones count as zero. From level 0 (FIRST)
// the finer texels are the merge's own: covered pixels weighted by their distance (background-biased fill), holes
// and hidden pixels weigh nothing, so level 0 is never stored.
#include "coverage.glsl"
#ifdef FIRST
uniform highp sampler2D uColor;     // merge output: rgb, a = coverage
uniform highp sampler2D uDistance;  // merge distance
#else
uniform highp sampler2D uFine;      // premultiplied rgb, weight
#endif

out vec4 oValue;

vec4 fine(ivec2 q) {
#ifdef FIRST
  vec4 c = texelFetch(uColor, q, 0);
  float w = isCovered(c.a) ? 1.0 + min(texelFetch(uDistance, q, 0).r, 100.0) : 0.0;
  return vec4(c.rgb * w, w);
#else
  return texelFetch(uFine, q, 0);
#endif
}

void main() {
#ifdef FIRST
  ivec2 size = textureSize(uColor, 0);
#else
  ivec2 size = textureSize(uFine, 0);
#endif
  ivec2 base = ivec2(gl_FragCoord.xy) * 2;
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      ivec2 q = base + ivec2(x, y);
      if (q.x < size.x && q.y < size.y) sum += fine(q);
    }
  oValue = 0.25 * sum;
}
