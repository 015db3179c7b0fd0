// `sosvr analyze`: what a dataset requires at an eye resolution (near and far content, far-field share, parallax
// across the viewing volume and so the degrees of freedom it needs), and the cheapest knob setting whose views stay
// within --max-loss dB of the paper default's: against truth traced from its built-in scene, its stored ground
// truth, or, where it has neither, the quality preset's render (gles/analysis_reference.hpp); and what the content
// lets the renderer skip (far-field tiles, hypotheses: core's content_decisions), each measured.
#include <algorithm>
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
#include "sosvr/core/render/content_decisions.hpp"
#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/scene_requirements.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "sosvr/core/scenes/viewpoints.hpp"
#include "sosvr/core/scenes/ground_truth.hpp"
#include "sosvr/gles/analysis_reference.hpp"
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
  std::string reference = "auto";
  int frames = 3;
};

// The frames analyzed: a still's one; --frames of a sequence's, evenly spaced from its first to its last.
std::vector<std::int64_t> framesToAnalyze(const SosTexels& first, int count) {
  if (!first.manifest.sequence) return {0};
  const std::int64_t total = first.manifest.sequence->frames;
  const std::int64_t n = std::min<std::int64_t>(count, total);
  std::vector<std::int64_t> out;
  for (std::int64_t i = 0; i < n; ++i) out.push_back(n == 1 ? 0 : i * (total - 1) / (n - 1));
  return out;
}

// Where a dataset keeps the ground truth of a frame: a still's ground_truth/, a sequence frame's ground_truth/NNNNN/.
std::filesystem::path storedTruthFolder(const std::string& sos, const SosTexels& dataset, std::int64_t frame) {
  return groundTruthFolder(sos, dataset.manifest.sequence ? std::optional<std::int64_t>(frame) : std::nullopt);
}

// --reference auto: truth traced from the built-in scene sos.json names, else the stored ground truth (of every frame
// analyzed), else the quality preset's render. A reference asked for by name that the dataset cannot give fails
// before any GL work.
gles::ReferenceKind chooseReference(const AnalyzeOptions& o, const SosSource& source, const std::vector<std::int64_t>& frames) {
  std::error_code ec;
  std::optional<std::filesystem::path> missing;
  for (const std::int64_t k : frames) {
    const std::filesystem::path folder = storedTruthFolder(o.sos, source.texels, k);
    if (!missing && !std::filesystem::is_directory(folder, ec)) missing = folder;
  }
  if (o.reference == "scene" && !source.scene)
    throw Error(o.sos + ": --reference scene needs a dataset made from a built-in scene (sos.json has no \"scene\")");
  if (o.reference == "stored" && missing)
    throw Error(missing->string() + ": not found (--reference stored scores against it: make-scene --gt-random N or import-blender writes one)");
  if (o.reference == "scene") return gles::ReferenceKind::Scene;
  if (o.reference == "stored") return gles::ReferenceKind::Stored;
  if (o.reference == "quality") return gles::ReferenceKind::Quality;
  return source.scene ? gles::ReferenceKind::Scene : !missing ? gles::ReferenceKind::Stored : gles::ReferenceKind::Quality;
}

// What the losses below are against, said plainly.
void printReference(const gles::ReferenceViews& views, const AnalyzeOptions& o, const std::string& scene, double defaultPsnr, bool sequence) {
  const size_t n = views.eyes.size();
  const unsigned long long seed = o.seed;
  switch (views.kind) {
    case gles::ReferenceKind::Scene:
      std::printf("\n%zu views inside the volume (seed %llu), one eye each, against truth traced from the built-in scene '%s':\n", n, seed,
                  scene.c_str());
      break;
    case gles::ReferenceKind::Stored:
      std::printf("\n%zu of the stored ground-truth views (%s), each at its own pose, %dx%d, against that truth:\n", n,
                  sequence ? "each frame's ground_truth/NNNNN/" : "ground_truth/", views.eyes.front().width, views.eyes.front().height);
      break;
    case gles::ReferenceKind::Quality:
      std::printf("\n%zu views inside the volume (seed %llu), one eye each, against the quality preset's render: the losses are against the "
                  "renderer's best, not against the scene (%s), and the paper default itself scores %.2f dB against that reference:\n",
                  n, seed, o.reference == "quality" ? "--reference quality" : "the dataset has no built-in scene and no ground_truth/",
                  defaultPsnr);
      break;
  }
}

