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

vec4 cubicWeights(float f) {
  float f2 = f * f;
  float f3 = f2 * f;
  return vec4(-0.5 * f3 + f2 - 0.5 * f, 1.5 * f3 - 2.5 * f2 + 1.0, -1.5 * f3 + 2.0 * f2 + 0.5 * f, 0.5 * f3 - 0.5 * f2);
}

// Where a lookup at continuous coordinates xy of a `size` panorama reads, and with what weights: the filter's taps,
// worked out once where several panoramas of one size are read at one place (sampleTaps reads them). Nearest: the
// texel (columns.x, rows.x); bilinear: columns.xy x rows.xy at fractions f; bicubic: 4 x 4 with weights wx, wy.
struct PanoramaTaps {
  ivec4 columns;  // wrapped across the azimuth seam
  ivec4 rows;     // clamped at the poles
  vec2 f;
  vec4 wx, wy;
};

PanoramaTaps panoramaTaps(ivec2 size, vec2 xy, int filterMode) {
  PanoramaTaps t;
  t.f = vec2(0.0);
  t.wx = t.wy = vec4(0.0);
  if (filterMode == kFilterNearest) {
    ivec2 texel = panoramaTexel(size, int(floor(xy.x)), int(floor(xy.y)));
    t.columns = ivec4(texel.x);
    t.rows = ivec4(texel.y);
    return t;
  }
  vec2 s = xy - 0.5;
  ivec2 base = ivec2(floor(s));
  t.f = s - vec2(base);
  if (filterMode == kFilterBilinear) {
    t.columns = ivec4(panoramaTexel(size, base.x, 0).x, panoramaTexel(size, base.x + 1, 0).x, 0, 0);
    t.rows = ivec4(clamp(base.y, 0, size.y - 1), clamp(base.y + 1, 0, size.y - 1), 0, 0);
    return t;
  }
  t.wx = cubicWeights(t.f.x);
  t.wy = cubicWeights(t.f.y);
  // Wrap the four columns once (the seam), clamp the four rows once (the poles).
  int x0 = panoramaTexel(size, base.x - 1, 0).x;
  t.columns = ivec4(x0, x0 + 1, x0 + 2, x0 + 3);
  t.columns -= size.x * ivec4(greaterThanEqual(t.columns, ivec4(size.x)));
  t.rows = clamp(ivec4(base.y - 1) + ivec4(0, 1, 2, 3), ivec4(0), ivec4(size.y - 1));
  return t;
}

vec3 sampleTaps(highp sampler2D image, PanoramaTaps t, int filterMode) {
  if (filterMode == kFilterNearest) return texelFetch(image, ivec2(t.columns.x, t.rows.x), 0).rgb;
  if (filterMode == kFilterBilinear) {
    vec3 top = mix(texelFetch(image, ivec2(t.columns.x, t.rows.x), 0).rgb, texelFetch(image, ivec2(t.columns.y, t.rows.x), 0).rgb, t.f.x);
    vec3 bottom = mix(texelFetch(image, ivec2(t.columns.x, t.rows.y), 0).rgb, texelFetch(image, ivec2(t.columns.y, t.rows.y), 0).rgb, t.f.x);
    return mix(top, bottom, t.f.y);
  }
  vec3 sum = vec3(0.0);
  for (int j = 0; j < 4; ++j) {
    int y = t.rows[j];
    vec3 row = t.wx.x * texelFetch(image, ivec2(t.columns.x, y), 0).rgb + t.wx.y * texelFetch(image, ivec2(t.columns.y, y), 0).rgb +
               t.wx.z * texelFetch(image, ivec2(t.columns.z, y), 0).rgb + t.wx.w * texelFetch(image, ivec2(t.columns.w, y), 0).rgb;
    sum += t.wy[j] * row;
  }
  return max(sum, vec3(0.0));
}

vec3 samplePanorama(highp sampler2D image, vec2 xy, int filterMode) {
  return sampleTaps(image, panoramaTaps(textureSize(image, 0), xy, filterMode), filterMode);
}
