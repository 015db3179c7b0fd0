// A flat panel in the world (the rating screen), seen by one eye: each eye pixel's ray meets the panel's plane or
// passes it; behind the panel is a plain background. The eye ray follows DESIGN.md's camera model.
precision highp float;
#include "eye_ray.glsl"

uniform mat3 uEyeToWorld;   // eye orientation
uniform vec4 uTangents;     // tan(left), tan(right), tan(up), tan(down)
uniform vec2 uSize;         // eye target pixels
uniform vec3 uCentre;       // panel centre relative to the eye (world axes): float32 stays exact near the eye
uniform vec3 uHalfRight;    // half the panel's width, along its rows
uniform vec3 uHalfUp;       // half its height, towards its top row
uniform sampler2D uPanel;   // row 0 (t = 0) is the panel's top
uniform vec3 uBackground;   // linear colour

layout(location = 0) out vec4 oColor;

void main() {
  vec3 ray = eyeRay(uEyeToWorld, uTangents, uSize, gl_FragCoord.xy);
  vec3 normal = cross(uHalfRight, uHalfUp);
  float facing = dot(ray, normal);
  vec3 colour = uBackground;
  if (abs(facing) > 1e-8) {
    float t = dot(uCentre, normal) / facing;
    if (t > 0.0) {
      vec3 q = t * ray - uCentre;
      vec2 ab = vec2(dot(q, uHalfRight) / dot(uHalfRight, uHalfRight), dot(q, uHalfUp) / dot(uHalfUp, uHalfUp));
      if (all(lessThanEqual(abs(ab), vec2(1.0)))) colour = texture(uPanel, vec2(ab.x + 1.0, 1.0 - ab.y) * 0.5).rgb;
    }
  }
  oColor = vec4(colour, 1.0);
}