// A sequence's frames: which were analyzed, and each one's loss for the settings that lose most.
void printFrames(const std::vector<std::int64_t>& frames, std::int64_t total, const std::vector<std::vector<gles::MeasuredKnobPoint>>& perFrame) {
  std::printf("frames");
  for (const std::int64_t k : frames) std::printf(" %lld", static_cast<long long>(k));
  std::printf(" of %lld, each against its own reference; a setting's loss below is its worst frame's:\n", static_cast<long long>(total));
  for (size_t f = 0; f < frames.size(); ++f)
    std::printf("  frame %lld: the paper default %.2f dB\n", static_cast<long long>(frames[f]), perFrame[f].front().psnr);
}

nlohmann::json measuredJson(const gles::MeasuredKnobPoint& m, double referencePsnr) {
  return {{"name", m.point.name}, {"knobs", nlohmann::json::parse(knobsJson(m.point.settings))}, {"frame_ms", m.frameMs},
          {"psnr", m.psnr}, {"loss_db", referencePsnr - m.psnr}, {"far_tile_fraction", m.farTileFraction}};
}

// The sweep's points and, after them, each decision's setting the sweep does not already hold.
std::vector<KnobPoint> pointsWithDecisions(std::vector<KnobPoint> points, const std::vector<ContentDecision>& decisions) {
  for (const ContentDecision& d : decisions)
    if (std::none_of(points.begin(), points.end(), [&](const KnobPoint& p) { return p.name == d.measured.name; })) points.push_back(d.measured);
  return points;
}

// What the content lets the renderer skip, each with the measurement that shows it; into `doc` as "decisions".
void reportDecisions(const std::vector<ContentDecision>& decisions, const std::vector<gles::MeasuredKnobPoint>& measured,
                     nlohmann::json& doc) {
  const gles::MeasuredKnobPoint& paper = measured.front();
  std::printf("what the content lets the renderer skip:%s\n", decisions.empty() ? " nothing beyond what the paper default skips (the content "
                                                                                  "needs 6-DoF, and no panorama is mostly far field)" : "");
  doc["decisions"] = nlohmann::json::array();
  for (const ContentDecision& d : decisions) {
    const auto it = std::find_if(measured.begin(), measured.end(), [&](const gles::MeasuredKnobPoint& m) { return m.point.name == d.measured.name; });
    if (it == measured.end()) throw Error("analyze: the decision '" + d.name + "' was not measured");
    if (d.defaultSkips)
      std::printf("  %s: %s: %s; the paper default does (%.1f%% of its tiles). Without the skip: %.1f ms per eye against %.1f (%.2fx), "
                  "%.2f dB against %.2f\n",
                  d.name.c_str(), d.because.c_str(), d.skips.c_str(), 100.0 * paper.farTileFraction, it->frameMs, paper.frameMs,
                  it->frameMs / paper.frameMs, it->psnr, paper.psnr);
    else
      std::printf("  %s: %s: the renderer can skip %s (%s): %.1f ms per eye against %.1f (%.2fx the default's speed), loss %.2f dB\n",
                  d.name.c_str(), d.because.c_str(), d.skips.c_str(), knobsCommandLine(d.measured.settings).c_str(), it->frameMs,
                  paper.frameMs, paper.frameMs / it->frameMs, paper.psnr - it->psnr);
    doc["decisions"].push_back({{"name", d.name}, {"because", d.because}, {"skips", d.skips}, {"default_skips", d.defaultSkips},
                                {"default_far_tile_fraction", paper.farTileFraction}, {"measured", measuredJson(*it, paper.psnr)}});
  }
}

