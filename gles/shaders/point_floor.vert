// The point floor of `sosvr bench`: a one-pixel point per vertex, from its id alone (no attributes, no texture
// reads), laid out in rows over the target as a splat's neighbouring samples land near each other. Any splat that
// draws a point per sample pays at least this per point: the pipeline's vertex, setup and binning costs.
#include "point_id.glsl"

uniform ivec2 uGrid;  // points per row, rows

void main() {
  int id = pointId();
  vec2 cell = vec2(float(id % uGrid.x), float(id / uGrid.x)) + 0.5;
  gl_Position = vec4(cell / vec2(uGrid) * 2.0 - 1.0, 0.5, 1.0);
  gl_PointSize = 1.0;
}
