#pragma once
// 3. Push-pull hole filling and the composite: the merge's coverage pushed down a pyramid (weighted by distance, so
// the background fills a hole rather than the occluder; or, --hole-fill-from background, only the farthest surface
// at each level), pulled back up, and composited over the holes, written
// straight into the sRGB8 output (into the composite the resolve upsamples, below eye scale 1). A supersampled eye is
// filled at the output size, after its reduction.
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/program_variants.hpp"

namespace sosvr::gles {

class HoleFillPass {
 public:
  /// Builds the programs `expected` uses; throws GlError with the driver's log on failure.
  explicit HoleFillPass(const RenderSettings& expected);

  /// Fills (when `fill`, from `from`) and composites targets.fillSource() into the final output or targets.composite.
  StageWork draw(EyeTargets& targets, bool fill, HoleFillFrom from);

 private:
  struct Push {
    explicit Push(Program p)
        : program(std::move(p)), color(program, "uColor"), distance(program, "uDistance"), fine(program, "uFine"),
          layerTolerance(program, "uLayerTolerance") {}
    Program program;
    Uniform<int> color, distance, fine;
    Uniform<float> layerTolerance;
  };
  struct Pull {
    explicit Pull(Program p)
        : program(std::move(p)), fine(program, "uFine"), coarse(program, "uCoarse"), layerTolerance(program, "uLayerTolerance") {}
    Program program;
    Uniform<int> fine, coarse;
    Uniform<float> layerTolerance;
  };
  struct Composite {
    explicit Composite(Program p)
        : program(std::move(p)), color(program, "uColor"), coarse(program, "uCoarse"), fill(program, "uFill"),
          layerTolerance(program, "uLayerTolerance") {}
    Program program;
    Uniform<int> color, coarse, fill;
    Uniform<float> layerTolerance;
  };
  ProgramVariants<Push> push_{"fullscreen.vert", "hole_push.frag"};
  ProgramVariants<Pull> pull_{"fullscreen.vert", "hole_pull.frag"};
  ProgramVariants<Composite> composite_{"fullscreen.vert", "hole_composite.frag"};
};

}  // namespace sosvr::gles
