#include "sosvr/gles/point_draw.hpp"

#include <stdexcept>

namespace sosvr::gles {

void drawPointIds(const Uniform<int>& pointBase, std::uint64_t first, std::uint64_t count) {
  // Ids are GLSL ints: a draw past 2^31 would wrap (no panorama comes near: 16384 x 8192 is 2^27 samples).
  if (first + count > 0x7fffffffu) throw std::length_error("drawPointIds: point ids beyond 2^31");
  const std::uint64_t perInstance = kPointsPerInstance;
  const std::uint64_t instances = count / perInstance;
  if (instances > 0) {
    pointBase.set(static_cast<int>(first));
    glDrawArraysInstanced(GL_POINTS, 0, kPointsPerInstance, static_cast<GLsizei>(instances));
  }
  const std::uint64_t rest = count - instances * perInstance;
  if (rest > 0) {
    pointBase.set(static_cast<int>(first + instances * perInstance));
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(rest));
  }
}

}  // namespace sosvr::gles
