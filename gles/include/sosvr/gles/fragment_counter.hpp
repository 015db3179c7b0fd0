#pragma once
// Counts the fragments draws rasterize: each adds 1.0 into an R32F target under additive blending (EXT_float_blend:
// exact to 2^24 per texel, where 8-bit targets would saturate at the poles' overdraw), then a reduction sums it. For
// bench's work tables, never inside a timed frame.
#include <cstdint>
#include <optional>

#include "sosvr/gles/count_reduction.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/pass_state.hpp"
#include "sosvr/gles/program_variants.hpp"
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

  /// The pixels of a width × height `stencil` that pass glStencilFunc(GL_EQUAL, ref, mask): what a full-screen draw
  /// under that test shades. Draws with its own program and the caller's (attribute-less) vertex array.
  std::uint64_t countStencil(const Renderbuffer& stencil, int width, int height, GLint ref, GLuint mask, CountReduction& reduction);

 private:
  struct Bound {
    explicit Bound(Program p) : program(std::move(p)) {}
    Program program;
  };
  RenderTarget target_;
  RenderTarget stencilTarget_;  // its framebuffer takes the stencil being counted
  std::optional<ScopedPassState> blending_;  // from begin to end
  ProgramVariants<Bound> fullscreen_{"fullscreen.vert", "count_fragment.frag"};
};

}  // namespace sosvr::gles
