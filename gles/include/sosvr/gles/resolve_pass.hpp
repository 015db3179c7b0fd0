#pragma once
// The scaled eye's change of size. Below scale 1 the last step: the composite (RGBA16F) upsampled bilinearly into the
// sRGB8 output. Above it (supersampled) the step before the hole fill: the merge reduced to the output size, silhouette
// pixels averaged by coverage, the rest kept sharp, holes left for the fill.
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
  struct Upsample {
    explicit Upsample(Program p) : program(std::move(p)), image(program, "uImage") {}
    Program program;
    Uniform<int> image;
  };
  struct Reduce {
    explicit Reduce(Program p)
        : program(std::move(p)), image(program, "uImage"), distance(program, "uDistance"), step(program, "uStep") {}
    Program program;
    Uniform<int> image, distance;
    Uniform<float> step;
  };
  ProgramVariants<Upsample> upsample_{"fullscreen.vert", "resolve.frag"};
  ProgramVariants<Reduce> reduce_{"fullscreen.vert", "resolve_supersampled.frag"};
};

}  // namespace sosvr::gles
