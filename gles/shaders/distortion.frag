// Samples the eye buffer once per colour channel; directions outside the eye buffer are black.
precision highp float;

in vec2 vUvRed;
in vec2 vUvGreen;
in vec2 vUvBlue;

uniform sampler2D uEye;  // row 0 (t = 0) is the eye image's top row, as the renderer writes it
uniform int uEncodeSrgb;  // 1: the target keeps values as written (a window), so encode linear -> sRGB here

layout(location = 0) out vec4 oColor;

float channel(vec2 uv, int c) {
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 0.0;
  return texture(uEye, uv)[c];
}

vec3 encodeSrgb(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
  vec3 colour = vec3(channel(vUvRed, 0), channel(vUvGreen, 1), channel(vUvBlue, 2));
  oColor = vec4(uEncodeSrgb == 1 ? encodeSrgb(colour) : colour, 1.0);
}
