// "No distance" on the GPU (DESIGN.md "Coordinates"): GLSL ES 3.00 does not guarantee IEEE infinity in shaders, so
// empty targets and far-field hypotheses hold kNoDistance, and anything at or beyond kFiniteLimit is not a distance.
// kNoDistance is the largest half float, so that 16-bit targets (--target-precision half) hold it exactly; beyond
// 60 km a point's parallax anywhere in a viewing volume is below a microradian, so the far field loses nothing.
// The C++ twin is sosvr/gles/no_distance.hpp; readbacks turn these into +inf.
const float kNoDistance = 65504.0;
const float kFiniteLimit = 60000.0;
