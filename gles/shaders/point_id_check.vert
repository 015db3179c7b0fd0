// checkPointIds (point_checks.hpp): each point goes to the pixel its id names (slot id - uFirst, row by row) and
// writes its id + 1 there, so a wrong id leaves its own pixel empty.
#include "point_id.glsl"

uniform int uFirst;
uniform int uWidth;
flat out uint vId;

void main() {
  int id = pointId();
  int slot = id - uFirst;
  vId = uint(id) + 1u;
  gl_PointSize = 1.0;
  gl_Position = vec4((vec2(float(slot % uWidth), float(slot / uWidth)) + 0.5) / float(uWidth) * 2.0 - 1.0, 0.0, 1.0);
}
