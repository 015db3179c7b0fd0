// `sosvr render`: one pose or a trajectory through the GLES renderer → images, per-frame stage timings, hole
// fraction, and (with --gt) PSNR/SSIM against the analytic scene's ground truth.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli_values.hpp"
#include "dataset_warnings.hpp"
#include "command.hpp"
#include "head_source.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/metrics/view_quality.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/hidden_area_pass.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_output.hpp"
#include "sosvr/gles/view_evaluation.hpp"
#include "sosvr/hmd/drivers/driver.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"
#include "sosvr/hmd/optics/panel_truth.hpp"
#include "sosvr/platform/headless_context.hpp"
#include "lens_layout.hpp"
#include "render_knobs.hpp"

namespace sosvr::app {

namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::string sos;
  std::string scene;
  std::string sceneSize = "2048x1024";
  std::string pose;
  std::string trajectory;
  int synthetic = 0;
  std::string mode = "6";
  double ipd = kDefaultIpd;
  std::string eye = "both";
  std::string size = "1344x1600";
  std::string fov = kDefaultEyeFovDegrees;
  std::string out;
  bool depth = false;
  bool holes = false;
  bool gt = false;
  bool visibilityMask = true;
  std::int64_t frame = 0;
  bool errorMap = false;
  int gtSamples = 2;
  std::string hmd;
  std::string hmdDriver;
  double hmdSeconds = 0.0;
  double hmdRate = 90.0;
  std::string distort;
  int distortGrid = hmd::kDefaultDistortionGrid;
  RenderKnobs knobs;
  bool fovGiven = false, sizeGiven = false;  // else a trajectory row's own camera (sosvr view's shots) is used
};

struct Frame {
  std::string name;
  Pose head;
  bool stale = false;
  std::optional<TrajectoryCamera> camera = std::nullopt;  // the row's FOV and size, where its trajectory has them
};

std::string frameName(size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu", k);
  return name;
}

// Frames from a headset or tracker: a replay is sampled at --hmd-rate over the capture (or --hmd-seconds of it),
// deterministically; a live device is sampled as the frames are rendered (see runRender).
std::vector<Frame> framesFromHmd(const RenderOptions& o, HeadSource& source) {
  const bool replay = !source.live();
  const double seconds = replay ? (o.hmdSeconds > 0 ? std::min(o.hmdSeconds, source.replaySeconds) : source.replaySeconds)
                                : (o.hmdSeconds > 0 ? o.hmdSeconds : 5.0);
  const size_t count = static_cast<size_t>(std::floor(seconds * o.hmdRate)) + 1;
  std::vector<Frame> frames;
  for (size_t k = 0; k < count; ++k) {
    Frame frame{frameName(k), {}, false};
    if (replay) {
      const PoseEstimate e = source.poses->estimate(static_cast<double>(k) / o.hmdRate);
      frame.head = e.pose, frame.stale = e.stale;
    }
    frames.push_back(frame);
  }
  return frames;
}

std::vector<Frame> framesFrom(const RenderOptions& o) {
  std::vector<Frame> frames;
  auto addSamples = [&](const std::vector<TrajectorySample>& samples) {
    for (size_t k = 0; k < samples.size(); ++k) frames.push_back({frameName(k), samples[k].pose, false, samples[k].camera});
  };
  if (!o.trajectory.empty()) addSamples(parseTrajectoryCsv(readFileBytes(o.trajectory), o.trajectory));
  else if (o.synthetic > 0) addSamples(syntheticTrajectory(o.synthetic));
  else frames.push_back({"", o.pose.empty() ? Pose{} : parsePose(o.pose.c_str())});
  if (frames.empty()) throw Error(o.trajectory + ": trajectory has no poses");
  return frames;
}

fs::path withSuffix(const fs::path& path, const std::string& suffix, const std::string& extension) {
  return path.parent_path() / (path.stem().string() + suffix + extension);
}

// Where the images go: one image (per eye) at --out, checked before any work, or a folder of frames staged now
// (its parent created or refused) and replaced only when complete.
class OutputFiles {
 public:
  OutputFiles(const RenderOptions& o, bool series, bool bothEyes) : o_(o), series_(series), bothEyes_(bothEyes) {
    if (o.out.empty()) return;
    if (series) {
      staging_.emplace(o.out);
      return;
    }
    requireWritableOutput(o.out);
    if (!fs::path(o.out).extension().empty()) requireImageFormat(o.out);
  }
  bool any() const { return !o_.out.empty(); }

