// 3. Pull: a fine texel that holds nothing takes the coarser level (already pulled), interpolated bilinearly.
// Default: in premultiplied form, so that only weighted parents contribute, with a small weight so that it never
// outweighs real data. BACKGROUND: from the parents on the farthest surface (background_layer.glsl).
#ifdef BACKGROUND
#include "background_layer.glsl"
#endif
uniform highp sampler2D uFine;
uniform highp sampler2D uCoarse;  // GL_LINEAR

out vec4 oValue;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 fine = texelFetch(uFine, p, 0);
  if (fine.a > 0.0) {
    oValue = fine;
    return;
  }
#ifdef BACKGROUND
  oValue = backgroundParent(uCoarse, gl_FragCoord.xy);
#else
  // Fine texel centre (p + 0.5) sits at (p + 0.5) / 2 in coarse texels.
  vec4 parent = texture(uCoarse, (gl_FragCoord.xy * 0.5) / vec2(textureSize(uCoarse, 0)));
  oValue = parent.a > 0.0 ? vec4(parent.rgb / parent.a, 1.0) * 1.0e-3 : vec4(0.0);
#endif
}
