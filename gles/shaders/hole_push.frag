// 3. Push: each coarser texel combines its (up to) four finer texels. From level 0 (FIRST) the finer texels are the
// merge's own; holes and hidden pixels hold nothing, so level 0 is never stored.
// Default: premultiplied rgb and weight, averaged (missing texels count as zero), level 0's covered pixels weighted by
// their distance (a fill biased toward the background). BACKGROUND: rgb and distance, the mean of the texels on the
// farthest surface among the four (background_layer.glsl).
#include "coverage.glsl"
#include "no_distance.glsl"
#ifdef BACKGROUND
#include "background_layer.glsl"
#endif
#ifdef FIRST
uniform highp sampler2D uColor;     // merge output: rgb, a = coverage
uniform highp sampler2D uDistance;  // merge distance
#else
uniform highp sampler2D uFine;
#endif

out vec4 oValue;

vec4 fine(ivec2 q) {
#ifdef FIRST
  vec4 c = texelFetch(uColor, q, 0);
  if (!isCovered(c.a)) return vec4(0.0);
  float d = texelFetch(uDistance, q, 0).r;
#ifdef BACKGROUND
  return vec4(c.rgb, min(d, kNoDistance));
#else
  float w = 1.0 + min(d, 100.0);
  return vec4(c.rgb * w, w);
#endif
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
  vec4 v[4];
  for (int i = 0; i < 4; ++i) {
    ivec2 q = base + ivec2(i & 1, i >> 1);
    v[i] = q.x < size.x && q.y < size.y ? fine(q) : vec4(0.0);
  }
#ifdef BACKGROUND
  float equal[4] = float[4](1.0, 1.0, 1.0, 1.0);  // missing texels hold nothing, so they never count
  oValue = farLayerMean(v, equal);
#else
  oValue = 0.25 * (v[0] + v[1] + v[2] + v[3]);
#endif
}
