// 1b's mask: the eye pixels whose closing can find a distance, marked in the stencil (ClosingPass), so that the reduce
// is drawn under the stencil test and the far field, rejected before shading, costs it nothing. A pixel whose shared
// texel holds no distance is closed to none whatever the rest of its window holds (closing_window.glsl); the others
// survive. (A branch around the reduce's reads would not do: llvmpipe runs a branch that no lane of its group takes,
// and a discard ahead of them turns its early stencil test off.)
#include "closing_window.glsl"

void main() {
  if (NONE(READ(windowBase() + SHARED_TEXEL))) discard;
}
