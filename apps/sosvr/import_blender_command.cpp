// `sosvr import-blender`: a folder rendered by tools/blender/render_sos.py → an SOS dataset, with Blender's own
// perspective views as its ground truth (ground_truth/, the layout make-scene writes) when they were rendered.
#include <chrono>
#include <cstdio>
#include <memory>

#include "command.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/data/blender_import.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr::app {

namespace {

struct ImportBlenderOptions {
  std::string folder;
  std::string out;
  std::string colorFormat = "png";
};

int runImportBlender(const ImportBlenderOptions& o) {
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
  const size_t views = render.views.views.size();
  if (views > 0) {
    const auto folder = staging.path() / "ground_truth";
    writeGroundTruthIndex(folder, render.views, "blender");
    ProgressBar bar("importing views");
    for (size_t k = 0; k < views; ++k) {
      writeGroundTruthView(folder, render.views.views[k].name, importBlenderView(o.folder, render, k));
      bar.update(static_cast<double>(k + 1) / static_cast<double>(views));
    }
  }
  staging.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %s: 4 panoramas %dx%d (%s profile, radius %.3f m, half height %.3f m) from Blender %s", o.out.c_str(),
              render.width, render.height, std::string(radiusProfileName(render.params.profile)).c_str(), render.params.radius,
              render.params.halfHeight, render.blenderVersion.empty() ? "(version unknown)" : render.blenderVersion.c_str());
  if (views > 0)
    std::printf(", %zu ground-truth views %dx%d", views, render.views.camera.width, render.views.camera.height);
  std::printf(" in %.1f s\n", seconds);
  if (clamped > 0)
    std::printf("note: %zu depth samples lay on the ray-origin ring (Z <= r) and were set to %g m\n", clamped,
                static_cast<double>(kMinImportedDistance));
  return 0;
}

}  // namespace

Command addImportBlenderCommand(CLI::App& parent) {
  auto o = std::make_shared<ImportBlenderOptions>();
  CLI::App* sub = parent.add_subcommand(
      "import-blender", "Blender Cycles renders (tools/blender/render_sos.py) -> an SOS dataset with Blender's views as ground truth");
  sub->add_option("folder", o->folder, "Folder written by render_sos.py (holds blender_sos.json)")->required();
  sub->add_option("--out", o->out, "Dataset folder to write (replaced only when complete)")->required();
  sub->add_option("--color-format", o->colorFormat, "Colour file type (exr keeps Cycles' linear values above 1)")
      ->capture_default_str()->check(CLI::IsMember({"png", "exr", "tif"}));
  return {sub, [o] { return runImportBlender(*o); }};
}

}  // namespace sosvr::app
