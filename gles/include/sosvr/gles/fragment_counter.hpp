#pragma once
// Counts the fragments draws rasterize: each adds 1.0 into an R32F target under additive blending (EXT_float_blend:
// exact to 2^24 per texel, where 8-bit targets would saturate at the poles' overdraw), then a reduction sums it. For
// bench's work tables, never inside a timed frame.
#include <cstdint>

#include "sosvr/gles/count_reduction.hpp"
#include "sosvr/gles/render_target.hpp"

namespace sosvr::gles {

class FragmentCounter {
 public:
  /// Whether this driver can count: float colour targets with blending.
  static bool supported();

  /// Binds a cleared width × height count target with additive blending; draw with a program writing 1.0.
  void begin(int width, int height);
  /// Ends counting: the fragments drawn since begin().
  std::uint64_t end(CountReduction& reduction);

 private:
  RenderTarget target_;
};

}  // namespace sosvr::gles
