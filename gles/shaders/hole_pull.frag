// 3. Pull: a fine texel with no weight takes its (already pulled) parent's normalized colour, with a small weight
// so that it never outweighs real data further down.
uniform highp sampler2D uFine;
uniform highp sampler2D uCoarse;

out vec4 oValue;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 fine = texelFetch(uFine, p, 0);
  if (fine.a > 0.0) {
    oValue = fine;
    return;
  }
  vec4 parent = texelFetch(uCoarse, p / 2, 0);
  oValue = parent.a > 0.0 ? vec4(parent.rgb / parent.a, 1.0) * 1.0e-3 : vec4(0.0);
}
