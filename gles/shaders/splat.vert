// 1a. Forward depth warp: one GL_POINT per (downsampled) depth sample, attribute-less. The point's id walks the
// panorama tile by tile so that a draw of consecutive ids covers whole tiles (culled tiles are simply not drawn).
#include "sos_geometry.glsl"
#include "eye_projection.glsl"
#include "no_distance.glsl"
#include "depth_decoding.glsl"
#include "point_id.glsl"

uniform SosGeometry uSos;
uniform vec2 uPanorama;
uniform DEPTH_SAMPLER uDepth;
uniform ivec2 uDepthSize;
uniform int uFactor;       // depth downsampling
uniform ivec2 uSampleGrid; // samples per axis after downsampling
uniform int uTileSize;
uniform int uTilesX;
uniform EyeProjection uEye;
uniform float uFarDistance;  // samples beyond it are far field (when uSkipFar = 1)
uniform int uSkipFar;
uniform float uMaxPointSize;
uniform vec2 uRasterOffset;  // the driver's point offset, measured (point_raster.hpp): (0, 0) on a conformant one
uniform float uGrow;  // 2 x closing radius: the closing's min filter, done by the depth test (close_reduce.frag)

#ifdef PACKED
out float vDistance;
#endif

void main() {
  gl_PointSize = 1.0;
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: dropped
#ifdef PACKED
  vDistance = 0.0;
#endif
  int perTile = uTileSize * uTileSize;
  int id = pointId();
  int tile = id / perTile;
  int within = id - tile * perTile;
  int j = (tile % uTilesX) * uTileSize + within % uTileSize;
  int i = (tile / uTilesX) * uTileSize + within / uTileSize;
  if (j >= uSampleGrid.x || i >= uSampleGrid.y) return;
  ivec2 texel = min(ivec2(j, i) * uFactor + uFactor / 2, uDepthSize - 1);
  float d = decodeDepth(uDepth, texel);
  if (!(d < kFiniteLimit)) return;  // infinity: resolved by direction in the lookup pass
  if (uSkipFar == 1 && d > uFarDistance) return;
  vec2 angles = sosAnglesOf(vec2(uDepthSize), vec2(texel) + 0.5);
  vec3 point = sosRayOrigin(uSos, uPanorama, angles.x, angles.y) + d * sosRayDirection(angles.x, angles.y);
  vec4 p = eyeProject(uEye, point);
  if (p.w == 0.0) return;
  // Splat size: as core's splatPointSize.
  vec2 inner = uEye.size - 2.0 * uEye.offset;
  float xn = uEye.tangents.x + (p.x - uEye.offset.x) / inner.x * (uEye.tangents.y - uEye.tangents.x);
  float yn = uEye.tangents.z - (p.y - uEye.offset.y) / inner.y * (uEye.tangents.z - uEye.tangents.w);
  float sampleAngle = float(uFactor) * max(2.0 * kSosPi / float(uDepthSize.x) * cos(angles.y), kSosPi / float(uDepthSize.y));
  float pixels = sampleAngle * d / p.z * inner.x / (uEye.tangents.y - uEye.tangents.x) * (1.0 + xn * xn + yn * yn);
  gl_PointSize = (pixels > 1.0 ? min(uMaxPointSize, ceil(pixels)) : 1.0) + uGrow;
#ifdef ONE_PIXEL
  gl_PointSize = 1.0;  // work counting: a fragment per point that is rasterized
#endif
  // The depth buffer holds the distance: t/(t+1) is monotonic and maps [0, inf) into [0, 1); in a float32 depth
  // buffer it keeps t to about 1e-7 (1 + t) relative (t = z / (1 - z) in close_reduce.frag).
  gl_Position = vec4(2.0 * (p.xy + uRasterOffset) / uEye.size - 1.0, 2.0 * (p.z / (p.z + 1.0)) - 1.0, 1.0);
#ifdef PACKED
  vDistance = p.z;
#endif
}
