// `sosvr eval`: quality against ground truth over many random viewpoints, per scene and overall, (with --panel) on a
// headset's panel as the wearer sees it, and (with --lean) how quality falls off as the eye leaves the viewing cylinder.
#include <chrono>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "dataset_warnings.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "lens_layout.hpp"
#include "render_knobs.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/plot.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/metrics/view_quality.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ground_truth.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/viewpoints.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/stereo_output.hpp"
#include "sosvr/gles/view_evaluation.hpp"
#include "sosvr/hmd/optics/panel_truth.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {

struct EvalOptions {
  std::string sos;
  std::string scene;
  bool all = false;
  int viewpoints = 24;
  std::uint64_t seed = 1;
  std::string region = "volume";
  std::string json;
  std::string size = "256x256";
  std::string fov = "-45,45,45,-45";
  std::string sosSize = "1024x512";
  int gtSamples = 2;
  std::string lean;
  std::string leanJson;
  double minPsnr = 0.0;
  double maxDistanceError = 0.0;
  std::string panel;  ///< a viewer profile: also score both eyes predistorted, on its panel
  RenderKnobs knobs;
};

nlohmann::json toJson(const QualitySummary& s) {
  return {{"psnr_mean", s.psnrMean}, {"psnr_median", s.psnrMedian}, {"psnr_p5", s.psnrP5}, {"ssim_mean", s.ssimMean},
          {"hole_fraction_mean", s.holeFractionMean}, {"hole_fraction_max", s.holeFractionMax},
          {"distance_error_median", s.distanceErrorMedian}, {"distance_error_p90", s.distanceErrorP90},
          {"far_field_mismatch_mean", s.farFieldMismatchMean}, {"ivpsnr_mean", s.ivpsnrMean}, {"edge_psnr_mean", s.edgePsnrMean},
          {"interior_psnr_mean", s.interiorPsnrMean}, {"viewpoints", s.viewpoints}};
}

void printHeader() {
  std::printf("| view      | views  | PSNR dB  | median   | p5       | IV-PSNR  | edge dB  | SSIM   | holes     | max holes | dist err  | p90 err   | far-field |\n");
  std::printf("| --------- | ------ | -------- | -------- | -------- | -------- | -------- | ------ | --------- | --------- | --------- | --------- | --------- |\n");
}

void printRow(const std::string& name, const QualitySummary& s) {
  std::printf("| %-9s | %6d | %8.2f | %8.2f | %8.2f | %8.2f | %8.2f | %6.4f | %8.4f%% | %8.4f%% | %8.4f%% | %8.4f%% | %8.4f%% |\n", name.c_str(),
              s.viewpoints, s.psnrMean, s.psnrMedian, s.psnrP5, s.ivpsnrMean, s.edgePsnrMean, s.ssimMean, 100 * s.holeFractionMean, 100 * s.holeFractionMax,
              100 * s.distanceErrorMedian, 100 * s.distanceErrorP90, 100 * s.farFieldMismatchMean);
}

// --min-psnr and --max-distance-error: exit 1 naming the bound that failed (a regression check for CI or content).
int checkBounds(const EvalOptions& o, const QualitySummary& overall) {
  int code = 0;
  if (o.minPsnr > 0.0 && !(overall.psnrMean >= o.minPsnr)) {
    std::fprintf(stderr, "sosvr eval: mean PSNR %.2f dB is below --min-psnr %.2f dB\n", overall.psnrMean, o.minPsnr);
    code = 1;
  }
  if (o.maxDistanceError > 0.0 && !(overall.distanceErrorMedian <= o.maxDistanceError)) {
    std::fprintf(stderr, "sosvr eval: median distance error %.4f%% exceeds --max-distance-error %.4f%%\n",
                 100 * overall.distanceErrorMedian, 100 * o.maxDistanceError);
    code = 1;
  }
  return code;
}

