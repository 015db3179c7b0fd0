// 3. Push: each coarser texel averages its (up to) four finer texels; missing ones count as zero.
uniform highp sampler2D uFine;

out vec4 oValue;

void main() {
  ivec2 size = textureSize(uFine, 0);
  ivec2 base = ivec2(gl_FragCoord.xy) * 2;
  vec4 sum = vec4(0.0);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      ivec2 q = base + ivec2(x, y);
      if (q.x < size.x && q.y < size.y) sum += texelFetch(uFine, q, 0);
    }
  oValue = 0.25 * sum;
}
