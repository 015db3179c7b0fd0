// Stored depth as a distance along the panorama's ray: R32F distances as they are, or (DEPTH_U16) 16-bit inverse
// depth, 1/d = code * uInverseDepth.x + uInverseDepth.y, code 0 = infinity. Include no_distance.glsl first.
#ifdef DEPTH_U16
#define DEPTH_SAMPLER highp usampler2D
uniform vec2 uInverseDepth;
#else
#define DEPTH_SAMPLER highp sampler2D
#endif

float decodeDepth(DEPTH_SAMPLER depth, ivec2 texel) {
#ifdef DEPTH_U16
  float inverse = float(texelFetch(depth, texel, 0).r) * uInverseDepth.x + uInverseDepth.y;
  return inverse > 0.0 ? 1.0 / inverse : kNoDistance;
#else
  return texelFetch(depth, texel, 0).r;
#endif
}
