// `sosvr make-scene`: a built-in analytic scene → an SOS dataset (and, on request, ground-truth eye views).
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli_values.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ground_truth.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/viewpoints.hpp"

namespace sosvr::app {

namespace {

struct MakeSceneOptions {
  bool list = false;
  std::string scene{kDefaultScene};
  std::string out;
  std::string size = "4096x2048";
  double radius = 0.20;
  double halfHeight = 0.10;
  std::string profile = "cosine";
  std::string depthEncoding = "distance";
  double near = 0.1;
  std::string far = "inf";
  std::string colorFormat = "png";
  int samples = 2;
  int threads = 0;
  std::uint64_t sceneSeed = 1;
  int gtRandom = 0;
  std::uint64_t seed = 1;
  std::string gtRegion = "volume";
  std::string gtPoses;
  std::string gtSize = "1344x1600";
  std::string gtFov = kDefaultEyeFovDegrees;
  std::int64_t frames = 0;  ///< 0: a still; N: a sequence of the scene in motion
  std::string fps = "30";
};

int listScenes() {
  for (const auto& s : builtinScenes())
    std::printf("%-10s %s%s; moving: %s\n", std::string(s.name).c_str(), std::string(s.description).c_str(),
                s.name == kDefaultScene ? " (default)" : "", std::string(s.motion).c_str());
  return 0;
}

int runMakeScene(const MakeSceneOptions& o) {
  if (o.list) return listScenes();
  if (o.out.empty()) throw Error("--out DIR is required");
  const auto [width, height] = parseSize(o.size);
  SosParams params;
  params.radius = o.radius;
  params.halfHeight = o.halfHeight;
  params.profile = parseRadiusProfile(o.profile);
  params.validate();
  for (const std::string& line : params.plausibilityWarnings()) std::fprintf(stderr, "sosvr: warning: %s\n", line.c_str());
  DepthEncoding encoding;
  encoding.type = parseDepthEncodingType(o.depthEncoding);
  if (encoding.type == DepthEncodingType::InverseU16) {
    encoding.near = o.near;
    encoding.far = parseDistanceOrInf(o.far);
  }
  encoding.validate();

  // Everything that can fail on input is checked before the first ray.
  const Scene scene = makeBuiltinScene(o.scene, o.sceneSeed);
  std::vector<TrajectorySample> views;
  if (!o.gtPoses.empty()) {
    views = parseTrajectoryCsv(readFileBytes(o.gtPoses), o.gtPoses);
    if (views.empty()) throw Error(o.gtPoses + ": no poses");
    std::vector<Pose> poses;
    for (const auto& v : views) poses.push_back(v.pose);
    auto named = nameViews(poses);
    for (size_t k = 0; k < views.size(); ++k)
      if (views[k].name.empty()) views[k].name = named[k].name;
  } else if (o.gtRandom > 0) {
    views = nameViews(randomViewpoints(o.gtRandom, o.seed, params, parseViewpointRegion(o.gtRegion)));
  }
  GroundTruthCamera camera;
  std::tie(camera.width, camera.height) = parseSize(o.gtSize);
  camera.fov = parseFovDegrees(o.gtFov);

  const std::optional<SequenceInfo> sequence =
      o.frames > 0 ? std::optional(SequenceInfo{parseFrameRate(o.fps), o.frames, 0, true}) : std::nullopt;

  StagingDirectory staging(o.out);
  TraceOptions trace;
  trace.samplesPerAxis = o.samples;
  trace.threads = o.threads;
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t frames = sequence ? sequence->frames : 1;
  const DatasetWriteOptions files{"." + o.colorFormat};
  for (std::int64_t k = 0; k < frames; ++k) {
    // Frame k is the scene k/fps seconds into its motion, and so is its ground truth.
    const std::string frameText = sequence ? " frame " + std::to_string(k + 1) + "/" + std::to_string(frames) : "";
    const Scene moved = sequence ? makeBuiltinScene(o.scene, o.sceneSeed, sequence->rate.secondsOf(k)) : scene;
    SosDataset dataset;
    {
      ProgressBar bar("tracing " + o.scene + " panoramas" + frameText);
      trace.progress = [&](double f) { bar.update(f); };
      dataset = traceSos(moved, params, width, height, trace);
    }
    dataset.manifest.depthEncoding = encoding;
    dataset.manifest.sceneSeed = o.sceneSeed;
    if (sequence) {
      writeSosSequenceFrame(staging.path(), dataset, k, files);
      if (k == 0) writeSosSequenceManifest(staging.path(), dataset.manifest, *sequence, files);
    } else {
      writeSosDatasetFiles(staging.path(), dataset, files);
    }
    if (!views.empty()) {
      ProgressBar bar("tracing ground truth" + frameText);
      trace.progress = [&](double f) { bar.update(f); };
      writeGroundTruth(groundTruthFolder(staging.path(), sequence ? std::optional(k) : std::nullopt), moved, views, camera, trace);
    }
  }
  staging.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %s: scene %s, 4 panoramas %dx%d (%s, %s depth)", o.out.c_str(), o.scene.c_str(), width, height,
              o.profile.c_str(), o.depthEncoding.c_str());
  if (sequence) std::printf(", %lld frames at %s fps, the scene moving", static_cast<long long>(frames), frameRateText(sequence->rate).c_str());
  if (!views.empty()) std::printf(", %zu ground-truth views %dx%d%s", views.size(), camera.width, camera.height, sequence ? " per frame" : "");
  std::printf(" (%.1f s total)\n", seconds);
  return 0;
}

}  // namespace

