// Samples the eye buffer once per colour channel; directions outside the eye buffer are black.
precision highp float;

in vec2 vUvRed;
in vec2 vUvGreen;
in vec2 vUvBlue;

uniform sampler2D uEye;  // row 0 (t = 0) is the eye image's top row, as the renderer writes it

layout(location = 0) out vec4 oColor;

float channel(vec2 uv, int c) {
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 0.0;
  return texture(uEye, uv)[c];
}

void main() {
  oColor = vec4(channel(vUvRed, 0), channel(vUvGreen, 1), channel(vUvBlue, 2), 1.0);
}
