// Counting by reduction: each texel sums a 4 x 4 block of its input (exact integers in float32 up to 2^24). The first
// level counts what its define names; later levels (no define) add up the partial sums in r.
//   COUNT_HOLES: merge colour texels that no hypothesis covered (holes; hidden pixels are not);
//   else:        the values in r (partial sums, or a fragment counter's target).
#include "coverage.glsl"

uniform highp sampler2D uInput;

out float oCount;

float countOf(vec4 v) {
#if defined(COUNT_HOLES)
  return isHole(v.a) ? 1.0 : 0.0;
#else
  return v.r;
#endif
}

void main() {
  ivec2 size = textureSize(uInput, 0);
  ivec2 base = ivec2(gl_FragCoord.xy) * 4;
  float sum = 0.0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      ivec2 q = base + ivec2(x, y);
      if (q.x >= size.x || q.y >= size.y) continue;
      sum += countOf(texelFetch(uInput, q, 0));
    }
  oCount = sum;
}
