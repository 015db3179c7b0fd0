// Covered pixels keep the merged colour; holes take the push-pull fill (when enabled).
uniform highp sampler2D uColor;   // merge output, a = covered
uniform highp sampler2D uFilled;  // pulled level 0 (premultiplied)
uniform int uFill;

out vec4 oColor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = texelFetch(uColor, p, 0);
  if (c.a > 0.5 || uFill == 0) {
    oColor = vec4(c.rgb, 1.0);
    return;
  }
  vec4 f = texelFetch(uFilled, p, 0);
  oColor = vec4(f.a > 0.0 ? f.rgb / f.a : vec3(0.0), 1.0);
}