  /// Eye `side`'s colour, and its distance, hole mask and error map where asked.
  void writeEye(const Frame& frame, int side, const ColorImage& color, const gles::SosRenderer& renderer, const ColorImage* error) const {
    const std::string suffix = bothEyes_ || series_ ? std::string("_") + (side == 0 ? "left" : "right") : std::string();
    const fs::path base = this->base(frame);
    const std::string extension = series_ || base.extension().empty() ? ".png" : base.extension().string();
    writeFileAtomically(withSuffix(base, suffix, extension), [&](const fs::path& p) { writeColorImage(p, color); });
    std::optional<DepthImage> distance;
    if (o_.depth || o_.holes) distance = renderer.readDistance();
    if (o_.depth) writeFileAtomically(withSuffix(base, suffix + "_depth", ".exr"), [&](const fs::path& p) { writeFloatImage(p, *distance); });
    if (error) writeFileAtomically(withSuffix(base, suffix + "_error", ".png"), [&](const fs::path& p) { writeColorImage(p, *error); });
    if (o_.holes) {
      const auto mask = renderer.readHoles();
      ColorImage image(distance->width, distance->height);
      for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i]) image.rgb[i * 3] = image.rgb[i * 3 + 1] = image.rgb[i * 3 + 2] = 1.0f;
      writeFileAtomically(withSuffix(base, suffix + "_holes", ".png"), [&](const fs::path& p) { writeColorImage(p, image); });
    }
  }
  /// The predistorted headset screen of a frame.
  void writeScreen(const Frame& frame, const ColorImage& image) const {
    const fs::path base = this->base(frame);
    const fs::path path = series_ || base.extension().empty() ? withSuffix(base, "", ".png") : base;
    writeFileAtomically(path, [&](const fs::path& p) { writeColorImage(p, image); });
  }
  void commit() {
    if (staging_) staging_->commit();
  }

 private:
  fs::path base(const Frame& frame) const { return series_ ? staging_->path() / frame.name : fs::path(o_.out); }

  const RenderOptions& o_;
  bool series_, bothEyes_;
  std::optional<StagingDirectory> staging_;
};

// Each eye's line (stage times, holes and, with --gt, its scores against the traced truth), its images, and the
// run's summary.
class EyeReport {
 public:
  EyeReport(const RenderOptions& o, const std::optional<Scene>& scene, gles::SosRenderer& renderer, const OutputFiles& files,
            bool screen)
      : o_(o), scene_(scene), renderer_(renderer), files_(files), screen_(screen) {}

  void eye(const Frame& frame, bool stale, int side, const EyeCamera& eye, const gles::EyeStats& stats) {
    holeFractions_.push_back(stats.holeFraction);
    std::printf("%s%s%s:", frame.name.c_str(), frame.name.empty() ? "" : " ", side == 0 ? "left" : "right");
    if (!stats.stagesAttributed) {
      std::printf(" (stages not separated: the driver's timer was inconsistent, as on a first frame)");
    } else {
      for (const gles::Stage stage : gles::kStages) std::printf(" %s %.1f", gles::stageName(stage), stats.stageMsOf(stage));
    }
    std::printf(" = %.1f ms, holes %.4f%%%s", stats.frameMs(), 100.0 * stats.holeFraction, stale ? ", stale pose" : "");
    const bool writeEye = files_.any() && !screen_;
    std::optional<ColorImage> color;
    if (writeEye || o_.gt) color = renderer_.readColor();
    std::optional<ColorImage> error;
    if (o_.gt) {
      TraceOptions trace;
      trace.samplesPerAxis = o_.gtSamples;
      const EyeView truth = traceEyeView(*scene_, eye, trace);
      const ViewQuality q = gles::evaluateRenderedView(renderer_, *color, truth, stats.holeFraction);
      psnrs_.push_back(q.psnr), ssims_.push_back(q.ssim), ivpsnrs_.push_back(q.ivpsnr);
      if (o_.errorMap && writeEye) error = errorMap(*color, truth.color);
      std::printf(", PSNR %.2f dB, SSIM %.4f, IV-PSNR %.2f dB, edge PSNR %.2f dB", q.psnr, q.ssim, q.ivpsnr, q.edgePsnr);
    }
    std::printf("\n");
    if (writeEye) files_.writeEye(frame, side, *color, renderer_, error ? &*error : nullptr);
  }
  void frame(double ms, bool stale) { frameMs_.push_back(ms), staleFrames_ += stale; }