int runAnalyze(const AnalyzeOptions& o) {
  if (!o.json.empty()) requireWritableOutput(o.json);
  const auto [width, height] = parseSize(o.size);
  const Fov fov = parseFovDegrees(o.fov);
  SosSourceRequest request;
  request.folder = o.sos;
  const SosSource source = openSosSource(request);
  const SosTexels& dataset = source.texels;
  const std::vector<std::int64_t> frames = framesToAnalyze(dataset, o.frames);
  const gles::ReferenceKind referenceKind = chooseReference(o, source, frames);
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

  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  const std::vector<ContentDecision> decisions = contentDecisions(need);
  const std::vector<KnobPoint> points = pointsWithDecisions(knobSweep(!o.thorough), decisions);
  // The quality preset's footprint lookup reads the colour mip chain, whether or not a point of the sweep does.
  const gles::ColorLevels levels = referenceKind == gles::ReferenceKind::Quality ? gles::ColorLevels::MipChain : gles::colorLevelsFor(points);
  std::vector<EyeCamera> inside;
  if (referenceKind != gles::ReferenceKind::Stored)
    for (const Pose& pose : randomViewpoints(o.views, o.seed, params, ViewpointRegion::Volume)) inside.push_back(EyeCamera{pose, fov, width, height});
  // Each frame on its own upload, scored against its own reference; the worst frame decides (worstOverFrames).
  gles::ReferenceViews views;
  std::vector<std::vector<gles::MeasuredKnobPoint>> perFrame;
  for (const std::int64_t k : frames) {
    std::optional<SosSource> later;
    if (k != 0) {
      SosSourceRequest frameRequest = request;
      frameRequest.frame = k;
      later = openSosSource(frameRequest);
    }
    const SosSource& frame = later ? *later : source;
    const gles::GpuSosDataset gpu(frame.texels, levels);
    gles::SosRenderer renderer(gpu);
    const std::string label = frames.size() > 1 ? " (frame " + std::to_string(k) + ")" : "";
    {
      ProgressBar bar("reference views" + label);
      if (referenceKind == gles::ReferenceKind::Scene) views = gles::tracedReference(*frame.scene, inside, [&](double f) { bar.update(f); });
      if (referenceKind == gles::ReferenceKind::Stored) views = gles::storedReference(storedTruthFolder(o.sos, dataset, k), o.views);
      if (referenceKind == gles::ReferenceKind::Quality) views = gles::qualityReference(renderer, inside);
    }
    ProgressBar bar("measuring" + label);
    perFrame.push_back(gles::measureKnobPoints(renderer, views.eyes, views.truths, points, [&](double f) { bar.update(f); }));
  }
  const std::vector<gles::MeasuredKnobPoint> measured = perFrame.size() == 1 ? perFrame.front() : gles::worstOverFrames(perFrame);
  const double defaultPsnr = measured.front().psnr;
  printReference(views, o, dataset.manifest.scene, defaultPsnr, dataset.manifest.sequence.has_value());
  if (frames.size() > 1) printFrames(frames, dataset.manifest.sequence->frames, perFrame);
  std::printf("| setting | ms per eye | PSNR dB | loss dB |\n| --- | --- | --- | --- |\n");
  for (const auto& m : measured) std::printf("| %s | %.0f | %.2f | %.2f |\n", m.point.name.c_str(), m.frameMs, m.psnr, defaultPsnr - m.psnr);
  reportDecisions(decisions, measured, doc);
  const gles::MeasuredKnobPoint& best = gles::cheapestWithin(measured, o.maxLoss);
  const char* against = views.kind == gles::ReferenceKind::Quality ? "the quality reference" : "truth";
  std::printf("cheapest within %.2f dB of the paper default: %s, %.0f ms per eye (%.1fx the default's speed), %.2f dB against %s: %s\n",
              o.maxLoss, best.point.name.c_str(), best.frameMs, measured.front().frameMs / best.frameMs, best.psnr, against,
              describeKnobs(best.point.settings).c_str());
  const std::string options = knobsCommandLine(best.point.settings);
  std::printf("to render with it: sosvr render --sos %s%s%s%s\n", o.sos.c_str(), options.empty() ? "" : " ", options.c_str(),
              o.json.empty() ? "" : (" (or --settings " + o.json + ")").c_str());
  doc["views"] = views.eyes.size();
  doc["reference"] = gles::referenceKindName(views.kind);
  if (dataset.manifest.sequence)
    for (size_t f = 0; f < frames.size(); ++f) {
      nlohmann::json frameDoc{{"frame", frames[f]}};
      for (const auto& m : perFrame[f]) frameDoc["points"].push_back(measuredJson(m, perFrame[f].front().psnr));
      doc["frames"].push_back(frameDoc);
    }
  doc["max_loss_db"] = o.maxLoss;
  for (const auto& m : measured) doc["points"].push_back(measuredJson(m, defaultPsnr));
  doc["cheapest"] = measuredJson(best, defaultPsnr);
  doc["renderer"] = caps.renderer;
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
  sub->add_option("--views", o->views, "Views to measure on: inside the viewing volume, or at most this many stored ones")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  sub->add_option("--reference", o->reference,
                  "What to score against: scene (truth traced from sos.json's built-in scene), stored (ground_truth/), quality (the "
                  "quality preset's render), auto (the first of these the dataset has)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "scene", "stored", "quality"}));
  sub->add_option("--seed", o->seed, "Seed of the views")->capture_default_str();
  sub->add_option("--frames", o->frames, "A sequence's frames to analyze, evenly spaced from its first to its last (the worst decides)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  sub->add_flag("--thorough", o->thorough, "Measure the knob combinations too (as bench without --quick)");
  sub->add_option("--json", o->json, "Also write the results as JSON");
  return {sub, [o] { return runAnalyze(*o); }};
}

}  // namespace sosvr::app