// Scores a dataset frame's stored views into `views`, with a JSON entry per view (and a table row, `printViews`).
void scoreStoredViews(const SosDataset& dataset, const std::filesystem::path& folder, const GroundTruthIndex& index,
                      const RenderSettings& settings, bool printViews, std::vector<ViewQuality>& views, nlohmann::json& viewDoc) {
  const gles::GpuSosDataset gpu(dataset, gles::colorLevelsFor(settings));
  gles::SosRenderer renderer(gpu, settings);
  for (const auto& view : index.views) {
    const EyeView truth = readGroundTruthView(folder, view.name, index.camera);
    const EyeCamera eye{view.pose, index.camera.fov, index.camera.width, index.camera.height};
    views.push_back(gles::evaluateView(renderer, truth, eye, settings));
    const QualitySummary one = summarize({views.back()});
    if (printViews) printRow(view.name.substr(0, 9), one);
    viewDoc[view.name] = toJson(one);
  }
}

// --sos DIR: the dataset's stored ground truth (make-scene --gt-*, import-blender), each view at its own eye pose; a
// sequence frame by frame, each frame against its own ground_truth/NNNNN/.
int runEvalStored(const EvalOptions& o) {
  const RenderSettings settings = o.knobs.settings();
  const SosDataset first = readSosDatasetWarning(o.sos);
  const std::optional<SequenceInfo> sequence = first.manifest.sequence;
  const std::int64_t frames = sequence ? sequence->frames : 1;
  const auto folderOf = [&](std::int64_t k) { return groundTruthFolder(o.sos, sequence ? std::optional(k) : std::nullopt); };
  // Every frame's ground truth is found before the first view is rendered.
  std::vector<GroundTruthIndex> indices;
  for (std::int64_t k = 0; k < frames; ++k) {
    std::error_code ec;
    if (std::filesystem::is_directory(folderOf(k), ec)) {
      indices.push_back(readGroundTruthIndex(folderOf(k)));
      continue;
    }
    if (!sequence) throw Error(o.sos + ": no ground_truth/ folder (make-scene --gt-random N or import-blender with views writes one)");
    const std::string name = folderOf(k).filename().string();
    throw Error(o.sos + ": no ground_truth/" + name + "/ folder for frame " + std::to_string(k) +
                " (make-scene --frames N --gt-random V writes one per frame)");
  }
  const platform::HeadlessContext context = platform::HeadlessContext::create();
  gles::requireRendererCapabilities();
  const auto start = std::chrono::steady_clock::now();
  std::vector<ViewQuality> views;
  nlohmann::json doc;
  printHeader();
  for (std::int64_t k = 0; k < frames; ++k) {
    if (!sequence) {
      scoreStoredViews(first, folderOf(k), indices[k], settings, true, views, doc["views"]);
      continue;
    }
    std::optional<SosDataset> later;  // frame 0 is `first`, read already
    if (k > 0) later = readSosDataset(o.sos, nullptr, k);
    const SosDataset& frame = later ? *later : first;
    requireSequenceSizes(frame, first.sizes(), o.sos);
    std::vector<ViewQuality> frameViews;
    nlohmann::json viewDoc;
    scoreStoredViews(frame, folderOf(k), indices[k], settings, false, frameViews, viewDoc);
    const QualitySummary summary = summarize(frameViews);
    printRow("frame " + std::to_string(k), summary);  // a sequence's table: a row per frame
    doc["frames"].push_back(toJson(summary));
    doc["frames"].back()["frame"] = k;
    doc["frames"].back()["views"] = viewDoc;
    views.insert(views.end(), frameViews.begin(), frameViews.end());
  }
  const QualitySummary overall = summarize(views);
  printRow("overall", overall);
  doc["overall"] = toJson(overall);
  doc["overall"]["frames"] = frames;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d stored views of %s%s, eye %dx%d, SOS %dx%d, %s, in %.1f s\n", overall.viewpoints, o.sos.c_str(),
              sequence ? (" (" + std::to_string(frames) + " frames)").c_str() : "", indices[0].camera.width, indices[0].camera.height,
              first.colorWidth(), first.colorHeight(), o.knobs.describe().c_str(), seconds);
  if (!o.json.empty()) writeJsonFile(o.json, doc);
  return checkBounds(o, overall);
}

