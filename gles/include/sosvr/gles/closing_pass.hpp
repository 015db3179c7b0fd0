#pragma once
// 1b and the reduce: the closing's max filter over the splat target (its min filter was the splat's grown points)
// and the nearest of each bin, into the eye-sized hypotheses: every channel at once from a packed splat target, or
// one slot's channel from the depth buffer. Writes the stencil class 1 where any distance landed.
#include <string>

#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/program_variants.hpp"

namespace sosvr::gles {

/// The stencil value of eye pixels where some hypothesis holds a distance (0 elsewhere: the far-field class).
inline constexpr GLint kFiniteClass = 1;

class ClosingPass {
 public:
  /// Builds the variant `expected` uses; throws GlError with the driver's log on failure.
  explicit ClosingPass(const RenderSettings& expected);

  /// Clears the hypotheses and their stencil classes; once per eye, before the first draw.
  void clear(EyeTargets& targets) const;

  /// Closes what the splat target holds into the hypotheses: all channels (slot < 0, packed) or `slot`'s.
  StageWork draw(EyeTargets& targets, int closingRadius, int slot);

 private:
  struct Bound {
    explicit Bound(Program p) : program(std::move(p)), splat(program, "uSplat"), offset(program, "uOffset") {}
    Program program;
    Uniform<int> splat, offset;
  };
  static std::vector<std::string> defines(int closingRadius, int bin, SplatTargets targets);
  ProgramVariants<Bound> variants_{"fullscreen.vert", "close_reduce.frag"};
};

}  // namespace sosvr::gles
