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
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/hidden_area_pass.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_screen.hpp"
#include "sosvr/gles/view_evaluation.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"
#include "sosvr/hmd/optics/visibility_mask.hpp"
#include "sosvr/platform/headless_context.hpp"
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

int runRender(const RenderOptions& o) {
  // Everything the user typed is checked before any GL or tracing work.
  const RenderSettings settings = o.knobs.settings();
  const RenderMode mode = parseRenderMode(o.mode);
  // Plain ints, not a structured binding: the eye-size lambda below captures them (clang 14 cannot capture bindings).
  const auto size = parseSize(o.size);
  const int width = size.first, height = size.second;
  const Fov fov = parseFovDegrees(o.fov);
  eyePoses(Pose{}, mode, o.ipd);  // validates the IPD
  if (o.sos.empty() == o.scene.empty()) throw Error("give exactly one of --sos DIR or --scene NAME");
  std::optional<hmd::ViewerProfile> viewer;
  if (!o.distort.empty()) {
    viewer = hmd::readViewerProfile(o.distort);
    if (o.eye != "both") throw Error("--distort draws both eyes onto the headset's screen: leave --eye at both");
  }
  std::optional<HeadSource> headset;
  if (!o.hmd.empty()) {
    hmd::HmdSourceOptions hmdOptions;
    hmdOptions.driver = o.hmdDriver;
    headset = openHeadSource(o.hmd, hmdOptions);
  }
  const bool live = headset && headset->live();
  const std::vector<Frame> frames = headset ? framesFromHmd(o, *headset) : framesFrom(o);
  const bool series = frames.size() > 1 || !o.trajectory.empty() || headset;
  // A frame folder is staged now (its parent created or refused before any tracing or GL work).
  std::optional<StagingDirectory> staging;
  if (!o.out.empty() && series) staging.emplace(o.out);
  if (!o.out.empty() && !series) {
    // One image (per eye): its folder and format are checked now, not after the render.
    const fs::path out(o.out);
    requireWritableOutput(o.out);
    if (!out.extension().empty()) requireImageFormat(out);
  }

  SosSourceRequest request;
  request.folder = o.sos;
  request.scene = o.scene;
  std::tie(request.width, request.height) = parseSize(o.sceneSize);
  std::optional<ProgressBar> bar;
  if (!o.scene.empty()) bar.emplace("tracing " + o.scene);
  request.trace.progress = [&](double f) { bar->update(f); };
  if (o.gt) request.needTruthFor = "--gt";
  request.frame = o.frame;
  const SosSource source = openSosSource(request);
  bar.reset();
  if (!source.traced) warnImplausible(source.texels.manifest.params, o.sos);
  const SosTexels& dataset = source.texels;
  const std::optional<Scene>& scene = source.scene;

  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  const gles::GpuSosDataset gpu(dataset, o.knobs.gpuDepth == "float" ? gles::GpuDepthFormat::Float : gles::GpuDepthFormat::InverseU16,
                               gles::colorLevelsFor(settings));
  gles::SosRenderer renderer(gpu, settings);
  if (headset) std::printf("head poses: %s, %zu frames at %.0f Hz\n", headset->description.c_str(), frames.size(), o.hmdRate);
  // Predistortion: one mesh per eye, each eye rendered with the FOV its lens shows, both drawn onto the screen.
  std::optional<gles::StereoScreen> distortion;
  std::vector<hmd::DistortionMesh> meshes;
  std::vector<gles::HiddenArea> masks;  // per eye, with --distort
  double hiddenFraction = 0.0;
  gles::Texture2D screen{gles::NoCreate};
  gles::Framebuffer screenFramebuffer{gles::NoCreate};
  if (viewer) {
    distortion.emplace();
    for (hmd::Eye side : {hmd::Eye::Left, hmd::Eye::Right}) {
      const hmd::DistortionMesh& mesh = meshes.emplace_back(hmd::buildDistortionMesh(*viewer, side, o.distortGrid, o.distortGrid));
      distortion->setLensMesh(side == hmd::Eye::Left ? 0 : 1, mesh.vertexFloats(), mesh.indices);
      // What the lens never shows is not shaded (exact: every sampled pixel is the same); --gt scores the whole eye.
      if (o.visibilityMask && !o.gt) {
        const hmd::VisibilityMask mask = hmd::visibilityMask(mesh, width, height, gles::hiddenAreaMarginPixels(settings));
        masks.emplace_back(mask.hiddenTriangles);
        hiddenFraction += mask.hiddenFraction / 2.0;
      }
    }
    screen = gles::Texture2D();
    // sRGB8: the linear samples of the eye image are stored encoded, as the PNG written from it expects.
    screen.allocate(GL_SRGB8_ALPHA8, viewer->screen_width_px, viewer->screen_height_px).setLabel("headset screen");
    screenFramebuffer = gles::Framebuffer();
    screenFramebuffer.attach(GL_COLOR_ATTACHMENT0, screen).requireComplete("headset screen");
    char masked[96] = "";
    if (!masks.empty()) std::snprintf(masked, sizeof masked, ", %.1f%% of each eye never shown and not shaded", 100.0 * hiddenFraction);
    std::printf("predistorting for %s: %dx%d screen, eye FOV L %.1f R %.1f U %.1f D %.1f degrees, %dx%d mesh%s\n",
                viewer->name.c_str(), viewer->screen_width_px, viewer->screen_height_px, meshes[0].eye_fov.angleLeft * 180 / M_PI,
                meshes[0].eye_fov.angleRight * 180 / M_PI, meshes[0].eye_fov.angleUp * 180 / M_PI, meshes[0].eye_fov.angleDown * 180 / M_PI,
                o.distortGrid, o.distortGrid, masked);
  }
  // A trajectory row's own camera (sosvr view's shots) unless --fov or --size says otherwise.
  auto eyeFovOf = [&](const Frame& f) { return f.camera && !o.fovGiven ? f.camera->fov : fov; };
  auto eyeSizeOf = [&](const Frame& f) {
    return f.camera && !o.sizeGiven ? std::pair{f.camera->width, f.camera->height} : std::pair{width, height};
  };
  renderer.prepare(settings);  // its sample lists are GPU memory too
  std::printf("%s on %s; SOS %dx%d in %.1f MiB of GPU memory; mode %s, eye %dx%d, %s\n", o.sos.empty() ? o.scene.c_str() : o.sos.c_str(),
              caps.renderer.c_str(), dataset.colorWidth(), dataset.colorHeight(), gpu.memoryBytes() / 1048576.0,
              std::string(renderModeName(mode)).c_str(), eyeSizeOf(frames[0]).first, eyeSizeOf(frames[0]).second,
              o.knobs.describe().c_str());

  std::vector<int> eyes;
  if (o.eye == "left" || o.eye == "both") eyes.push_back(0);
  if (o.eye == "right" || o.eye == "both") eyes.push_back(1);

  std::vector<double> frameMs, psnrs, ssims, ivpsnrs, holeFractions;
  std::vector<ColorImage> errorMaps;
  int staleFrames = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    Pose head = frames[f].head;
    bool stale = frames[f].stale;
    if (live) {  // the pose at the moment this frame starts
      const PoseEstimate e = headset->poses->estimate(headset->now());
      head = e.pose, stale = e.stale;
    }
    staleFrames += stale;
    const auto poses = eyePoses(head, mode, o.ipd);
    double frameTotal = 0.0;
    const gles::ScreenTarget headsetScreen{&screenFramebuffer, viewer ? viewer->screen_width_px : 0, viewer ? viewer->screen_height_px : 0};
    if (distortion) distortion->clear(headsetScreen, glm::vec3(0.0f));
    for (int e : eyes) {
      const auto [eyeWidth, eyeHeight] = eyeSizeOf(frames[f]);
      const Fov eyeFov = distortion ? meshes[static_cast<size_t>(e)].eye_fov : eyeFovOf(frames[f]);
      const EyeCamera eye{poses[static_cast<size_t>(e)], eyeFov, eyeWidth, eyeHeight};
      // The masks are cut for --size; an eye of a trajectory row's own size is shaded whole.
      const bool masked = !masks.empty() && eyeWidth == width && eyeHeight == height;
      renderer.setHiddenArea(masked ? &masks[static_cast<size_t>(e)] : nullptr);
      const gles::EyeStats stats = renderer.renderEye(eye, settings);
      frameTotal += stats.frameMs();
      holeFractions.push_back(stats.holeFraction);
      const char* side = e == 0 ? "left" : "right";
      std::printf("%s%s%s:", frames[f].name.c_str(), frames[f].name.empty() ? "" : " ", side);
      if (!stats.stagesAttributed) {
        std::printf(" (stages not separated: the driver's timer was inconsistent, as on a first frame)");
      } else {
        for (const gles::Stage stage : gles::kStages) std::printf(" %s %.1f", gles::stageName(stage), stats.stageMsOf(stage));
      }
      std::printf(" = %.1f ms, holes %.4f%%%s", stats.frameMs(), 100.0 * stats.holeFraction, stale ? ", stale pose" : "");
      if (distortion) distortion->drawEye(headsetScreen, e, renderer.outputTexture());
      std::optional<ColorImage> color;
      if ((!o.out.empty() && !distortion) || o.gt) color = renderer.readColor();
      if (o.gt) {
        TraceOptions trace;
        trace.samplesPerAxis = o.gtSamples;
        const EyeView truth = traceEyeView(*scene, eye, trace);
        const ViewQuality q = gles::evaluateRenderedView(renderer, *color, truth, stats.holeFraction);
        psnrs.push_back(q.psnr);
        ssims.push_back(q.ssim);
        ivpsnrs.push_back(q.ivpsnr);
        if (o.errorMap && !o.out.empty()) errorMaps.push_back(errorMap(*color, truth.color));
        std::printf(", PSNR %.2f dB, SSIM %.4f, IV-PSNR %.2f dB, edge PSNR %.2f dB", q.psnr, q.ssim, q.ivpsnr, q.edgePsnr);
      }
      std::printf("\n");
      if (!o.out.empty() && !distortion) {
        const std::string suffix = eyes.size() > 1 || series ? std::string("_") + side : std::string();
        const fs::path base = series ? staging->path() / frames[f].name : fs::path(o.out);
        const std::string extension = series || base.extension().empty() ? ".png" : base.extension().string();
        const fs::path colorPath = withSuffix(base, suffix, extension);
        writeFileAtomically(colorPath, [&](const fs::path& p) { writeColorImage(p, *color); });
        std::optional<DepthImage> distance;
        if (o.depth || o.holes) distance = renderer.readDistance();
        if (o.depth)
          writeFileAtomically(withSuffix(base, suffix + "_depth", ".exr"), [&](const fs::path& p) { writeFloatImage(p, *distance); });
        if (!errorMaps.empty()) {
          writeFileAtomically(withSuffix(base, suffix + "_error", ".png"), [&](const fs::path& p) { writeColorImage(p, errorMaps.back()); });
          errorMaps.clear();
        }
        if (o.holes) {
          const auto mask = renderer.readHoles();
          ColorImage image(distance->width, distance->height);
          for (size_t i = 0; i < mask.size(); ++i)
            if (mask[i]) image.rgb[i * 3] = image.rgb[i * 3 + 1] = image.rgb[i * 3 + 2] = 1.0f;
          writeFileAtomically(withSuffix(base, suffix + "_holes", ".png"), [&](const fs::path& p) { writeColorImage(p, image); });
        }
      }
    }
    if (distortion && !o.out.empty()) {
      const fs::path base = series ? staging->path() / frames[f].name : fs::path(o.out);
      const fs::path path = series || base.extension().empty() ? withSuffix(base, "", ".png") : base;
      const ColorImage image = gles::readSrgb8Color(screenFramebuffer, viewer->screen_width_px, viewer->screen_height_px);
      writeFileAtomically(path, [&](const fs::path& p) { writeColorImage(p, image); });
    }
    frameMs.push_back(frameTotal);
  }
  if (staging) staging->commit();
  if (headset) std::printf("%d of %zu frames had a stale head pose (the device was silent)\n", staleFrames, frames.size());
  // The first frame compiles shaders and warms caches; the median of the rest is the steady state.
  std::vector<double> steady(frameMs.size() > 1 ? frameMs.begin() + 1 : frameMs.begin(), frameMs.end());
  double meanHoles = 0.0;
  for (double h : holeFractions) meanHoles += h / static_cast<double>(holeFractions.size());
  std::printf("%zu frame(s), %zu eye(s) each: median %.1f ms per frame (after the first), mean holes %.4f%%", frames.size(),
              eyes.size(), median(steady), 100.0 * meanHoles);
  if (!psnrs.empty()) {
    double meanPsnr = 0.0, meanSsim = 0.0, meanIv = 0.0;
    for (size_t i = 0; i < psnrs.size(); ++i)
      meanPsnr += psnrs[i] / psnrs.size(), meanSsim += ssims[i] / ssims.size(), meanIv += ivpsnrs[i] / ivpsnrs.size();
    std::printf(", mean PSNR %.2f dB, mean SSIM %.4f, mean IV-PSNR %.2f dB against ground truth", meanPsnr, meanSsim, meanIv);
  }
  std::printf("\n");
  if (!o.out.empty()) std::printf("wrote %s\n", o.out.c_str());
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
  sub->add_option("--hmd-driver", o->hmdDriver, "Driver for --hmd when the VID/PID is not a known one")->check(CLI::IsMember({"rift", "vive", "tracker"}));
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