// --panel: both eyes of a head at each viewpoint, rendered into eye buffers of --size through the profile's lenses and
// predistorted, against the truth traced through them, over the panel pixels they show.
class PanelScores {
 public:
  PanelScores(const Lenses& lenses, int eyeWidth, int eyeHeight, int gtSamples)
      : lenses_(lenses), output_(lenses.layout(eyeWidth, eyeHeight, true)), gtSamples_(gtSamples) {
    output_.useOffscreenScreen(lenses.viewer().screen_width_px, lenses.viewer().screen_height_px);
  }
  ViewQuality score(gles::SosRenderer& renderer, const Scene& scene, const Pose& head, const RenderSettings& settings) {
    output_.render(renderer, head, RenderMode::Stereo6Dof, settings);
    const std::vector<Pose> eyes = output_.eyePoses(head, RenderMode::Stereo6Dof);
    TraceOptions trace;
    trace.samplesPerAxis = gtSamples_;
    const hmd::PanelTruth truth = hmd::tracePanelTruth(scene, lenses_.viewer(), {eyes[0], eyes[1]}, trace);
    return shownQuality(output_.readOffscreenScreen(), EyeView{truth.color, truth.distance}, truth.shown);
  }

 private:
  const Lenses& lenses_;
  gles::StereoOutput output_;
  int gtSamples_;
};

nlohmann::json panelJson(const std::vector<ViewQuality>& views) {
  const QualitySummary s = summarize(views);
  return {{"panel_psnr_mean", s.psnrMean}, {"panel_ivpsnr_mean", s.ivpsnrMean}, {"panel_edge_psnr_mean", s.edgePsnrMean}};
}

// Quality against the eye's horizontal distance from the SOS centre, from the centre to twice the rig radius.
void lean(const EvalOptions& o, const std::vector<std::string>& scenes, const RenderSettings& settings, const EyeCamera& base,
          const SosParams& params, const std::vector<SosDataset>& datasets) {
  constexpr int kSteps = 9, kPerStep = 6;
  // The same view directions and lean azimuths at every distance (common random numbers), so the curve shows the
  // distance, not which views happened to be drawn.
  std::vector<double> distances, psnr(kSteps, 0.0), holes(kSteps, 0.0);
  for (int step = 0; step < kSteps; ++step) distances.push_back(2.0 * params.radius * step / (kSteps - 1));
  ProgressBar bar("lean");
  int n = 0;
  for (size_t si = 0; si < scenes.size(); ++si) {
    const Scene scene = makeBuiltinScene(scenes[si]);
    const gles::GpuSosDataset gpu(datasets[si], gles::colorLevelsFor(settings));
    gles::SosRenderer renderer(gpu, settings);
    const auto views = randomViewpoints(kPerStep, o.seed + si, params, ViewpointRegion::Volume);
    for (const Pose& v : views) {
      const double a = std::atan2(v.position.x, -v.position.z);
      for (int step = 0; step < kSteps; ++step) {
        EyeCamera eye = base;
        eye.pose = {glm::dvec3(distances[step] * std::sin(a), 0.0, -distances[step] * std::cos(a)), v.orientation};
        const ViewQuality q = gles::evaluateView(renderer, scene, eye, settings, o.gtSamples);
        psnr[step] += std::min(q.psnr, 100.0);
        holes[step] += 100.0 * q.holeFraction;
      }
      ++n;
      bar.update(static_cast<double>(n) / (kPerStep * scenes.size()));
    }
  }
  for (int step = 0; step < kSteps; ++step) psnr[step] /= n, holes[step] /= n;
  Figure fig;
  const std::vector<double> edge = {params.radius, params.radius};
  fig.panels.push_back({"Quality as the eye leans out", "horizontal distance from the SOS centre (m)", "mean PSNR (dB)",
                        {{"PSNR", distances, psnr, "#1f77b4", true, true},
                         {"cylinder radius", edge, {*std::min_element(psnr.begin(), psnr.end()), *std::max_element(psnr.begin(), psnr.end())}, "#999999", true, false}},
                        {}, "#ff7f0e", false});
  fig.panels.push_back({"Holes as the eye leans out", "horizontal distance from the SOS centre (m)", "mean hole fraction (%)",
                        {{"holes", distances, holes, "#d62728", true, true},
                         {"cylinder radius", edge, {0.0, *std::max_element(holes.begin(), holes.end())}, "#999999", true, false}},
                        {}, "#ff7f0e", false});
  writeFigure(o.lean, fig);
  if (!o.leanJson.empty())
    writeJsonFile(o.leanJson, {{"radius_m", params.radius}, {"distances_m", distances}, {"psnr_mean", psnr}, {"hole_percent_mean", holes}, {"scenes", scenes}});
  std::printf("\nlean: ");
  for (size_t i = 0; i < distances.size(); ++i) std::printf("%.3f m %.2f dB %.3f%%%s", distances[i], psnr[i], holes[i], i + 1 < distances.size() ? "; " : "\n");
  std::printf("wrote %s\n", o.lean.c_str());
}

