#include "sosvr/gles/self_test.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/viewpoints.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/conformance_bounds.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/point_checks.hpp"
#include "sosvr/gles/point_raster.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {

namespace {

namespace bounds = conformance;

std::string format(const char* pattern, auto... values) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

EyeCamera conformanceEye(const Pose& pose) {
  return EyeCamera{pose, Fov::symmetricDegrees(bounds::kEyeFovDegrees, bounds::kEyeFovDegrees), bounds::kEyeSize, bounds::kEyeSize};
}

// The knob classes held to the CPU reference: each selects other passes or programs (binning, edge splats and the
// closing's radius, packed targets, 16-bit targets, the nearest-only merge with one hypothesis, the background fill).
std::vector<std::pair<const char*, RenderSettings>> referenceKnobs() {
  std::vector<std::pair<const char*, RenderSettings>> knobs;
  RenderSettings s;
  knobs.emplace_back("default", s);
  s.binning = Binning::Integer;
  knobs.emplace_back("integer binning", s);
  s = {};
  s.depthDownsample = 2;
  s.closingRadius = 3;
  s.edgeDensity = EdgeDensity::Full;
  knobs.emplace_back("depth/2, closing 3, full edges", s);
  s = {};
  s.splatTargets = SplatTargets::Packed;
  knobs.emplace_back("packed splat targets", s);
  s = {};
  s.targetPrecision = TargetPrecision::Half;
  knobs.emplace_back("half targets", s);
  s = {};
  s.filter = LookupFilter::Nearest;
  s.hypotheses = 1;
  knobs.emplace_back("nearest, 1 hypothesis", s);
  s = {};
  s.holeFillFrom = HoleFillFrom::Background;
  knobs.emplace_back("holes filled from the background", s);
  return knobs;
}

class Run {
 public:
  explicit Run(const std::function<void(const SelfTestCheck&)>& onCheck) : onCheck_(onCheck) {}

  void add(SelfTestCheck check) {
    const std::string errors = takeGlErrors();
    if (!errors.empty()) {
      check.pass = false;
      check.figure += " (GL errors: " + errors + ")";
    }
    if (onCheck_) onCheck_(check);
    report.checks.push_back(std::move(check));
  }

  // Runs `body`, which adds its own checks; one that throws fails as `group`/`name` with the error.
  template <typename Body>
  void guarded(const std::string& group, const std::string& name, const std::string& bound, Body&& body) {
    try {
      body();
    } catch (const std::exception& e) {
      add({group, name, false, std::string("error: ") + e.what(), bound});
    }
  }

  SelfTestReport report;

