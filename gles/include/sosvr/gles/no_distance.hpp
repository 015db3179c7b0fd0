#pragma once
// "No distance" as the GPU targets hold it (DESIGN.md "Coordinates"): GLSL ES 3.00 does not guarantee IEEE infinity,
// so empty and far-field distances are kNoDistance on the GPU, and any value at or beyond kFiniteLimit is read back
// as +inf. kNoDistance is the largest half float, so 16-bit targets (TargetPrecision::Half) hold it exactly; beyond
// 60 km a point's parallax from anywhere in a viewing volume is below a microradian, so treating such distances as
// the far field changes no pixel. The GLSL twin is gles/shaders/no_distance.glsl; neither value ever leaves the GPU
// as a distance.
namespace sosvr::gles {

inline constexpr float kNoDistance = 65504.0f;
inline constexpr float kFiniteLimit = 60000.0f;

}  // namespace sosvr::gles