int runEval(const EvalOptions& o) {
  // Outputs are checked before any work.
  if (!o.json.empty()) requireWritableOutput(o.json);
  if (!o.lean.empty()) {
    requirePlotFormat(o.lean);
    requireWritableOutput(o.lean);
  }
  if (!o.leanJson.empty()) requireWritableOutput(o.leanJson);
  if (!o.sos.empty() && !o.panel.empty())
    throw Error("--panel scores against the scene traced through the lenses: give --scene NAME or --all, not --sos");
  if (!o.sos.empty()) return runEvalStored(o);
  if (o.all == !o.scene.empty()) throw Error("give --scene NAME, --all or --sos DIR");
  const RenderSettings settings = o.knobs.settings();
  const ViewpointRegion region = parseViewpointRegion(o.region);
  const auto [width, height] = parseSize(o.size);
  const auto [sw, sh] = parseSize(o.sosSize);
  const Fov fov = parseFovDegrees(o.fov);
  std::vector<std::string> scenes;
  if (o.all) for (const auto& s : builtinScenes()) scenes.emplace_back(s.name);
  else scenes.push_back(o.scene);
  for (const auto& s : scenes) makeBuiltinScene(s);  // unknown names fail before any work
  std::optional<Lenses> lenses;
  if (!o.panel.empty()) lenses.emplace(hmd::readViewerProfile(o.panel), hmd::kDefaultDistortionGrid);
  // --all splits the viewpoints over the scenes (the paper: 1200 viewpoints over 6 scenes).
  const int perScene = o.all ? std::max(1, o.viewpoints / static_cast<int>(scenes.size())) : o.viewpoints;

  const platform::HeadlessContext context = platform::HeadlessContext::create();
  gles::requireRendererCapabilities();
  const SosParams params;
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json doc;
  std::vector<ViewQuality> everything, everyPanel;
  std::vector<std::pair<std::string, QualitySummary>> rows;
  std::vector<SosDataset> datasets;
  {
    ProgressBar bar("eval");
    for (size_t si = 0; si < scenes.size(); ++si) {
      const Scene scene = makeBuiltinScene(scenes[si]);
      TraceOptions trace;
      trace.samplesPerAxis = o.gtSamples;
      datasets.push_back(traceSos(scene, params, sw, sh, trace));
      const gles::GpuSosDataset gpu(datasets.back(), gles::colorLevelsFor(settings));
      gles::SosRenderer renderer(gpu, settings);
      std::vector<ViewQuality> views, panelViews;
      std::optional<PanelScores> panel;
      if (lenses) panel.emplace(*lenses, width, height, o.gtSamples);
      const auto poses = randomViewpoints(perScene, o.seed + si, params, region);
      for (size_t k = 0; k < poses.size(); ++k) {
        views.push_back(gles::evaluateView(renderer, scene, EyeCamera{poses[k], fov, width, height}, settings, o.gtSamples));
        if (panel) panelViews.push_back(panel->score(renderer, scene, poses[k], settings));
        bar.update((si + (k + 1.0) / poses.size()) / scenes.size());
      }
      everything.insert(everything.end(), views.begin(), views.end());
      everyPanel.insert(everyPanel.end(), panelViews.begin(), panelViews.end());
      rows.emplace_back(scenes[si], summarize(views));
      doc["scenes"][scenes[si]] = toJson(rows.back().second);
      if (panel) doc["scenes"][scenes[si]].update(panelJson(panelViews));
    }
  }
  const QualitySummary overall = summarize(everything);
  doc["overall"] = toJson(overall);
  if (lenses) doc["overall"].update(panelJson(everyPanel));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printHeader();
  for (const auto& [name, s] : rows) printRow(name, s);
  printRow("overall", overall);
  std::printf("%d viewpoints (%s region, seed %llu), eye %dx%d, SOS %dx%d, %s, in %.0f s\n", overall.viewpoints, o.region.c_str(),
              static_cast<unsigned long long>(o.seed), width, height, sw, sh, o.knobs.describe().c_str(), seconds);
  if (lenses) {
    const QualitySummary p = summarize(everyPanel);
    std::printf("on the panel of %s (both eyes at each viewpoint, %dx%d eye buffers through its lenses, over the pixels they show): "
                "mean PSNR %.2f dB, IV-PSNR %.2f dB, edge PSNR %.2f dB\n",
                lenses->viewer().name.c_str(), width, height, p.psnrMean, p.ivpsnrMean, p.edgePsnrMean);
  }
  if (!o.json.empty()) writeJsonFile(o.json, doc);
  if (!o.lean.empty()) lean(o, scenes, settings, EyeCamera{Pose{}, fov, width, height}, params, datasets);
  return checkBounds(o, overall);
}

}  // namespace