Command addMakeSceneCommand(CLI::App& parent) {
  auto o = std::make_shared<MakeSceneOptions>();
  CLI::App* sub = parent.add_subcommand("make-scene", "Ray-trace a built-in scene into an SOS dataset (+ ground truth)");
  sub->add_flag("--list", o->list, "List the built-in scenes and exit");
  sub->add_option("--scene", o->scene, "Built-in scene (see --list)")->capture_default_str();
  sub->add_option("--out", o->out, "Dataset folder to write (replaced only when complete)");
  sub->add_option("--size", o->size, "Panorama size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--radius", o->radius, "SOS radius rho in meters")->capture_default_str();
  sub->add_option("--half-height", o->halfHeight, "SOS half height lambda in meters")->capture_default_str();
  sub->add_option("--profile", o->profile, "Ray-origin radius profile")->capture_default_str()
      ->check(CLI::IsMember({"cosine", "constant", "pole_merge"}));
  sub->add_option("--depth-encoding", o->depthEncoding, "Depth files")->capture_default_str()
      ->check(CLI::IsMember({"distance", "inverse_u16"}));
  sub->add_option("--near", o->near, "inverse_u16: nearest distance (m)")->capture_default_str();
  sub->add_option("--far", o->far, "inverse_u16: farthest distance (m) or inf")->capture_default_str()
      ->check(validatorFrom(parseDistanceOrInf, "M|inf"));
  sub->add_option("--color-format", o->colorFormat, "Colour file type")->capture_default_str()
      ->check(CLI::IsMember({"png", "exr", "tif", "jpg"}));
  sub->add_option("--samples", o->samples, "N: NxN colour samples per pixel")->capture_default_str()->check(CLI::Range(1, 8));
  sub->add_option("--threads", o->threads, "Tracing threads (0: all cores)")->capture_default_str()->check(CLI::Range(0, 256));
  sub->add_option("--scene-seed", o->sceneSeed, "Seed of the scene's random layout")->capture_default_str();
  auto* random = sub->add_option("--gt-random", o->gtRandom, "Also trace N ground-truth views at random poses")
                     ->check(CLI::Range(0, 100000));
  sub->add_option("--seed", o->seed, "Seed of the random ground-truth poses")->capture_default_str();
  sub->add_option("--gt-region", o->gtRegion, "Where random poses lie")->capture_default_str()
      ->check(CLI::IsMember({"volume", "head90"}));
  sub->add_option("--gt-poses", o->gtPoses, "Also trace ground-truth views at the eye poses of a CSV")
      ->check(CLI::ExistingFile)->excludes(random);
  sub->add_option("--gt-size", o->gtSize, "Ground-truth view size WxH")->capture_default_str()
      ->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--gt-fov", o->gtFov, "Ground-truth field of view L,R,U,D (degrees)")->capture_default_str()
      ->check(validatorFrom(parseFovDegrees, "L,R,U,D"));
  sub->add_option("--frames", o->frames, "Make a sequence of N frames of the scene in motion (see --list; ground truth per frame)")
      ->check(CLI::Range(std::int64_t{1}, kMaxSequenceFrames));
  sub->add_option("--fps", o->fps, "The sequence's frame rate: N or N/D (e.g. 30000/1001)")->capture_default_str()
      ->check(validatorFrom(parseFrameRate, "N or N/D"));
  return {sub, [o] { return runMakeScene(*o); }};
}

}  // namespace sosvr::app
