// A hidden pixel of the merge: black with no distance, marked hidden, so that nothing fills it, shades it or fills
// another pixel from it. (Drawn into the stencil alone, with colour writes off, it marks the pixels the closing and
// the merge skip.)
#include "no_distance.glsl"
#include "coverage.glsl"

layout(location = 0) out vec4 oColor;
layout(location = 1) out float oDistance;

void main() {
  oColor = vec4(0.0, 0.0, 0.0, kHidden);
  oDistance = kNoDistance;
}
