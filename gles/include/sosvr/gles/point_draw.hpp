#pragma once
// Attribute-less point draws whose gl_VertexID every conformant driver counts alike: ids [first, first + count) as
// instances of kPointsPerInstance vertices from vertex 0 (the shader adds uPointBase and gl_InstanceID), never one
// glDrawArrays of millions of vertices from a non-zero first, a corner some drivers get wrong (Mesa 22.3's softpipe
// restarts gl_VertexID every 4096 vertices: docs/portability.md). The GLSL twin is gles/shaders/point_id.glsl.
#include <cstdint>

#include "sosvr/gles/program.hpp"

namespace sosvr::gles {

inline constexpr int kPointsPerInstance = 1024;

/// Draws the points of ids [first, first + count) with the bound program, whose `pointBase` is point_id.glsl's
/// uPointBase: one instanced draw for the whole instances, one plain draw of fewer than kPointsPerInstance for the rest.
void drawPointIds(const Uniform<int>& pointBase, std::uint64_t first, std::uint64_t count);

/// Sets uPointBase to 0 for indexed draws, whose index is the id.
inline void usePointIndices(const Uniform<int>& pointBase) { pointBase.set(0); }

}  // namespace sosvr::gles
