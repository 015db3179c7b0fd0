// A video frame's colour into the panorama's sRGB8 texture: Y' read at the pixel, Cb and Cr bilinearly at the
// pixel's chroma position (the stream's siting), the stream's matrix and range (one affine map, core's yuvToRgb),
// then sRGB decoded to linear, which the sRGB target encodes again on write. Rows are the frame's: the target's
// texel row y is the frame's row y. The chroma taps are fetched and weighted here in float, as core's yuv420ToRgb
// does, not by the sampler: GPUs (llvmpipe among them) filter 8-bit textures at 8-bit precision, which costs up to
// two codes of red or blue after the matrix's gain.
uniform highp sampler2D uLuma;    // R8, W×H
uniform highp sampler2D uCb;      // R8, ⌈W/2⌉×⌈H/2⌉
uniform highp sampler2D uCr;
uniform highp mat4 uYuvToRgb;     // (Y', Cb, Cr, 1) as texture values → (R', G', B', 1)
uniform highp vec2 uSitingOffset; // chroma sample i sits at luma coordinate 2i + offset

out vec4 oColor;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

// Bilinear at `chroma` (in samples, sample i at i), clamped at the borders.
vec2 chromaAt(vec2 chroma) {
  ivec2 last = textureSize(uCb, 0) - 1;
  vec2 c = clamp(chroma, vec2(0.0), vec2(last));
  ivec2 a = ivec2(floor(c));
  ivec2 b = min(a + 1, last);
  vec2 t = c - vec2(a);
  vec2 top = mix(vec2(texelFetch(uCb, a, 0).r, texelFetch(uCr, a, 0).r), vec2(texelFetch(uCb, ivec2(b.x, a.y), 0).r, texelFetch(uCr, ivec2(b.x, a.y), 0).r), t.x);
  vec2 bottom = mix(vec2(texelFetch(uCb, ivec2(a.x, b.y), 0).r, texelFetch(uCr, ivec2(a.x, b.y), 0).r), vec2(texelFetch(uCb, b, 0).r, texelFetch(uCr, b, 0).r), t.x);
  return mix(top, bottom, t.y);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec2 chroma = chromaAt((gl_FragCoord.xy - uSitingOffset) * 0.5);
  vec4 yuv = vec4(texelFetch(uLuma, pixel, 0).r, chroma, 1.0);
  vec3 encoded = clamp((uYuvToRgb * yuv).rgb, 0.0, 1.0);
  oColor = vec4(srgbToLinear(encoded), 1.0);
}
