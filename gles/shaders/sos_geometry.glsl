// SOS geometry in float32: the GLSL twin of core's sos_mapping / panorama_grid (DESIGN.md "The SOS mapping").
// Points are homogeneous vec4 (xyz / w; w = 0 is a point at infinity) so that d = infinity stays exact.
// The radius profile is compiled in (SOS_PROFILE, one of the kSosProfile* below; sos_uniforms.cpp's datasetDefines):
// a software rasterizer, like a GPU's SIMT warp, runs every side of a branch on a uniform, and pole_merge's 24-step
// bisection then cost every dataset's inverse map (measured: 45% of the merge). The ray maps exist only where
// SOS_PROFILE is defined; the pixel <-> angle conversions always do.

const float kSosPi = 3.14159265358979;
#define kSosProfileCosine 0
#define kSosProfileConstant 1
#define kSosProfilePoleMerge 2

struct SosGeometry {
  float radius;      // rho
  float halfHeight;  // lambda
  float poleMergeFrom;  // radians
  float poleMergeTo;    // radians
};

float sosWrapAzimuth(float azimuth) {
  return azimuth - 2.0 * kSosPi * floor((azimuth + kSosPi) / (2.0 * kSosPi));
}

// Continuous pixel coordinates (pixel (i, j) centred at (j + 0.5, i + 0.5)) <-> (azimuth, elevation).
vec2 sosAnglesOf(vec2 size, vec2 xy) {
  return vec2(2.0 * kSosPi * xy.x / size.x - kSosPi, 0.5 * kSosPi - kSosPi * xy.y / size.y);
}

vec2 sosPixelOf(vec2 size, float azimuth, float elevation) {
  float x = (sosWrapAzimuth(azimuth) + kSosPi) / (2.0 * kSosPi) * size.x;
  return vec2(x >= size.x ? x - size.x : x, (0.5 * kSosPi - elevation) / kSosPi * size.y);
}

#ifdef SOS_PROFILE
vec3 sosRayDirection(float azimuth, float elevation) {
  float c = cos(elevation);
  return vec3(c * sin(azimuth), sin(elevation), -c * cos(azimuth));
}

vec3 sosHorizontalRight(float azimuth) { return vec3(cos(azimuth), 0.0, sin(azimuth)); }

float sosRayOriginRadius(SosGeometry g, float elevation) {
#if SOS_PROFILE == kSosProfileCosine
  return g.radius * cos(elevation);
#elif SOS_PROFILE == kSosProfileConstant
  return g.radius;
#elif SOS_PROFILE == kSosProfilePoleMerge
  float a = abs(elevation);
  if (a <= g.poleMergeFrom) return g.radius;
  if (a >= g.poleMergeTo) return 0.0;
  return g.radius * cos(0.5 * kSosPi * (a - g.poleMergeFrom) / (g.poleMergeTo - g.poleMergeFrom));
#else
#error "SOS_PROFILE must be kSosProfileCosine, kSosProfileConstant or kSosProfilePoleMerge"
#endif
}

// panorama = (eye e, plane s), each -1 or +1.
vec3 sosRayOrigin(SosGeometry g, vec2 panorama, float azimuth, float elevation) {
  return panorama.x * sosRayOriginRadius(g, elevation) * sosHorizontalRight(azimuth) +
         vec3(0.0, panorama.y * g.halfHeight, 0.0);
}

vec4 sosForwardMap(SosGeometry g, vec2 panorama, float azimuth, float elevation, float inverseDepth) {
  vec3 a = sosRayOrigin(g, panorama, azimuth, elevation);
  return vec4(inverseDepth * a + sosRayDirection(azimuth, elevation), inverseDepth);
}

// Shared tail of the inverse, as core's finish(): r is scaled like q (|q| = 1). The azimuth of the horizontal vector
// P - A comes from one atan; asin is avoided because GPU approximations of it are coarse (1e-4 rad on llvmpipe).
vec4 sosFinishInverse(vec3 u, float horizontal2, float w, float eye, float r) {
  float along = sqrt(max(0.0, horizontal2 - r * r));
  float distance = sqrt(along * along + u.y * u.y);
  if (!(distance > 0.0)) return vec4(0.0);
  float azimuth = sosWrapAzimuth(atan(u.x * along + eye * u.z * r, -u.z * along + eye * u.x * r));
  return vec4(azimuth, atan(u.y, along), w / distance, 1.0);
}

// The ray of a panorama that records a homogeneous point: (azimuth, elevation, inverse depth, 1), or vec4(0) when the
// panorama does not see it. Rescaling q to unit length keeps float32 in range for far points and points at infinity.
vec4 sosInverseMap(SosGeometry g, vec2 panorama, vec4 point) {
  vec3 q = point.xyz - point.w * vec3(0.0, panorama.y * g.halfHeight, 0.0);
  float n = length(q);
  if (!(n > 0.0) || point.w < 0.0) return vec4(0.0);
  vec3 u = q / n;
  float w = point.w / n;
  float horizontal2 = u.x * u.x + u.z * u.z;
  float rho = g.radius * w;
#if SOS_PROFILE == kSosProfileCosine
  float b = horizontal2 + rho * rho + u.y * u.y;
  float denom = b + sqrt(max(0.0, b * b - 4.0 * rho * rho * horizontal2));
  return sosFinishInverse(u, horizontal2, w, panorama.x, rho * sqrt(horizontal2 * 2.0 / denom));
#elif SOS_PROFILE == kSosProfileConstant
  if (horizontal2 < rho * rho) return vec4(0.0);
  return sosFinishInverse(u, horizontal2, w, panorama.x, rho);
#else
  // pole_merge: bisection on elevation, as core's inverseBisection; 24 halvings reach float resolution of pi/2.
  float phi = 0.0;
  if (u.y != 0.0) {
    float lo = 0.0;
    float hi = 0.5 * kSosPi;
    float absH = abs(u.y);
    for (int i = 0; i < 24; ++i) {
      float mid = 0.5 * (lo + hi);
      float r = sosRayOriginRadius(g, mid) * w;
      float gValue = sqrt(max(0.0, horizontal2 - r * r)) * sin(mid) - absH * cos(mid);
      if (gValue < 0.0) lo = mid; else hi = mid;
    }
    phi = sign(u.y) * 0.5 * (lo + hi);
  }
  float r = sosRayOriginRadius(g, phi) * w;
  if (horizontal2 < r * r * (1.0 - 1e-5)) return vec4(0.0);
  return sosFinishInverse(u, horizontal2, w, panorama.x, min(r, sqrt(horizontal2)));
#endif
}
#endif  // SOS_PROFILE
