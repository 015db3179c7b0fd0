// measurePointRasterOffset (point_raster.hpp): one point of uSize pixels at window position uPosition.
uniform vec2 uPosition;
uniform vec2 uViewport;
uniform float uSize;

void main() {
  gl_PointSize = uSize;
  gl_Position = vec4(uPosition / uViewport * 2.0 - 1.0, 0.0, 1.0);
}
