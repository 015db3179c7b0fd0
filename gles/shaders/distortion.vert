// The distortion mesh: a vertex per grid point of one eye's viewport, carrying the eye-buffer coordinates to sample
// for red, green and blue (per-channel UVs correct chromatic aberration).
layout(location = 0) in vec2 aPosition;  // viewport NDC, y up on the physical screen
layout(location = 1) in vec2 aUvRed;
layout(location = 2) in vec2 aUvGreen;
layout(location = 3) in vec2 aUvBlue;

uniform float uFlipY;  // -1 when the target's row 0 is the screen's top row (an image read back), +1 for a window

out vec2 vUvRed;
out vec2 vUvGreen;
out vec2 vUvBlue;

void main() {
  vUvRed = aUvRed;
  vUvGreen = aUvGreen;
  vUvBlue = aUvBlue;
  gl_Position = vec4(aPosition.x, aPosition.y * uFlipY, 0.0, 1.0);
}
