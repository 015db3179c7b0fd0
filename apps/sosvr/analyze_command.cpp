// `sosvr analyze`: what a dataset requires at an eye resolution (near and far content, far-field share, parallax
// across the viewing volume and so the degrees of freedom it needs), and the cheapest knob setting whose views stay
// within --max-loss dB of the paper default's, measured on views inside the volume.
#include <cstdio>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "dataset_warnings.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/scene_requirements.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "sosvr/core/scenes/viewpoints.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/knob_measurement.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {

struct AnalyzeOptions {
  std::string sos;
  std::string size = "1344x1600";
  std::string fov = kDefaultEyeFovDegrees;
  double maxLoss = 0.5;
  int views = 4;
  std::uint64_t seed = 1;
  bool thorough = false;
  std::string json;
};

nlohmann::json measuredJson(const gles::MeasuredKnobPoint& m, double referencePsnr) {
  return {{"name", m.point.name}, {"knobs", nlohmann::json::parse(knobsJson(m.point.settings))}, {"frame_ms", m.frameMs},
          {"psnr", m.psnr}, {"loss_db", referencePsnr - m.psnr}};
}

int runAnalyze(const AnalyzeOptions& o) {
  if (!o.json.empty()) requireWritableOutput(o.json);
  const auto [width, height] = parseSize(o.size);
  const Fov fov = parseFovDegrees(o.fov);
  SosSourceRequest request;
  request.folder = o.sos;
  const SosSource source = openSosSource(request);
  const SosTexels& dataset = source.texels;
  warnImplausible(dataset.manifest.params, (std::filesystem::path(o.sos) / "sos.json").string());
  const SceneRequirements need = analyzeSceneRequirements(dataset, EyeCamera{Pose{}, fov, width, height});
  const SosParams& params = dataset.manifest.params;

  std::printf("%s: SOS %dx%d, eye %dx%d, FOV %s\n", o.sos.c_str(), dataset.colorWidth(), dataset.colorHeight(), width, height,
              o.fov.c_str());
  std::printf("nearest depth %.3f m; far field beyond %.1f m (parallax under half a pixel from anywhere in the volume)\n",
              need.nearestDepth, need.farFieldDistance);
  std::printf("far field per panorama:");
  for (size_t k = 0; k < 4; ++k)
    std::printf(" %s %.1f%%", std::string(panoramaName(kPanoramas[k])).c_str(), 100.0 * need.farFraction[k]);
  std::printf("\nlargest parallax across the volume (radius %.3f m, half height %.3f m): %.1f px horizontal, %.1f px vertical: "
              "the content needs %d-DoF\n",
              params.radius, params.halfHeight, need.horizontalParallaxPixels, need.verticalParallaxPixels, need.degreesOfFreedom);

  nlohmann::json doc;
  doc["nearest_depth_m"] = need.nearestDepth;
  doc["far_field_distance_m"] = need.farFieldDistance;
  for (size_t k = 0; k < 4; ++k) doc["far_fraction"][std::string(panoramaName(kPanoramas[k]))] = need.farFraction[k];
  doc["parallax_px"] = {{"horizontal", need.horizontalParallaxPixels}, {"vertical", need.verticalParallaxPixels}};
  doc["degrees_of_freedom"] = need.degreesOfFreedom;

  if (!source.scene) {
    std::printf("no ground truth (the dataset names no built-in scene): the cheapest setting within --max-loss is not measured\n");
  } else {
    const Scene& scene = *source.scene;
    const platform::HeadlessContext context = platform::HeadlessContext::create();
    const gles::CapabilityReport caps = gles::requireRendererCapabilities();
    const std::vector<KnobPoint> points = knobSweep(!o.thorough);
    const gles::GpuSosDataset gpu(dataset, gles::colorLevelsFor(points));
    gles::SosRenderer renderer(gpu);
    std::vector<EyeCamera> eyes;
    std::vector<ColorImage> truths;
    {
      ProgressBar bar("ground truth");
      for (const Pose& pose : randomViewpoints(o.views, o.seed, params, ViewpointRegion::Volume)) {
        eyes.push_back(EyeCamera{pose, fov, width, height});
        TraceOptions trace;
        trace.samplesPerAxis = 2;
        truths.push_back(traceEyeView(scene, eyes.back(), trace).color);
        bar.update(static_cast<double>(eyes.size()) / o.views);
      }
    }
    std::vector<gles::MeasuredKnobPoint> measured;
    {
      ProgressBar bar("measuring");
      measured = gles::measureKnobPoints(renderer, eyes, truths, points, [&](double f) { bar.update(f); });
    }
    const double reference = measured.front().psnr;
    std::printf("\n%d views inside the volume (seed %llu), one eye each:\n", o.views, static_cast<unsigned long long>(o.seed));
    std::printf("| setting | ms per eye | PSNR dB | loss dB |\n| --- | --- | --- | --- |\n");
    for (const auto& m : measured) std::printf("| %s | %.0f | %.2f | %.2f |\n", m.point.name.c_str(), m.frameMs, m.psnr, reference - m.psnr);
    const gles::MeasuredKnobPoint& best = gles::cheapestWithin(measured, o.maxLoss);
    std::printf("cheapest within %.2f dB of the paper default: %s, %.0f ms per eye (%.1fx the default's speed), %.2f dB: %s\n",
                o.maxLoss, best.point.name.c_str(), best.frameMs, measured.front().frameMs / best.frameMs, best.psnr,
                describeKnobs(best.point.settings).c_str());
    const std::string options = knobsCommandLine(best.point.settings);
    std::printf("to render with it: sosvr render --sos %s%s%s%s\n", o.sos.c_str(), options.empty() ? "" : " ", options.c_str(),
                o.json.empty() ? "" : (" (or --settings " + o.json + ")").c_str());
    doc["views"] = o.views;
    doc["max_loss_db"] = o.maxLoss;
    for (const auto& m : measured) doc["points"].push_back(measuredJson(m, reference));
    doc["cheapest"] = measuredJson(best, reference);
    doc["renderer"] = caps.renderer;
  }
  if (!o.json.empty()) writeJsonFile(o.json, doc);
  return 0;
}

}  // namespace

Command addAnalyzeCommand(CLI::App& parent) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = parent.add_subcommand("analyze", "What a dataset requires at an eye resolution, and the cheapest setting within a quality loss");
  sub->add_option("--sos", o->sos, "SOS dataset folder")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--size", o->size, "Eye size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--fov", o->fov, "Field of view L,R,U,D in degrees (XrFovf order)")->capture_default_str()->check(validatorFrom(parseFovDegrees, "L,R,U,D"));
  sub->add_option("--max-loss", o->maxLoss, "PSNR the chosen setting may lose against the paper default (dB)")->capture_default_str()->check(CLI::Range(0.0, 60.0));
  sub->add_option("--views", o->views, "Views inside the viewing volume to measure on")->capture_default_str()->check(CLI::Range(1, 64));
  sub->add_option("--seed", o->seed, "Seed of the views")->capture_default_str();
  sub->add_flag("--thorough", o->thorough, "Measure the knob combinations too (as bench without --quick)");
  sub->add_option("--json", o->json, "Also write the results as JSON");
  return {sub, [o] { return runAnalyze(*o); }};
}

}  // namespace sosvr::app
