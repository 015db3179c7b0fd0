// `sosvr import-blender`: a folder rendered by tools/blender/render_sos.py → an SOS dataset, with Blender's own
// perspective views as its ground truth (ground_truth/, the layout make-scene writes) when they were rendered. An
// animation's folder (blender_sequence.json) becomes an image sequence, each frame's views its ground_truth/NNNNN/.
#include <chrono>
#include <cstdio>
#include <memory>

#include "command.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/data/blender_import.hpp"
#include "sosvr/core/data/blender_sequence.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr::app {

namespace {

struct ImportBlenderOptions {
  std::string folder;
  std::string out;
  std::string colorFormat = "png";
};

namespace fs = std::filesystem;

// A render folder's perspective views into the ground-truth folder `truth` (with its index); `progress` per view.
void importViews(const fs::path& folder, const BlenderRender& render, const fs::path& truth, ProgressBar* progress) {
  const size_t views = render.views.views.size();
  if (views == 0) return;
  writeGroundTruthIndex(truth, render.views, "blender");
  for (size_t k = 0; k < views; ++k) {
    writeGroundTruthView(truth, render.views.views[k].name, importBlenderView(folder, render, k));
    if (progress) progress->update(static_cast<double>(k + 1) / static_cast<double>(views));
  }
}

// The frames of one sequence share one sos.json and one eval camera: the rig, the sizes and the views must agree.
void requireSameRig(const BlenderRender& frame, const BlenderRender& first, const fs::path& folder) {
  const bool same = frame.params.radius == first.params.radius && frame.params.halfHeight == first.params.halfHeight &&
                    frame.params.profile == first.params.profile && frame.params.poleMergeFrom == first.params.poleMergeFrom &&
                    frame.params.poleMergeTo == first.params.poleMergeTo && frame.width == first.width && frame.height == first.height;
  if (!same) throw Error((folder / "blender_sos.json").string() + ": its rig or panorama size differs from frame 0's");
  const bool sameViews = frame.views.views.size() == first.views.views.size() && frame.views.camera.width == first.views.camera.width &&
                         frame.views.camera.height == first.views.camera.height;
  if (!sameViews) throw Error((folder / "blender_sos.json").string() + ": its views differ in number or size from frame 0's");
}

void printSummary(const ImportBlenderOptions& o, const BlenderRender& render, const std::string& what, double seconds, size_t clamped) {
  std::printf("wrote %s: %s %dx%d (%s profile, radius %.3f m, half height %.3f m) from Blender %s", o.out.c_str(), what.c_str(),
              render.width, render.height, std::string(radiusProfileName(render.params.profile)).c_str(), render.params.radius,
              render.params.halfHeight, render.blenderVersion.empty() ? "(version unknown)" : render.blenderVersion.c_str());
  if (const size_t views = render.views.views.size(); views > 0)
    std::printf(", %zu ground-truth views %dx%d", views, render.views.camera.width, render.views.camera.height);
  std::printf(" in %.1f s\n", seconds);
  if (clamped > 0)
    std::printf("note: %zu depth samples lay on the ray-origin ring (Z <= r) and were set to %g m\n", clamped,
                static_cast<double>(kMinImportedDistance));
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int importSequence(const ImportBlenderOptions& o, const BlenderSequence& sequence) {
  const auto start = std::chrono::steady_clock::now();
  StagingDirectory staging(o.out);
  const DatasetWriteOptions files{"." + o.colorFormat};
  const auto frames = static_cast<std::int64_t>(sequence.frames.size());
  BlenderRender first;
  size_t clamped = 0;
  ProgressBar bar("importing frames");
  for (std::int64_t k = 0; k < frames; ++k) {
    const fs::path folder = fs::path(o.folder) / sequence.frames[static_cast<size_t>(k)];
    const BlenderRender render = readBlenderRender(folder);
    if (k == 0) first = render;
    else requireSameRig(render, first, folder);
    const SosDataset dataset = importBlenderSos(folder, render, &clamped);
    writeSosSequenceFrame(staging.path(), dataset, k, files);
    if (k == 0) writeSosSequenceManifest(staging.path(), dataset.manifest, SequenceInfo{sequence.rate, frames}, files);
    importViews(folder, render, groundTruthFolder(staging.path(), k), nullptr);
    bar.update(static_cast<double>(k + 1) / static_cast<double>(frames));
  }
  staging.commit();
  printSummary(o, first, std::to_string(frames) + " frames (" + frameRateText(sequence.rate) + " fps) of 4 panoramas",
               secondsSince(start), clamped);
  return 0;
}

int runImportBlender(const ImportBlenderOptions& o) {
  if (const auto sequence = readBlenderSequence(o.folder)) return importSequence(o, *sequence);
  const auto start = std::chrono::steady_clock::now();
  const BlenderRender render = readBlenderRender(o.folder);
  StagingDirectory staging(o.out);
  size_t clamped = 0;
  SosDataset dataset;
  {
    ProgressBar bar("importing panoramas");
    dataset = importBlenderSos(o.folder, render, &clamped);
    bar.update(1.0);
  }
  writeSosDatasetFiles(staging.path(), dataset, {"." + o.colorFormat});
  if (!render.views.views.empty()) {
    ProgressBar bar("importing views");
    importViews(o.folder, render, staging.path() / "ground_truth", &bar);
  }
  staging.commit();
  printSummary(o, render, "4 panoramas", secondsSince(start), clamped);
  return 0;
}

}  // namespace

Command addImportBlenderCommand(CLI::App& parent) {
  auto o = std::make_shared<ImportBlenderOptions>();
  CLI::App* sub = parent.add_subcommand(
      "import-blender", "Blender Cycles renders (tools/blender/render_sos.py) -> an SOS dataset with Blender's views as ground truth");
  sub->add_option("folder", o->folder, "Folder written by render_sos.py (holds blender_sos.json, or an animation's blender_sequence.json)")->required();
  sub->add_option("--out", o->out, "Dataset folder to write (replaced only when complete)")->required();
  sub->add_option("--color-format", o->colorFormat, "Colour file type (exr keeps Cycles' linear values above 1)")
      ->capture_default_str()->check(CLI::IsMember({"png", "exr", "tif"}));
  return {sub, [o] { return runImportBlender(*o); }};
}

}  // namespace sosvr::app
