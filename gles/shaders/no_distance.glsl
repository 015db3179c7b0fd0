// "No distance" on the GPU (DESIGN.md "Coordinates"): GLSL ES 3.00 does not guarantee IEEE infinity in shaders, so
// empty targets and far-field hypotheses hold kNoDistance, and anything at or beyond kFiniteLimit is not a distance.
// The C++ twin is sosvr/gles/no_distance.hpp; readbacks turn these into +inf.
const float kNoDistance = 3.0e38;
const float kFiniteLimit = 1.0e30;