Command addEvalCommand(CLI::App& parent) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* sub = parent.add_subcommand("eval", "Quality against ground truth over random viewpoints (PSNR, SSIM, holes)");
  auto* sos = sub->add_option("--sos", o->sos, "A dataset with stored ground truth (ground_truth/; per frame for a sequence): its views, poses, size and FOV")
                  ->check(CLI::ExistingDirectory);
  auto* scene = sub->add_option("--scene", o->scene, "One built-in scene")->excludes(sos);
  sub->add_flag("--all", o->all, "Every built-in scene (viewpoints split equally)")->excludes(scene)->excludes(sos);
  sub->add_option("--viewpoints", o->viewpoints, "Number of random viewpoints")->capture_default_str()->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", o->seed, "Seed of the viewpoints")->capture_default_str();
  sub->add_option("--region", o->region, "volume: uniform in the viewing cylinder; head90: the paper's seated head motion")
      ->capture_default_str()->check(CLI::IsMember({"volume", "head90"}));
  sub->add_option("--json", o->json, "Also write the summary as JSON");
  sub->add_option("--size", o->size, "Eye size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--fov", o->fov, "Field of view L,R,U,D (degrees); 90 degrees square by default, unlike the other commands' headset eye: at eval's default sizes eye and panorama then sample the sphere equally densely")->capture_default_str()->check(validatorFrom(parseFovDegrees, "L,R,U,D"));
  sub->add_option("--sos-size", o->sosSize, "Panorama size WxH traced per scene")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--gt-samples", o->gtSamples, "Ground truth and SOS: NxN samples per pixel")->capture_default_str()->check(CLI::Range(1, 8));
  sub->add_option("--lean", o->lean, "Also plot quality against the eye's distance from the centre (.svg or .png)")->excludes(sos);
  sub->add_option("--lean-json", o->leanJson, "With --lean: the plotted numbers as JSON");
  sub->add_option("--min-psnr", o->minPsnr, "Exit 1 when the mean PSNR is below this (dB)")->check(CLI::Range(0.0, 100.0));
  sub->add_option("--max-distance-error", o->maxDistanceError, "Exit 1 when the median relative distance error exceeds this (0.01 = 1%)")
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--panel", o->panel, "Viewer profile JSON (profiles/): also score what the wearer sees, both eyes predistorted onto its panel against the truth traced through its lenses")
      ->check(CLI::ExistingFile);
  addRenderKnobs(*sub, o->knobs);
  return {sub, [o] { return runEval(*o); }};
}

}  // namespace sosvr::app
