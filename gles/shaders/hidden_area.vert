// The part of an eye a headset's lens never shows (OpenXR's hidden triangle mesh, XR_KHR_visibility_mask): triangles
// given on the view's z = −1 plane, i.e. as the tangents of their angles, placed on the eye's target (row 0 at the
// image's top, as eyeRay reads it).
layout(location = 0) in vec2 aTangent;
uniform vec4 uTangents;  // tan(left), tan(right), tan(up), tan(down)

void main() {
  float x = -1.0 + 2.0 * (aTangent.x - uTangents.x) / (uTangents.y - uTangents.x);
  float y = -1.0 + 2.0 * (uTangents.z - aTangent.y) / (uTangents.z - uTangents.w);
  gl_Position = vec4(x, y, 0.0, 1.0);
}
