#pragma once
// The scaled eye's last step: the composite (eye-scaled, RGBA16F) to the sRGB8 output. Below scale 1 a bilinear
// upsample; above it (supersampled) a reduction that averages silhouette pixels by coverage and keeps the rest sharp.
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/program_variants.hpp"

namespace sosvr::gles {

class ResolvePass {
 public:
  /// Builds the program when `expected` scales the eye (else on first use); throws GlError with the driver's log.
  explicit ResolvePass(const RenderSettings& expected);
  /// `depthTolerance`: the relative spread of merged distances under an output pixel that makes it a silhouette.
  StageWork draw(EyeTargets& targets, double depthTolerance);

 private:
  struct Upsample {
    explicit Upsample(Program p) : program(std::move(p)), image(program, "uImage") {}
    Program program;
    Uniform<int> image;
  };
  struct Reduce {
    explicit Reduce(Program p)
        : program(std::move(p)), image(program, "uImage"), distance(program, "uDistance"), tolerance(program, "uTolerance") {}
    Program program;
    Uniform<int> image, distance;
    Uniform<float> tolerance;
  };
  ProgramVariants<Upsample> upsample_{"fullscreen.vert", "resolve.frag"};
  ProgramVariants<Reduce> reduce_{"fullscreen.vert", "resolve_supersampled.frag"};
};

}  // namespace sosvr::gles
