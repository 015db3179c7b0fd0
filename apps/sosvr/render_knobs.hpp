#pragma once
// The renderer's speed/accuracy knobs as command-line options, shared by `render`, `eval` and `bench`.
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "sosvr/core/render_settings.hpp"

namespace sosvr::app {

struct RenderKnobs {
  std::string preset;  ///< empty: each knob's default (the paper's algorithm)
  int depthDownsample = 1;
  std::string binning = "half";
  int closingRadius = 2;
  std::string filter = "bicubic";
  int hypotheses = 4;
  double eyeScale = 1.0;
  double beta = 25.0;
  double tolerance = 0.05;
  int refine = 0;
  bool noHoleFill = false;
  bool noCull = false;
  bool noFarFieldSkip = false;
  bool noPixelClasses = false;
  std::string splatTargets = "packed";
  std::string gpuDepth = "u16";
  std::map<std::string, CLI::Option*, std::less<>> options;  ///< filled by addRenderKnobs: which knobs were given

  /// The preset (when given) with the knobs given on the command line over it; throws sosvr::Error naming the knob
  /// when a value is out of range.
  RenderSettings settings() const;
  /// "depth/1 half r2 bicubic h4 scale 1"
  std::string describe() const;
};

void addRenderKnobs(CLI::App& app, RenderKnobs& knobs);

}  // namespace sosvr::app
