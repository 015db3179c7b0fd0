// 3. Push-pull, level 0: covered pixels weighted by their distance (background-biased fill), holes weigh nothing.
uniform highp sampler2D uColor;     // merge output: rgb, a = covered
uniform highp sampler2D uDistance;  // merge distance

out vec4 oValue;  // premultiplied rgb, weight

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = texelFetch(uColor, p, 0);
  float w = c.a > 0.5 ? 1.0 + min(texelFetch(uDistance, p, 0).r, 100.0) : 0.0;
  oValue = vec4(c.rgb * w, w);
}
