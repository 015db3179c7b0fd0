#pragma once
// Run-time checks of the driver behaviours the splat relies on (docs/portability.md), for `sosvr selftest`: the ids
// of attribute-less point draws, and where points land once moved by the measured raster offset.
#include <cstdint>

#include <glm/vec2.hpp>

namespace sosvr::gles {

/// Draws ids [first, first + count) through drawPointIds (instanced), then through an index buffer (indexed, as the
/// listed samples are drawn), and returns how many ids either form got wrong. count <= 65536.
std::uint64_t checkPointIds(std::uint64_t first, std::uint64_t count);

/// Points of sizes 1 to 5 at `perSize` deterministic sub-pixel positions each (none within 1/64 px of a tie), moved
/// by `offset` as the splat moves its points: how many cover other pixels than OpenGL ES 3.0.6 section 3.4.1 gives.
int countMisplacedPoints(glm::vec2 offset, int perSize);

}  // namespace sosvr::gles
