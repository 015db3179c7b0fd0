// A hidden pixel of the merge: covered black with no distance, so that nothing fills it or shades it. (Drawn into
// the stencil alone, with colour writes off, it marks the pixels the closing and the merge skip.)
#include "no_distance.glsl"

layout(location = 0) out vec4 oColor;
layout(location = 1) out float oDistance;

void main() {
  oColor = vec4(0.0, 0.0, 0.0, 1.0);
  oDistance = kNoDistance;
}
