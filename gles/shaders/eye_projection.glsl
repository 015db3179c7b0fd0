// World point -> eye target coordinates, the GLSL twin of core's EyeCamera::project. Row 0 of every target is the
// image's top row (window y grows with the image row), so readbacks come out in image order.

struct EyeProjection {
  mat3 worldToEye;  // R^-1 of the eye pose
  vec3 position;    // eye position, world
  vec4 tangents;    // tan(left), tan(right), tan(up), tan(down)
  vec2 size;        // target pixels (binned, with the guard band added by the caller through `offset`)
  vec2 offset;      // guard band, pixels
};

// Returns (x, y, distance, ok): continuous target pixel coordinates (pixel centres at +0.5) and the distance from the
// eye; ok = 0 behind the eye.
vec4 eyeProject(EyeProjection e, vec3 point) {
  vec3 local = e.worldToEye * (point - e.position);
  if (!(local.z < 0.0)) return vec4(0.0);
  vec2 tangent = local.xy / -local.z;
  vec2 inner = e.size - 2.0 * e.offset;
  float x = (tangent.x - e.tangents.x) / (e.tangents.y - e.tangents.x) * inner.x + e.offset.x;
  float y = (e.tangents.z - tangent.y) / (e.tangents.z - e.tangents.w) * inner.y + e.offset.y;
  return vec4(x, y, length(local), 1.0);
}
