// 3. The eye image: covered and hidden pixels keep the merged colour; holes take the push-pull fill, the bilinear parent from
// level 1 of the pulled pyramid (the pull's level 0, folded in here: a hole of level 0 takes exactly that parent).
// Written straight into the sRGB8 output when the eye is not scaled, else into the composite that resolve resamples.
// BOTTOM_UP: the output's rows in GL's order (row 0 at the image's bottom, as an OpenXR swapchain image), a mirror.
// MARK_HOLES (a viewer's display option, not a knob): holes in magenta instead of filled, so they can be seen.
// BACKGROUND: the pyramid holds rgb and distance, and a hole takes the parents on the farthest surface.
#include "coverage.glsl"
#ifdef BACKGROUND
#include "background_layer.glsl"
#endif

uniform highp sampler2D uColor;   // merge output, a = coverage
uniform highp sampler2D uCoarse;  // pulled level 1 (premultiplied), GL_LINEAR
uniform int uFill;

out vec4 oColor;

void main() {
#ifdef BOTTOM_UP
  vec2 at = vec2(gl_FragCoord.x, float(textureSize(uColor, 0).y) - gl_FragCoord.y);
#else
  vec2 at = gl_FragCoord.xy;
#endif
  ivec2 p = ivec2(at);
  vec4 c = texelFetch(uColor, p, 0);
  if (!isHole(c.a) || uFill == 0) {
    oColor = vec4(c.rgb, 1.0);
#ifdef MARK_HOLES
    if (isHole(c.a)) oColor = vec4(1.0, 0.0, 1.0, 1.0);
#endif
    return;
  }
#ifdef MARK_HOLES
  oColor = vec4(1.0, 0.0, 1.0, 1.0);
  return;
#endif
#ifdef BACKGROUND
  oColor = vec4(backgroundParent(uCoarse, at).rgb, 1.0);
#else
  vec4 parent = texture(uCoarse, (at * 0.5) / vec2(textureSize(uCoarse, 0)));
  oColor = vec4(parent.a > 0.0 ? parent.rgb / parent.a : vec3(0.0), 1.0);
#endif
}