  /// The predistorted screen against the truth on the panel (--distort with --gt): what the wearer sees.
  void panel(const Frame& frame, const ColorImage& screen, const hmd::ViewerProfile& viewer, const std::vector<Pose>& eyes) {
    TraceOptions trace;
    trace.samplesPerAxis = o_.gtSamples;
    const hmd::PanelTruth truth = hmd::tracePanelTruth(*scene_, viewer, {eyes[0], eyes[1]}, trace);
    const ViewQuality q = shownQuality(screen, EyeView{truth.color, truth.distance}, truth.shown);
    const double shown = static_cast<double>(std::count(truth.shown.begin(), truth.shown.end(), std::uint8_t{1})) / truth.shown.size();
    panelPsnrs_.push_back(q.psnr), panelIvpsnrs_.push_back(q.ivpsnr);
    std::printf("%s%spanel: PSNR %.2f dB, IV-PSNR %.2f dB, edge PSNR %.2f dB over the %.1f%% of the panel the lenses show\n",
                frame.name.c_str(), frame.name.empty() ? "" : " ", q.psnr, q.ivpsnr, q.edgePsnr, 100.0 * shown);
  }

  void summary(bool headset, size_t eyes) const {
    if (headset) std::printf("%d of %zu frames had a stale head pose (the device was silent)\n", staleFrames_, frameMs_.size());
    // The first frame compiles shaders and warms caches; the median of the rest is the steady state.
    std::vector<double> steady(frameMs_.size() > 1 ? frameMs_.begin() + 1 : frameMs_.begin(), frameMs_.end());
    std::printf("%zu frame(s), %zu eye(s) each: median %.1f ms per frame (after the first), mean holes %.4f%%", frameMs_.size(), eyes,
                median(steady), 100.0 * mean(holeFractions_));
    if (!psnrs_.empty())
      std::printf(", mean PSNR %.2f dB, mean SSIM %.4f, mean IV-PSNR %.2f dB against ground truth", mean(psnrs_), mean(ssims_), mean(ivpsnrs_));
    if (!panelPsnrs_.empty())
      std::printf("; on the panel, mean PSNR %.2f dB, mean IV-PSNR %.2f dB", mean(panelPsnrs_), mean(panelIvpsnrs_));
    std::printf("\n");
    if (files_.any()) std::printf("wrote %s\n", o_.out.c_str());
  }

 private:
  static double mean(const std::vector<double>& values) {
    double sum = 0.0;
    for (double v : values) sum += v / static_cast<double>(values.size());
    return sum;
  }

  const RenderOptions& o_;
  const std::optional<Scene>& scene_;
  gles::SosRenderer& renderer_;
  const OutputFiles& files_;
  bool screen_;
  std::vector<double> frameMs_, holeFractions_, psnrs_, ssims_, ivpsnrs_, panelPsnrs_, panelIvpsnrs_;
  int staleFrames_ = 0;
};

SosSource openSource(const RenderOptions& o) {
  SosSourceRequest request;
  request.folder = o.sos;
  request.scene = o.scene;
  std::tie(request.width, request.height) = parseSize(o.sceneSize);
  std::optional<ProgressBar> bar;
  if (!o.scene.empty()) bar.emplace("tracing " + o.scene);
  request.trace.progress = [&](double f) { bar->update(f); };
  if (o.gt) request.needTruthFor = "--gt";
  request.frame = o.frame;
  SosSource source = openSosSource(request);
  bar.reset();
  if (!source.traced) warnImplausible(source.texels.manifest.params, o.sos);
  return source;
}

// The eyes at --size and --fov, or through the lenses of --distort onto a texture standing for the headset's screen
// (each eye at the FOV its lens shows; what the lens never shows is not shaded, save with --gt, which scores the
// whole eye).
gles::StereoOutput stereoOutput(const RenderOptions& o, const std::optional<Lenses>& lenses, int width, int height, const Fov& fov,
                                const RenderSettings& settings) {
  gles::StereoLayout layout;
  if (lenses) layout = lenses->layout(width, height, o.visibilityMask && !o.gt);
  else layout.eyes.assign(2, gles::DisplayEye{fov, width, height, {}, {}});
  layout.ipd = o.ipd;
  const bool masked = static_cast<bool>(layout.hidden);
  gles::StereoOutput output(std::move(layout));
  if (!lenses) return output;
  const hmd::ViewerProfile& viewer = lenses->viewer();
  output.useOffscreenScreen(viewer.screen_width_px, viewer.screen_height_px);
  char hidden[96] = "";
  if (masked)
    std::snprintf(hidden, sizeof hidden, ", %.1f%% of each eye never shown and not shaded",
                  100.0 * lenses->hiddenFraction(width, height, gles::hiddenAreaMarginPixels(settings)));
  const Fov& lens = lenses->eyeFov(0);
  const auto deg = [](double radians) { return radians * 180.0 / M_PI; };
  std::printf("predistorting for %s: %dx%d screen, eye FOV L %.1f R %.1f U %.1f D %.1f degrees, %dx%d mesh%s\n", viewer.name.c_str(),
              viewer.screen_width_px, viewer.screen_height_px, deg(lens.angleLeft), deg(lens.angleRight), deg(lens.angleUp),
              deg(lens.angleDown), o.distortGrid, o.distortGrid, hidden);
  return output;
}

