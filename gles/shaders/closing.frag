// 1b. One separable pass of the morphological closing: min (TAKE_MAX undefined) or max over 2 RADIUS + 1 texels along
// uStep. Empty pixels hold 3e38, so the min pass grows the foreground into holes and the max pass shrinks it back.
// Each channel is one hypothesis. RADIUS is compiled in so the loop unrolls; clamp-to-edge nearest sampling repeats the
// border texel, which leaves a min or max unchanged, so no bounds test is needed.
#ifndef RADIUS
#define RADIUS 2
#endif

uniform highp sampler2D uInput;
uniform vec2 uStep;  // one texel along the filter axis, in texture coordinates

out vec4 oDistance;

void main() {
  vec2 centre = gl_FragCoord.xy / vec2(textureSize(uInput, 0));
#ifdef TAKE_MAX
  vec4 best = vec4(-3.0e38);
#else
  vec4 best = vec4(3.0e38);
#endif
  for (int o = -RADIUS; o <= RADIUS; ++o) {
    vec4 v = texture(uInput, centre + float(o) * uStep);
#ifdef TAKE_MAX
    best = max(best, v);
#else
    best = min(best, v);
#endif
  }
  oDistance = best;
}
