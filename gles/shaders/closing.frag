// 1b. One separable pass of the morphological closing: min (uTakeMax = 0) or max over 2r+1 texels along uStep.
// Empty pixels hold 3e38, so the min pass grows the foreground into holes and the max pass shrinks it back.
uniform highp sampler2D uInput;
uniform ivec2 uStep;
uniform int uRadius;
uniform int uTakeMax;

out float oDistance;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uInput, 0);
  float best = uTakeMax == 1 ? -3.0e38 : 3.0e38;
  for (int o = -uRadius; o <= uRadius; ++o) {
    ivec2 q = p + o * uStep;
    if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) continue;
    float v = texelFetch(uInput, q, 0).r;
    best = uTakeMax == 1 ? max(best, v) : min(best, v);
  }
  oDistance = best;
}
