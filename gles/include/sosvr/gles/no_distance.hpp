#pragma once
// "No distance" as the GPU targets hold it (DESIGN.md "Coordinates"): GLSL ES 3.00 does not guarantee IEEE infinity,
// so empty and far-field distances are kNoDistance on the GPU, and any value at or beyond kFiniteLimit is read back
// as +inf. The GLSL twin is gles/shaders/no_distance.glsl; neither value ever leaves the GPU as a distance.
namespace sosvr::gles {

inline constexpr float kNoDistance = 3.0e38f;
inline constexpr float kFiniteLimit = 1.0e30f;

}  // namespace sosvr::gles