 private:
  const std::function<void(const SelfTestCheck&)>& onCheck_;
};

void checkCapabilities(Run& run) {
  const CapabilityReport capabilities = probeCapabilities();
  run.report.renderer = capabilities.renderer;
  run.report.version = capabilities.version;
  for (const auto& c : capabilities.checks)
    if (c.required) run.add({"capability", c.name, c.ok, c.value, "required"});
}

void checkBehaviours(Run& run) {
  run.guarded("behaviour", "point ids", "0 wrong", [&] {
    // A count past softpipe's 4096-vertex restart and no multiple of an instance, from a non-zero first.
    const std::uint64_t wrong = checkPointIds(1000, 9000);
    run.add({"behaviour", "point ids of instanced and indexed draws (9000 from 1000)", wrong == 0,
             format("%llu wrong", static_cast<unsigned long long>(wrong)), "0 wrong"});
  });
  run.guarded("behaviour", "point raster offset", "within 1/2 px", [&] {
    const glm::vec2 offset = measurePointRasterOffset();
    const bool small = std::abs(offset.x) < 0.5f && std::abs(offset.y) < 0.5f;
    run.add({"behaviour", "point raster offset (the splat moves its points by it)", small,
             format("%+.4f, %+.4f px", offset.x, offset.y), "within 1/2 px (0 on a conformant driver)"});
    const int misplaced = countMisplacedPoints(offset, 200);
    run.add({"behaviour", "points of sizes 1-5 cover the pixels OpenGL ES 3.0.6 3.4.1 gives", misplaced == 0,
             format("%d of 1000 misplaced", misplaced), "0 misplaced"});
  });
}

void checkScene(Run& run, const std::string& name) {
  const Scene scene = makeBuiltinScene(name);
  const SosDataset dataset = traceSos(scene, SosParams{}, bounds::kPanoramaWidth, bounds::kPanoramaWidth / 2, TraceOptions{});
  const GpuSosDataset gpu(dataset, CpuReference::Keep);
  SosRenderer renderer(gpu);
  const Pose turned{{0.08, -0.04, 0.05}, glm::angleAxis(0.7, glm::dvec3(0, 1, 0)) * glm::angleAxis(0.2, glm::dvec3(1, 0, 0))};
  const EyeCamera eye = conformanceEye(turned);
  const std::string referenceBound = format("> %.0f dB, > %.0f%% of distances within %.1f%%, holes within %.1f points",
                                            bounds::kGlVersusReferenceDb, 100.0 * bounds::kDistanceAgreement,
                                            100.0 * bounds::kDistanceRelativeTolerance, 100.0 * bounds::kHoleFractionTolerance);
  for (const auto& knob : referenceKnobs()) {  // not a structured binding: clang 14 cannot capture one in a lambda
    const RenderSettings& settings = knob.second;
    const std::string what = name + ", " + knob.first;
    run.guarded("reference", what, referenceBound, [&] {
      const EyeStats stats = renderer.renderEye(eye, settings);
      const ColorImage color = renderer.readColor();
      const DepthImage distance = renderer.readDistance();
      const RenderedEye cpu = renderReference(gpu.quantizedReference(), eye, settings);
      const double db = psnr(color, cpu.color);
      const double agree = bounds::distanceAgreement(distance, cpu.distance);
      const double holes = stats.holeFraction - cpu.holeFraction;
      const bool pass = db > bounds::kGlVersusReferenceDb && agree > bounds::kDistanceAgreement &&
                        std::abs(holes) <= bounds::kHoleFractionTolerance;
      run.add({"reference", what, pass,
               format("%.2f dB, %.2f%% of distances agree, holes %.3f%% (reference %.3f%%)", db, 100.0 * agree,
                      100.0 * stats.holeFraction, 100.0 * cpu.holeFraction),
               referenceBound});
    });
  }
  const double minPsnr = bounds::minMeanTruthPsnr().at(name), maxHoles = bounds::maxMeanTruthHoles(name);
  const std::string truthBound = format("mean > %.1f dB, holes < %.2f%%", minPsnr, 100.0 * maxHoles);
  run.guarded("truth", name, truthBound, [&] {
    const auto poses = randomViewpoints(bounds::kTruthViews, bounds::kTruthSeed, SosParams{}, ViewpointRegion::Volume);
    double meanPsnr = 0.0, meanHoles = 0.0;
    for (const Pose& p : poses) {
      const EyeCamera view = conformanceEye(p);
      const EyeStats stats = renderer.renderEye(view, RenderSettings{});
      const EyeView truth = traceEyeView(scene, view, TraceOptions{});
      meanPsnr += psnr(renderer.readColor(), truth.color) / static_cast<double>(poses.size());
      meanHoles += stats.holeFraction / static_cast<double>(poses.size());
    }
    run.add({"truth", format("%s, %d views in the viewing volume", name.c_str(), bounds::kTruthViews),
             meanPsnr > minPsnr && meanHoles < maxHoles, format("mean %.2f dB, holes %.3f%%", meanPsnr, 100.0 * meanHoles),
             truthBound});
  });
}

}  // namespace

int SelfTestReport::failed() const {
  int n = 0;
  for (const auto& c : checks) n += !c.pass;
  return n;
}

SelfTestReport runSelfTest(const std::function<void(const SelfTestCheck&)>& onCheck, const std::vector<std::string>& scenes) {
  const auto start = std::chrono::steady_clock::now();
  Run run(onCheck);
  takeGlErrors();
  checkCapabilities(run);
  checkBehaviours(run);
  for (const auto& info : builtinScenes()) {
    const std::string name(info.name);
    if (!scenes.empty() && std::find(scenes.begin(), scenes.end(), name) == scenes.end()) continue;
    run.guarded("reference", name, "renders", [&] { checkScene(run, name); });
  }
  run.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return std::move(run.report);
}

}  // namespace sosvr::gles
