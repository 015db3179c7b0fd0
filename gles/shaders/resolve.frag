// The eye image at the output size: bilinear from the (possibly smaller, eye-scaled) composite. The sRGB8 target
// encodes on write. BOTTOM_UP: the output's rows in GL's order (row 0 at the image's bottom), a mirror.
in vec2 vUv;
uniform highp sampler2D uImage;

out vec4 oColor;

void main() {
#ifdef BOTTOM_UP
  oColor = vec4(texture(uImage, vec2(vUv.x, 1.0 - vUv.y)).rgb, 1.0);
#else
  oColor = vec4(texture(uImage, vUv).rgb, 1.0);
#endif
}
