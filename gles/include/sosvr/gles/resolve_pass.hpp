#pragma once
// The scaled eye's last step: the composite (eye-scaled, RGBA16F) resampled bilinearly to the sRGB8 output.
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/program_variants.hpp"

namespace sosvr::gles {

class ResolvePass {
 public:
  /// Builds the program when `expected` scales the eye (else on first use); throws GlError with the driver's log.
  explicit ResolvePass(const RenderSettings& expected);
  StageWork draw(EyeTargets& targets);

 private:
  struct Bound {
    explicit Bound(Program p) : program(std::move(p)), image(program, "uImage") {}
    Program program;
    Uniform<int> image;
  };
  ProgramVariants<Bound> resolve_{"fullscreen.vert", "resolve.frag"};
};

}  // namespace sosvr::gles
