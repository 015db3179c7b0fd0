// --hole-fill-from background (the C++ twin is core's hole_fill.cpp): pyramid texels hold rgb and distance, zero where
// empty, and of the texels a push or a pull combines only those on the farthest surface among them count, so that a
// disocclusion takes the colour of what it uncovers, not of its occluder.
uniform float uLayerTolerance;  // kHoleFillLayerTolerance: within it of the farthest distance is the same surface

// The weighted mean of the texels (of positive weight) on the farthest surface among them, or zero.
vec4 farLayerMean(vec4 v[4], float w[4]) {
  float farthest = 0.0;
  for (int i = 0; i < 4; ++i)
    if (w[i] > 0.0) farthest = max(farthest, v[i].a);
  vec4 sum = vec4(0.0);
  float total = 0.0;
  for (int i = 0; i < 4; ++i)
    if (w[i] > 0.0 && v[i].a > 0.0 && v[i].a * (1.0 + uLayerTolerance) >= farthest) {
      sum += w[i] * v[i];
      total += w[i];
    }
  return total > 0.0 ? sum / total : vec4(0.0);
}

// The bilinear parent of the finer texel centred at `at` (its pixels), from the far layer of its four coarse texels.
vec4 backgroundParent(highp sampler2D coarse, vec2 at) {
  ivec2 size = textureSize(coarse, 0);
  vec2 c = at * 0.5 - 0.5;
  ivec2 corner = ivec2(floor(c));
  vec2 f = c - floor(c);
  vec4 v[4];
  float w[4];
  for (int i = 0; i < 4; ++i) {
    ivec2 o = ivec2(i & 1, i >> 1);
    v[i] = texelFetch(coarse, clamp(corner + o, ivec2(0), size - 1), 0);
    w[i] = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
  }
  return farLayerMean(v, w);
}
