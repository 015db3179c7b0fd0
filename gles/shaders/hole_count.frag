// Hole fraction by reduction: each texel sums the holes of a 4 x 4 block (exact integers in float32 up to 2^24).
// The first pass reads the merge colour's coverage (a), later passes the partial sums (r).
uniform highp sampler2D uInput;
uniform int uFirst;

out float oCount;

void main() {
  ivec2 size = textureSize(uInput, 0);
  ivec2 base = ivec2(gl_FragCoord.xy) * 4;
  float sum = 0.0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      ivec2 q = base + ivec2(x, y);
      if (q.x >= size.x || q.y >= size.y) continue;
      vec4 v = texelFetch(uInput, q, 0);
      sum += uFirst == 1 ? (v.a > 0.5 ? 0.0 : 1.0) : v.r;
    }
  oCount = sum;
}