int runRender(const RenderOptions& o) {
  // Everything the user typed is checked before any GL or tracing work.
  const RenderSettings settings = o.knobs.settings();
  const RenderMode mode = parseRenderMode(o.mode);
  // Plain ints, not a structured binding: the camera lambda below captures them (clang 14 cannot capture bindings).
  const auto size = parseSize(o.size);
  const int width = size.first, height = size.second;
  const Fov fov = parseFovDegrees(o.fov);
  eyePoses(Pose{}, mode, o.ipd);  // validates the IPD
  const std::vector<int> sides = eyesNamed(o.eye);
  if (o.sos.empty() == o.scene.empty()) throw Error("give exactly one of --sos DIR or --scene NAME");
  std::optional<Lenses> lenses;
  if (!o.distort.empty()) {
    lenses.emplace(hmd::readViewerProfile(o.distort), o.distortGrid);
    if (o.eye != "both") throw Error("--distort draws both eyes onto the headset's screen: leave --eye at both");
  }
  std::optional<HeadSource> headset;
  if (!o.hmd.empty()) {
    hmd::HmdSourceOptions hmdOptions;
    hmdOptions.driver = o.hmdDriver;
    headset = openHeadSource(o.hmd, hmdOptions);
  }
  const std::vector<Frame> frames = headset ? framesFromHmd(o, *headset) : framesFrom(o);
  OutputFiles files(o, frames.size() > 1 || !o.trajectory.empty() || headset, sides.size() > 1);
  const SosSource source = openSource(o);

  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  const gles::GpuSosDataset gpu(source.texels, o.knobs.gpuDepth == "float" ? gles::GpuDepthFormat::Float : gles::GpuDepthFormat::InverseU16,
                               gles::colorLevelsFor(settings));
  gles::SosRenderer renderer(gpu, settings);
  if (headset) std::printf("head poses: %s, %zu frames at %.0f Hz\n", headset->description.c_str(), frames.size(), o.hmdRate);
  gles::StereoOutput output = stereoOutput(o, lenses, width, height, fov, settings);
  // A trajectory row's own camera (sosvr view's shots) unless --fov or --size says otherwise; a lens keeps its FOV.
  auto useCameraOf = [&](const Frame& f) {
    const bool ownFov = f.camera && !o.fovGiven && !lenses, ownSize = f.camera && !o.sizeGiven;
    for (int side = 0; side < 2; ++side)
      output.setEye(side, ownFov ? f.camera->fov : output.eye(side).fov, ownSize ? f.camera->width : width, ownSize ? f.camera->height : height);
  };
  useCameraOf(frames[0]);
  renderer.prepare(settings);  // its sample lists are GPU memory too
  std::printf("%s on %s; SOS %dx%d in %.1f MiB of GPU memory; mode %s, eye %dx%d, %s\n", o.sos.empty() ? o.scene.c_str() : o.sos.c_str(),
              caps.renderer.c_str(), source.texels.colorWidth(), source.texels.colorHeight(), gpu.memoryBytes() / 1048576.0,
              std::string(renderModeName(mode)).c_str(), output.eye(0).width, output.eye(0).height, o.knobs.describe().c_str());

  EyeReport report(o, source.scene, renderer, files, lenses.has_value());
  for (const Frame& planned : frames) {
    Frame frame = planned;
    if (headset && headset->live()) {  // the pose at the moment this frame starts
      const PoseEstimate e = headset->poses->estimate(headset->now());
      frame.head = e.pose, frame.stale = e.stale;
    }
    useCameraOf(frame);
    const gles::StereoFrame shown = output.render(renderer, frame.head, mode, settings, sides,
                                                  [&](int side, const EyeCamera& eye, const gles::EyeStats& stats) {
                                                    report.eye(frame, frame.stale, side, eye, stats);
                                                  });
    if (lenses && (files.any() || o.gt)) {
      const ColorImage screen = output.readOffscreenScreen();
      if (files.any()) files.writeScreen(frame, screen);
      if (o.gt) report.panel(frame, screen, lenses->viewer(), output.eyePoses(frame.head, mode));
    }
    report.frame(shown.frameMs(), frame.stale);
  }
  files.commit();
  report.summary(headset.has_value(), sides.size());
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& parent) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = parent.add_subcommand("render", "Render eye views of an SOS from a pose or a head trajectory (GLES 3.0)");
  auto* sos = sub->add_option("--sos", o->sos, "SOS dataset folder (or a Blender render folder from tools/blender/render_sos.py)")->check(CLI::ExistingDirectory);
  sub->add_option("--frame", o->frame, "Of a sequence (sos.json's \"sequence\"), the frame to render, from 0")->check(CLI::NonNegativeNumber);
  sub->add_option("--scene", o->scene, "A built-in scene, traced in memory instead of --sos")->excludes(sos);
  sub->add_option("--scene-size", o->sceneSize, "Panorama size WxH for --scene")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  auto* pose = sub->add_option("--pose", o->pose, "Head pose px,py,pz,qx,qy,qz,qw")->check(validatorFrom([](const std::string& v) { parsePose(v.c_str()); }, "POSE"));
  auto* trajectory = sub->add_option("--trajectory", o->trajectory, "Head trajectory CSV (t,px,py,pz,qx,qy,qz,qw)")->check(CLI::ExistingFile)->excludes(pose);
  sub->add_option("--synthetic", o->synthetic, "Render N frames of a built-in seated head sway instead")->check(CLI::Range(1, 100000))->excludes(pose)->excludes(trajectory);
  sub->add_option("--mode", o->mode, "Render mode 1-6 (mono/stereo x 3/5/6-DoF)")->capture_default_str()->check(validatorFrom([](const std::string& v) { parseRenderMode(v); }, "MODE"));
  sub->add_option("--ipd", o->ipd, "Interpupillary distance (m); 0 puts both eyes at the head")->capture_default_str();
  sub->add_option("--eye", o->eye, "Which eyes")->capture_default_str()->check(CLI::IsMember({"left", "right", "both"}));
  sub->add_option("--size", o->size, "Eye image size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--fov", o->fov, "Field of view L,R,U,D in degrees (XrFovf order; default a trajectory row's own, else this)")->capture_default_str()->check(validatorFrom(parseFovDegrees, "L,R,U,D"));
  sub->add_option("--out", o->out, "Output PNG (a folder of frames with --trajectory/--synthetic)");
  sub->add_flag("--depth", o->depth, "Also write the merged distance as EXR");
  sub->add_flag("--holes", o->holes, "Also write the hole mask as PNG");
  sub->add_flag("--gt", o->gt, "Compare each eye with the scene's ray-traced ground truth (PSNR, SSIM)");
  sub->add_flag("--error-map", o->errorMap, "With --gt and --out: also write where the render differs from the truth (PNG)");
  sub->add_option("--gt-samples", o->gtSamples, "Ground truth: NxN samples per pixel")->capture_default_str()->check(CLI::Range(1, 8));
  sub->add_option("--hmd", o->hmd, "Head poses from a headset or tracker: replay:FILE, device or device:PATH, or openxr (the OpenXR runtime's head)")
      ->excludes(pose)->excludes(trajectory);
  sub->add_option("--hmd-driver", o->hmdDriver, "Driver for --hmd when the VID/PID is not a known one")->check(CLI::IsMember(hmd::driverNames()));
  sub->add_option("--hmd-rate", o->hmdRate, "Frames per second of head poses taken from --hmd")->capture_default_str()->check(CLI::Range(1.0, 1000.0));
  sub->add_option("--hmd-seconds", o->hmdSeconds, "How much of --hmd to render (default: a whole replay, 5 s live)")->check(CLI::Range(0.0, 86400.0));
  sub->add_option("--distort", o->distort, "Viewer profile JSON (profiles/): write the predistorted headset screen instead of eye images")->check(CLI::ExistingFile);
  sub->add_flag("--no-visibility-mask{false}", o->visibilityMask,
                "With --distort: shade the eye pixels the lens never shows too (for measuring what the mask saves)");
  sub->add_option("--distort-grid", o->distortGrid, "Distortion mesh quads per axis (error falls as 1/n^2)")->capture_default_str()->check(CLI::Range(1, 512));
  addRenderKnobs(*sub, o->knobs);
  return {sub, [o, sub] {
            o->fovGiven = sub->count("--fov") > 0;
            o->sizeGiven = sub->count("--size") > 0;
            return runRender(*o);
          }};
}

}  // namespace sosvr::app
