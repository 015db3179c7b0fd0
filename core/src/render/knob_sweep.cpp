#include "sosvr/core/render/knob_sweep.hpp"

#include "sosvr/core/render/render_presets.hpp"

namespace sosvr {

std::vector<KnobPoint> knobSweep(bool quick) {
  std::vector<KnobPoint> runs;
  auto add = [&](const char* name, void (*change)(RenderSettings&)) {
    RenderSettings s;
    change(s);
    runs.push_back({name, s, ""});
  };
  add("default", [](RenderSettings&) {});
  add("integer binning", [](RenderSettings& s) { s.binning = Binning::Integer; });
  add("depth/2", [](RenderSettings& s) { s.depthDownsample = 2; });
  add("depth/4", [](RenderSettings& s) { s.depthDownsample = 4; });
  add("hypotheses 2", [](RenderSettings& s) { s.hypotheses = 2; });
  add("hypotheses 1", [](RenderSettings& s) { s.hypotheses = 1; });
  add("eye scale 0.5", [](RenderSettings& s) { s.eyeScale = 0.5; });
  add("fastest", [](RenderSettings& s) {
    s.binning = Binning::Integer, s.depthDownsample = 4, s.closingRadius = 1, s.filter = LookupFilter::Nearest;
    s.hypotheses = 1, s.eyeScale = 0.5;
  });
  add("packed splat targets", [](RenderSettings& s) { s.splatTargets = SplatTargets::Packed; });
  add("no closing mask", [](RenderSettings& s) { s.maskClosing = false; });
  add("footprint trilinear", [](RenderSettings& s) { s.footprint = Footprint::Trilinear; });
  add("half targets", [](RenderSettings& s) { s.targetPrecision = TargetPrecision::Half; });
  // Combinations with all four hypotheses between balanced and fastest, where the front was empty.
  add("eye 0.75, integer, depth/2, bilinear", [](RenderSettings& s) {
    s.eyeScale = 0.75, s.binning = Binning::Integer, s.depthDownsample = 2, s.filter = LookupFilter::Bilinear;
  });
  add("eye 0.5, integer, depth/4, bilinear, closing 1", [](RenderSettings& s) {
    s.eyeScale = 0.5, s.binning = Binning::Integer, s.depthDownsample = 4, s.filter = LookupFilter::Bilinear, s.closingRadius = 1;
  });
  add("eye 0.5, integer, depth/2, bilinear, closing 1 (fast before)", [](RenderSettings& s) {
    s.eyeScale = 0.5, s.binning = Binning::Integer, s.depthDownsample = 2, s.filter = LookupFilter::Bilinear, s.closingRadius = 1;
  });
  // Depth downsampled away from depth edges only (edge density full).
  add("depth/2, full edges", [](RenderSettings& s) { s.depthDownsample = 2, s.edgeDensity = EdgeDensity::Full; });
  add("depth/4, full edges", [](RenderSettings& s) { s.depthDownsample = 4, s.edgeDensity = EdgeDensity::Full; });
  add("integer, depth/2, full edges", [](RenderSettings& s) {
    s.binning = Binning::Integer, s.depthDownsample = 2, s.edgeDensity = EdgeDensity::Full;
  });
  add("integer, depth/4, full edges, bilinear", [](RenderSettings& s) {
    s.binning = Binning::Integer, s.depthDownsample = 4, s.edgeDensity = EdgeDensity::Full, s.filter = LookupFilter::Bilinear;
  });
  add("eye 0.75, integer, depth/2, full edges (bicubic)", [](RenderSettings& s) {
    s.eyeScale = 0.75, s.binning = Binning::Integer, s.depthDownsample = 2, s.edgeDensity = EdgeDensity::Full;
  });
  add("eye 0.5, integer, depth/4, full edges, bilinear, closing 1", [](RenderSettings& s) {
    s.eyeScale = 0.5, s.binning = Binning::Integer, s.depthDownsample = 4, s.edgeDensity = EdgeDensity::Full;
    s.filter = LookupFilter::Bilinear, s.closingRadius = 1;
  });
  // Depth/8 at fast's eye sizes: a sample is then 2-4 eye pixels there, and the splat's cost is per point.
  add("eye 0.35, integer, depth/8, closing 1, nearest", [](RenderSettings& s) {
    s.eyeScale = 0.35, s.binning = Binning::Integer, s.depthDownsample = 8, s.filter = LookupFilter::Nearest, s.closingRadius = 1;
  });
  add("eye 0.35, integer, depth/8, closing 1, bilinear", [](RenderSettings& s) {
    s.eyeScale = 0.35, s.binning = Binning::Integer, s.depthDownsample = 8, s.filter = LookupFilter::Bilinear, s.closingRadius = 1;
  });
  add("eye 0.5, integer, depth/8, closing 1, bilinear", [](RenderSettings& s) {
    s.eyeScale = 0.5, s.binning = Binning::Integer, s.depthDownsample = 8, s.filter = LookupFilter::Bilinear, s.closingRadius = 1;
  });
  add("balanced before: integer, bilinear, eye scale 0.75", [](RenderSettings& s) {
    s.binning = Binning::Integer, s.filter = LookupFilter::Bilinear, s.eyeScale = 0.75;
  });
  for (const RenderPreset& preset : renderPresets()) {
    runs.push_back({"preset " + std::string(preset.name), preset.settings, std::string(preset.name)});
  }
  if (quick) return runs;
  // Combinations, so that the front is dense rather than one knob at a time around the default.
  add("integer, bilinear", [](RenderSettings& s) { s.binning = Binning::Integer, s.filter = LookupFilter::Bilinear; });
  add("integer, depth/2, bilinear", [](RenderSettings& s) {
    s.binning = Binning::Integer, s.depthDownsample = 2, s.filter = LookupFilter::Bilinear;
  });
  add("eye 0.75, integer", [](RenderSettings& s) { s.eyeScale = 0.75, s.binning = Binning::Integer; });
  add("eye 0.5, integer, bilinear", [](RenderSettings& s) { s.eyeScale = 0.5, s.binning = Binning::Integer, s.filter = LookupFilter::Bilinear; });
  add("eye 0.5, integer, depth/2, nearest, closing 1", [](RenderSettings& s) {
    s.eyeScale = 0.5, s.binning = Binning::Integer, s.depthDownsample = 2, s.filter = LookupFilter::Nearest, s.closingRadius = 1;
  });
  add("eye 0.5, 2 hypotheses, integer, depth/2, bilinear", [](RenderSettings& s) {
    s.eyeScale = 0.5, s.hypotheses = 2, s.binning = Binning::Integer, s.depthDownsample = 2, s.filter = LookupFilter::Bilinear;
  });
  add("eye 0.35, integer, depth/4, bilinear, closing 1", [](RenderSettings& s) {
    s.eyeScale = 0.35, s.binning = Binning::Integer, s.depthDownsample = 4, s.filter = LookupFilter::Bilinear, s.closingRadius = 1;
  });
  add("eye 0.5, integer, depth/2, bilinear, footprint", [](RenderSettings& s) {
    s.eyeScale = 0.5, s.binning = Binning::Integer, s.depthDownsample = 2, s.filter = LookupFilter::Bilinear, s.footprint = Footprint::Trilinear;
  });
  add("eye 0.25, integer, depth/4, nearest, closing 1", [](RenderSettings& s) {
    s.eyeScale = 0.25, s.binning = Binning::Integer, s.depthDownsample = 4, s.filter = LookupFilter::Nearest, s.closingRadius = 1;
  });
  add("depth/8", [](RenderSettings& s) { s.depthDownsample = 8; });
  add("closing 1", [](RenderSettings& s) { s.closingRadius = 1; });
  add("closing 3", [](RenderSettings& s) { s.closingRadius = 3; });
  add("nearest", [](RenderSettings& s) { s.filter = LookupFilter::Nearest; });
  add("bilinear", [](RenderSettings& s) { s.filter = LookupFilter::Bilinear; });
  add("eye scale 0.75", [](RenderSettings& s) { s.eyeScale = 0.75; });
  add("refine 1", [](RenderSettings& s) { s.refineIterations = 1; });
  add("fast: integer, depth/2, 2 hypotheses", [](RenderSettings& s) {
    s.binning = Binning::Integer, s.depthDownsample = 2, s.hypotheses = 2;
  });
  return runs;
}

}  // namespace sosvr
