#pragma once
// 1b and the reduce: the closing's max filter over the splat target (its min filter was the splat's grown points)
// and the nearest of each bin, into the eye-sized hypotheses: every channel at once from a packed splat target, or
// one slot's channel from the depth buffer. Raises kFiniteClass where any distance landed (stencil_bits.hpp).
#include <string>
#include <vector>

#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/count_reduction.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/fragment_counter.hpp"
#include "sosvr/gles/hidden_area_pass.hpp"
#include "sosvr/gles/program_variants.hpp"
#include "sosvr/gles/stencil_bits.hpp"

namespace sosvr::gles {

class ClosingPass {
 public:
  /// Builds the variants `expected` uses; throws GlError with the driver's log on failure.
  explicit ClosingPass(const RenderSettings& expected);

  /// Whether a texel lies in all of an eye pixel's windows, so that one read can mask the far field out of the reduce
  /// (closing_window.glsl): every radius but 0 at half binning.
  static bool hasSharedTexel(int closingRadius, int bin) { return bin - 1 <= 2 * closingRadius; }
  /// Whether the reduce is drawn under the mask: asked for (RenderSettings::maskClosing) and possible.
  static bool masked(const RenderSettings& s, int bin) { return s.maskClosing && hasSharedTexel(s.closingRadius, bin); }

  /// Clears the hypotheses and their stencil classes; once per eye, before the first draw.
  void clear(EyeTargets& targets) const;

  /// Closes what the splat target holds into the hypotheses: all channels (slot < 0, packed) or `slot`'s. With a
  /// counter, the work counts the fragments the reduce shades (those its mask passes).
  StageWork draw(EyeTargets& targets, const RenderSettings& s, int slot, FragmentCounter* counter = nullptr,
                 CountReduction* reduction = nullptr);

 private:
  struct Bound {
    explicit Bound(Program p) : program(std::move(p)), splat(program, "uSplat"), offset(program, "uOffset") {}
    Program program;
    Uniform<int> splat, offset;
  };
  static std::vector<std::string> defines(const RenderSettings& s, int bin);
  /// Binds `b` to read the splat target.
  static void use(const Bound& b, const EyeTargets& targets);
  ProgramVariants<Bound> reduce_{"fullscreen.vert", "close_reduce.frag"};
  ProgramVariants<Bound> mask_{"fullscreen.vert", "close_mask.frag"};
};

}  // namespace sosvr::gles
