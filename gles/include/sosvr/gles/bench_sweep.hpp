#pragma once
// The bench's measurement (`sosvr bench`, `sosvr-bench-gl`): the knob sweep at a fixed stereo pose, each run's median
// frame and stage times after a warm-up and its PSNR against the traced truth, the floor measured before the first run
// and after every run (each run set against the two floors either side of it), the point floor at the default's
// splat, the Pareto front; and the results as the JSON both programs write.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/core/scenes/scene.hpp"
#include "sosvr/gles/fragment_counter.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {

/// The bench's head: off the centre and turned, so that parallax and the seam matter.
Pose benchHead();

/// The bench's two eyes (of benchHead) at `width`×`height`, with each eye's truth traced from `scene` at 2×2 samples
/// per pixel.
struct BenchEyes {
  std::vector<EyeCamera> eyes;
  std::vector<ColorImage> truth;
};
BenchEyes benchEyes(const Scene& scene, int width, int height);

struct BenchRun {
  std::string name;
  RenderSettings settings;
  std::string preset;  ///< the preset this run measures, if any
  double frameMs = 0.0;  ///< median stereo frame
  double psnr = 0.0;     ///< mean over the eyes, dB
  double floorMs = 0.0;  ///< the mean of the floors measured just before and just after this run
  std::map<std::string, double> stagesMs;
  std::map<std::string, StageWork> work;  ///< per stage, a stereo frame's (empty where the driver cannot count)
  std::size_t targetBytes = 0;            ///< render targets after this run's frames
  bool pareto = false;
};

struct BenchSweep {
  std::vector<BenchRun> runs;  ///< the paper default first
  std::vector<double> floors;  ///< ms per stereo frame: before the first run, then after each
  double floorMs = 0.0;        ///< their median
  std::uint64_t pointFloorPoints = 0;  ///< the default's rasterized splat points (0: not counted on this driver)
  double pointFloorMs = 0.0;           ///< as many one-pixel points drawn, reading nothing
  std::string timing;                  ///< how stage times were taken: "queries" or "finish"
};

struct BenchSweepOptions {
  int repeats = 3;     ///< frames per run after the warm-up
  bool quick = false;  ///< the main knobs only
  std::function<void(double)> progress;  ///< the finished fraction
};

/// Measures the sweep on `gpu` (uploaded from `dataset`; footprint runs upload a mip chain of it on their own).
BenchSweep measureBenchSweep(const SosTexels& dataset, const GpuSosDataset& gpu, SosRenderer& renderer, const BenchEyes& eyes,
                             const BenchSweepOptions& options);

/// The sweep as tables on standard output: per run frame time, ratio to its floor, PSNR, stage times, targets and the
/// front; the work per stage of the default and the presets (where counted); the floors. `timingMethod`: the
/// renderer's (SosRenderer::timingMethod).
void printBenchSweep(const BenchSweep& sweep, const char* timingMethod);

/// A stereo frame's counted work per stage, as the JSON's "work" (fragments, draws, vertices, points, bytes).
nlohmann::json stageWorkJson(const std::map<std::string, StageWork>& work);

/// floor_ms, floors_ms, point_floor, default, presets and runs, as `sosvr bench --json` writes them.
nlohmann::json benchSweepJson(const BenchSweep& sweep);

}  // namespace sosvr::gles
