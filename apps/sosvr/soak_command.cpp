// `sosvr soak`: renders many frames along a synthetic head motion and reports what a long headset session would
// show first — resident memory that keeps growing, GL errors, frame-time outliers. Thresholds turn it into a check.
#include <cstdio>
#include <fstream>
#include <memory>

#include <unistd.h>

#include "cli_values.hpp"
#include "command.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/study/head_motion.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/debug.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {

struct SoakOptions {
  int frames = 10000;
  int warmup = 100;
  std::string size = "64x64";
  std::string scene = "room";
  std::string sceneSize = "256x128";
  std::uint64_t seed = 1;
  std::string json;
  double maxRssGrowthKb = -1.0;
  int maxGlErrors = -1;
};

// Resident set size from /proc/self/statm (pages).
double residentKb() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(statm >> size >> resident)) throw Error("/proc/self/statm: cannot read resident memory");
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1024.0;
}

int runSoak(const SoakOptions& o) {
  const auto [width, height] = parseSize(o.size);
  const auto [sceneWidth, sceneHeight] = parseSize(o.sceneSize);
  if (o.warmup >= o.frames) throw Error("--warmup must be smaller than --frames");
  if (!o.json.empty()) requireWritableOutput(o.json);
  const Scene scene = makeBuiltinScene(o.scene);
  const SosDataset dataset = traceSos(scene, SosParams{}, sceneWidth, sceneHeight);
  const platform::HeadlessContext context = platform::HeadlessContext::create();
  gles::requireRendererCapabilities();
  const gles::GpuSosDataset gpu(dataset);
  gles::SosRenderer renderer(gpu);

  // GL errors reach us twice: KHR_debug messages of type ERROR (with the driver's text) and glGetError per frame.
  int debugErrors = 0, polledErrors = 0;
  std::string firstError;
  const bool debug = gles::setDebugCallback([&](const gles::DebugMessage& m) {
    if (m.type != GL_DEBUG_TYPE_ERROR_KHR) return;
    if (firstError.empty()) firstError = std::string(m.text);
    ++debugErrors;
  });
  const auto motion = synthesizeHeadMotion(o.frames / 90.0 + 1.0, o.seed);
  std::vector<double> frameMs;
  double rssAfterWarmup = 0.0, rssPeak = 0.0;
  for (int f = 0; f < o.frames; ++f) {
    double ms = 0.0;
    for (const Pose& eye : eyePoses(motion[static_cast<size_t>(f)].pose, RenderMode::Stereo6Dof))
      ms += renderer.renderEye(EyeCamera{eye, defaultEyeFov(), width, height}, RenderSettings{}).frameMs();
    const std::string errors = gles::takeGlErrors();
    if (!errors.empty()) {
      ++polledErrors;
      if (firstError.empty()) firstError = errors;
    }
    if (f >= o.warmup) frameMs.push_back(ms);
    if (f == o.warmup) rssAfterWarmup = residentKb();
    rssPeak = std::max(rssPeak, residentKb());
  }
  gles::setDebugCallback({});
  const double growthKb = residentKb() - rssAfterWarmup;
  const int glErrors = std::max(debugErrors, polledErrors);
  const double p50 = percentileNearestRank(frameMs, 0.5), p99 = percentileNearestRank(frameMs, 0.99);
  const double worst = *std::max_element(frameMs.begin(), frameMs.end());
  std::printf("%d stereo frames at %dx%d per eye of %s (%dx%d SOS): resident memory %+.0f kB after %d warm-up frames "
              "(peak %.0f MB), %d GL errors%s, frame ms p50 %.2f, p99 %.2f, max %.2f\n",
              o.frames, width, height, o.scene.c_str(), sceneWidth, sceneHeight, growthKb, o.warmup, rssPeak / 1024.0, glErrors,
              debug ? "" : " (glGetError only: no KHR_debug)", p50, p99, worst);
  if (!o.json.empty())
    writeJsonFile(o.json, {{"frames", o.frames}, {"rss_growth_kb", growthKb}, {"gl_errors", glErrors}, {"frame_ms_p50", p50},
                           {"frame_ms_p99", p99}, {"frame_ms_max", worst}});
  if (o.maxGlErrors >= 0 && glErrors > o.maxGlErrors)
    throw Error(std::to_string(glErrors) + " GL errors, over the " + std::to_string(o.maxGlErrors) + " allowed; the first: " + firstError);
  if (o.maxRssGrowthKb >= 0.0 && growthKb > o.maxRssGrowthKb)
    throw Error("resident memory grew " + std::to_string(static_cast<long>(growthKb)) + " kB after warm-up, over the " +
                std::to_string(static_cast<long>(o.maxRssGrowthKb)) + " kB allowed");
  return 0;
}

}  // namespace

Command addSoakCommand(CLI::App& parent) {
  auto o = std::make_shared<SoakOptions>();
  CLI::App* sub = parent.add_subcommand("soak", "Render many frames along a synthetic head motion: memory growth, GL errors, frame-time percentiles");
  sub->add_option("--frames", o->frames, "Stereo frames")->capture_default_str()->check(CLI::Range(2, 10000000));
  sub->add_option("--warmup", o->warmup, "Frames before memory and times are measured")->capture_default_str()->check(CLI::Range(1, 1000000));
  sub->add_option("--size", o->size, "Eye image size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--scene", o->scene, "Built-in scene")->capture_default_str();
  sub->add_option("--scene-size", o->sceneSize, "SOS panorama size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--seed", o->seed, "Head-motion seed")->capture_default_str();
  sub->add_option("--json", o->json, "Write {frames, rss_growth_kb, gl_errors, frame_ms_p50, frame_ms_p99, frame_ms_max}");
  sub->add_option("--max-rss-growth-kb", o->maxRssGrowthKb, "Fail (exit 1) when resident memory grows more after warm-up");
  sub->add_option("--max-gl-errors", o->maxGlErrors, "Fail (exit 1) on more GL errors than this");
  return {sub, [o] { return runSoak(*o); }};
}

}  // namespace sosvr::app
