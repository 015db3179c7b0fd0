// A video frame's colour into the panorama's sRGB8 texture: Y' read at the pixel, Cb and Cr bilinearly at the
// pixel's chroma position (the stream's siting), the stream's matrix and range (one affine map, core's yuvToRgb),
// then sRGB decoded to linear, which the sRGB target encodes again on write. Rows are the frame's: the target's
// texel row y is the frame's row y.
uniform highp sampler2D uLuma;    // R8, W×H
uniform highp sampler2D uCb;      // R8, ⌈W/2⌉×⌈H/2⌉, GL_LINEAR, clamped
uniform highp sampler2D uCr;
uniform highp mat4 uYuvToRgb;     // (Y', Cb, Cr, 1) as texture values → (R', G', B', 1)
uniform highp vec2 uSitingOffset; // chroma sample i sits at luma coordinate 2i + offset

out vec4 oColor;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec2 chromaSize = vec2(textureSize(uCb, 0));
  vec2 chroma = (gl_FragCoord.xy - uSitingOffset) * 0.5;  // in chroma samples, sample i at i
  vec2 uv = (chroma + 0.5) / chromaSize;
  vec4 yuv = vec4(texelFetch(uLuma, pixel, 0).r, texture(uCb, uv).r, texture(uCr, uv).r, 1.0);
  vec3 encoded = clamp((uYuvToRgb * yuv).rgb, 0.0, 1.0);
  oColor = vec4(srgbToLinear(encoded), 1.0);
}
