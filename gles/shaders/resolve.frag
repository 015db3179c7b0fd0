// The eye image at the output size: bilinear from the (possibly smaller, eye-scaled) composite. The sRGB8 target
// encodes on write.
in vec2 vUv;
uniform highp sampler2D uImage;

out vec4 oColor;

void main() { oColor = vec4(texture(uImage, vUv).rgb, 1.0); }
