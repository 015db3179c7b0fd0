#include "render_knobs.hpp"

#include <cstdio>

namespace sosvr::app {

RenderSettings RenderKnobs::settings() const {
  RenderSettings s;
  s.depthDownsample = depthDownsample;
  s.binning = parseBinning(binning);
  s.closingRadius = closingRadius;
  s.filter = parseLookupFilter(filter);
  s.hypotheses = hypotheses;
  s.eyeScale = eyeScale;
  s.beta = beta;
  s.depthTolerance = tolerance;
  s.refineIterations = refine;
  s.holeFill = !noHoleFill;
  s.cullTiles = !noCull;
  s.skipFarField = !noFarFieldSkip;
  s.classifyPixels = !noPixelClasses;
  s.splatTargets = parseSplatTargets(splatTargets);
  s.validate();
  return s;
}

std::string RenderKnobs::describe() const {
  char text[160];
  std::snprintf(text, sizeof text, "depth/%d, %s binning, closing %d, %s, %d hypotheses, refine %d, eye scale %g",
                depthDownsample, binning.c_str(), closingRadius, filter.c_str(), hypotheses, refine, eyeScale);
  return text;
}

void addRenderKnobs(CLI::App& app, RenderKnobs& k) {
  app.add_option("--depth-downsample", k.depthDownsample, "Splat every n-th depth sample per axis")->capture_default_str()->check(CLI::IsMember({1, 2, 4}));
  app.add_option("--binning", k.binning, "Splat target: half (2x per axis) or integer (1x)")->capture_default_str()->check(CLI::IsMember({"half", "integer"}));
  app.add_option("--closing-radius", k.closingRadius, "Morphological closing radius (binned pixels)")->capture_default_str()->check(CLI::Range(0, 16));
  app.add_option("--filter", k.filter, "Colour lookup filter")->capture_default_str()->check(CLI::IsMember({"nearest", "bilinear", "bicubic"}));
  app.add_option("--hypotheses", k.hypotheses, "Panoramas used: 4, or the nearest 2 or 1")->capture_default_str()->check(CLI::IsMember({1, 2, 4}));
  app.add_option("--eye-scale", k.eyeScale, "Internal resolution relative to the output (0, 1]")->capture_default_str()->check(CLI::Range(0.05, 1.0));
  app.add_option("--beta", k.beta, "Softmax sharpness of the view-dependent blend (1/m)")->capture_default_str()->check(CLI::Range(0.0, 1e4));
  app.add_option("--tolerance", k.tolerance, "Relative depth tolerance for blending hypotheses")->capture_default_str()->check(CLI::Range(0.0, 10.0));
  app.add_option("--refine", k.refine, "Depth refinement steps per hypothesis in the merge")->capture_default_str()->check(CLI::Range(0, 8));
  app.add_option("--splat-targets", k.splatTargets, "Splat distances: packed (one RGBA32F target, faster) or sequential (the depth buffer, one hypothesis at a time, a quarter of the memory)")->capture_default_str()->check(CLI::IsMember({"packed", "sequential"}));
  app.add_flag("--no-hole-fill", k.noHoleFill, "Leave holes black");
  app.add_flag("--no-cull", k.noCull, "Splat tiles outside the frustum too (for measuring the culling)");
  app.add_flag("--no-far-field-skip", k.noFarFieldSkip, "Splat far-field tiles too (for measuring the skip)");
  app.add_flag("--no-pixel-classes", k.noPixelClasses, "Merge every pixel with the whole merge (for measuring the classes)");
  app.add_option("--gpu-depth", k.gpuDepth, "Depth texture format: u16 (inverse, 2 bytes) or float")->capture_default_str()->check(CLI::IsMember({"u16", "float"}));
}

}  // namespace sosvr::app
