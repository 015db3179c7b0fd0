// From the binned target (with its guard band) to eye pixels: the nearest distance of each b x b block.
uniform highp sampler2D uInput;
uniform int uBin;
uniform int uOffset;

out vec4 oDistance;

void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * uBin + uOffset;
  vec4 best = vec4(3.0e38);
  for (int y = 0; y < uBin; ++y)
    for (int x = 0; x < uBin; ++x) best = min(best, texelFetch(uInput, base + ivec2(x, y), 0));
  oDistance = best;
}
