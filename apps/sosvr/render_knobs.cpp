#include "render_knobs.hpp"

#include <cstdio>

#include "sosvr/core/render_presets.hpp"

namespace sosvr::app {

RenderSettings RenderKnobs::settings() const {
  RenderSettings s = preset.empty() ? RenderSettings{} : renderPreset(preset).settings;
  // Over a preset only the knobs given on the command line apply; without one, every knob (its default or not).
  auto given = [&](std::string_view flag) {
    const auto it = options.find(flag);
    return preset.empty() || it == options.end() || it->second->count() > 0;
  };
  if (given("--depth-downsample")) s.depthDownsample = depthDownsample;
  if (given("--binning")) s.binning = parseBinning(binning);
  if (given("--closing-radius")) s.closingRadius = closingRadius;
  if (given("--filter")) s.filter = parseLookupFilter(filter);
  if (given("--hypotheses")) s.hypotheses = hypotheses;
  if (given("--eye-scale")) s.eyeScale = eyeScale;
  if (given("--beta")) s.beta = beta;
  if (given("--tolerance")) s.depthTolerance = tolerance;
  if (given("--refine")) s.refineIterations = refine;
  if (given("--splat-targets")) s.splatTargets = parseSplatTargets(splatTargets);
  if (given("--no-hole-fill")) s.holeFill = !noHoleFill;
  if (given("--no-cull")) s.cullTiles = !noCull;
  if (given("--no-far-field-skip")) s.skipFarField = !noFarFieldSkip;
  if (given("--no-pixel-classes")) s.classifyPixels = !noPixelClasses;
  s.validate();
  return s;
}

std::string RenderKnobs::describe() const {
  const RenderSettings s = settings();
  char text[200];
  std::snprintf(text, sizeof text, "%s%sdepth/%d, %s binning, closing %d, %s, %d hypotheses, refine %d, eye scale %g, %s splat targets",
                preset.empty() ? "" : "preset ", preset.empty() ? "" : (preset + ": ").c_str(), s.depthDownsample,
                std::string(binningName(s.binning)).c_str(), s.closingRadius, std::string(lookupFilterName(s.filter)).c_str(),
                s.hypotheses, s.refineIterations, s.eyeScale, std::string(splatTargetsName(s.splatTargets)).c_str());
  return text;
}

void addRenderKnobs(CLI::App& app, RenderKnobs& k) {
  app.add_option("--preset", k.preset, "Start from a measured point of the speed/accuracy front: quality (the paper's algorithm), balanced or fast; knobs given as well apply over it")->check(CLI::IsMember({"quality", "balanced", "fast"}));
  app.add_option("--depth-downsample", k.depthDownsample, "Splat every n-th depth sample per axis")->capture_default_str()->check(CLI::IsMember({1, 2, 4}));
  app.add_option("--binning", k.binning, "Splat target: half (2x per axis) or integer (1x)")->capture_default_str()->check(CLI::IsMember({"half", "integer"}));
  app.add_option("--closing-radius", k.closingRadius, "Morphological closing radius (binned pixels)")->capture_default_str()->check(CLI::Range(0, 16));
  app.add_option("--filter", k.filter, "Colour lookup filter")->capture_default_str()->check(CLI::IsMember({"nearest", "bilinear", "bicubic"}));
  app.add_option("--hypotheses", k.hypotheses, "Panoramas used: 4, or the nearest 2 or 1")->capture_default_str()->check(CLI::IsMember({1, 2, 4}));
  app.add_option("--eye-scale", k.eyeScale, "Internal resolution relative to the output (0, 1]")->capture_default_str()->check(CLI::Range(0.05, 1.0));
  app.add_option("--beta", k.beta, "Softmax sharpness of the view-dependent blend (1/m)")->capture_default_str()->check(CLI::Range(0.0, 1e4));
  app.add_option("--tolerance", k.tolerance, "Relative depth tolerance for blending hypotheses")->capture_default_str()->check(CLI::Range(0.0, 10.0));
  app.add_option("--refine", k.refine, "Depth refinement steps per hypothesis in the merge")->capture_default_str()->check(CLI::Range(0, 8));
  app.add_option("--splat-targets", k.splatTargets, "Splat distances: packed (one RGBA32F target for all four) or sequential (the depth buffer, one hypothesis at a time: less than half the render-target memory, up to 40% slower on llvmpipe)")->capture_default_str()->check(CLI::IsMember({"packed", "sequential"}));
  app.add_flag("--no-hole-fill", k.noHoleFill, "Leave holes black");
  app.add_flag("--no-cull", k.noCull, "Splat tiles outside the frustum too (for measuring the culling)");
  app.add_flag("--no-far-field-skip", k.noFarFieldSkip, "Splat far-field tiles too (for measuring the skip)");
  app.add_flag("--no-pixel-classes", k.noPixelClasses, "Merge every pixel with the whole merge (for measuring the classes)");
  app.add_option("--gpu-depth", k.gpuDepth, "Depth texture format: u16 (inverse, 2 bytes) or float")->capture_default_str()->check(CLI::IsMember({"u16", "float"}));
  for (const char* flag : {"--depth-downsample", "--binning", "--closing-radius", "--filter", "--hypotheses", "--eye-scale", "--beta",
                           "--tolerance", "--refine", "--splat-targets", "--no-hole-fill", "--no-cull", "--no-far-field-skip",
                           "--no-pixel-classes"})
    k.options[flag] = app.get_option(flag);
}

}  // namespace sosvr::app
