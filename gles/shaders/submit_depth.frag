// The merged distance as the depth image of an OpenXR depth layer (XR_KHR_composition_layer_depth), so that the
// runtime can reproject: window depth of a projection with near plane uNear and the far plane at infinity,
// depth = 1 − near / z for the pixel's eye-space depth z = distance · (−ray.z); no distance (the far field, a hole)
// is depth 1, nearer than the near plane 0. BOTTOM_UP: rows in GL's order, as the swapchain's colour image.
#include "no_distance.glsl"

uniform highp sampler2D uDistance;  // the merge's distance (eye-scaled size), GL_NEAREST
uniform vec4 uTangents;             // tan(left), tan(right), tan(up), tan(down)
uniform vec2 uSize;                 // the output's size
uniform float uNear;

void main() {
#ifdef BOTTOM_UP
  vec2 pixel = vec2(gl_FragCoord.x, uSize.y - gl_FragCoord.y);
#else
  vec2 pixel = gl_FragCoord.xy;
#endif
  float distance = texture(uDistance, pixel / uSize).r;
  vec2 tangent = vec2(uTangents.x + pixel.x / uSize.x * (uTangents.y - uTangents.x),
                      uTangents.z - pixel.y / uSize.y * (uTangents.z - uTangents.w));
  float z = distance / length(vec3(tangent, 1.0));  // the ray (tangent, −1) normalised: −ray.z = 1 / |…|
  gl_FragDepth = distance >= kFiniteLimit ? 1.0 : clamp(1.0 - uNear / z, 0.0, 1.0);
}
