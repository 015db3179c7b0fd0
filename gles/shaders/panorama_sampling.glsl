// Panorama reads at continuous coordinates, as core's panorama_sampling: wrap across the azimuth seam, clamp at the
// poles; nearest, bilinear or Catmull-Rom bicubic (16 taps, clamped at 0).

const int kFilterNearest = 0;
const int kFilterBilinear = 1;
const int kFilterBicubic = 2;

ivec2 panoramaTexel(ivec2 size, int x, int y) {
  // % is undefined for negative operands in GLSL ES 3.00: wrap through floor.
  int wrapped = x - size.x * int(floor(float(x) / float(size.x)));
  return ivec2(wrapped, clamp(y, 0, size.y - 1));
}

vec3 fetchPanorama(highp sampler2D image, ivec2 size, int x, int y) {
  return texelFetch(image, panoramaTexel(size, x, y), 0).rgb;
}

vec4 cubicWeights(float f) {
  float f2 = f * f;
  float f3 = f2 * f;
  return vec4(-0.5 * f3 + f2 - 0.5 * f, 1.5 * f3 - 2.5 * f2 + 1.0, -1.5 * f3 + 2.0 * f2 + 0.5 * f, 0.5 * f3 - 0.5 * f2);
}

vec3 samplePanorama(highp sampler2D image, vec2 xy, int filterMode) {
  ivec2 size = textureSize(image, 0);
  if (filterMode == kFilterNearest) return fetchPanorama(image, size, int(floor(xy.x)), int(floor(xy.y)));
  vec2 s = xy - 0.5;
  ivec2 base = ivec2(floor(s));
  vec2 f = s - vec2(base);
  if (filterMode == kFilterBilinear) {
    vec3 top = mix(fetchPanorama(image, size, base.x, base.y), fetchPanorama(image, size, base.x + 1, base.y), f.x);
    vec3 bottom = mix(fetchPanorama(image, size, base.x, base.y + 1), fetchPanorama(image, size, base.x + 1, base.y + 1), f.x);
    return mix(top, bottom, f.y);
  }
  vec4 wx = cubicWeights(f.x);
  vec4 wy = cubicWeights(f.y);
  // Wrap the four columns once (the seam), clamp the four rows once (the poles); then 16 plain fetches.
  int x0 = panoramaTexel(size, base.x - 1, 0).x;
  ivec4 columns = ivec4(x0, x0 + 1, x0 + 2, x0 + 3);
  columns -= size.x * ivec4(greaterThanEqual(columns, ivec4(size.x)));
  vec3 sum = vec3(0.0);
  for (int j = 0; j < 4; ++j) {
    int y = clamp(base.y - 1 + j, 0, size.y - 1);
    vec3 row = wx.x * texelFetch(image, ivec2(columns.x, y), 0).rgb + wx.y * texelFetch(image, ivec2(columns.y, y), 0).rgb +
               wx.z * texelFetch(image, ivec2(columns.z, y), 0).rgb + wx.w * texelFetch(image, ivec2(columns.w, y), 0).rgb;
    sum += wy[j] * row;
  }
  return max(sum, vec3(0.0));
}
