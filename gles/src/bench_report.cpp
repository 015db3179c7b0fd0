#include <algorithm>
#include <cstdio>

#include "sosvr/gles/bench_sweep.hpp"

namespace sosvr::gles {

namespace {

// The work table for the default and the presets: what a stereo frame shades and moves, and the memory traffic that
// is at 90 frames per second (to set against a headset SoC's bandwidth).
void printWork(const std::vector<BenchRun>& runs) {
  std::printf("\nwork per stereo frame (counted; bytes at most, see EyeStats):\n");
  std::printf("| run | stage | fragments M | draws | vertices M | points M | written MB | read MB |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& run : runs) {
    if (run.name != "default" && run.preset.empty()) continue;
    StageWork total;
    for (const Stage s : kStages) {
      const auto it = run.work.find(stageName(s));
      if (it == run.work.end()) continue;
      const StageWork& w = it->second;
      total += w;
      std::printf("| %s | %s | %.1f | %llu | %.2f | %.2f | %.0f | %.0f |\n", run.name.c_str(), stageName(s), w.fragments / 1e6,
                  static_cast<unsigned long long>(w.draws), w.vertices / 1e6, w.points / 1e6, w.bytesWritten / 1e6, w.bytesRead / 1e6);
    }
    std::printf("| %s | all (at 90 Hz: %.1f GB/s) | %.1f | %llu | %.2f | %.2f | %.0f | %.0f |\n", run.name.c_str(),
                90.0 * static_cast<double>(total.bytesWritten + total.bytesRead) / 1e9, total.fragments / 1e6,
                static_cast<unsigned long long>(total.draws), total.vertices / 1e6, total.points / 1e6, total.bytesWritten / 1e6,
                total.bytesRead / 1e6);
  }
}

}  // namespace

void printBenchSweep(const BenchSweep& sweep, const char* timingMethod) {
  const std::vector<BenchRun>& runs = sweep.runs;
  const double floorMs = sweep.floorMs;
  const auto [lowestFloor, highestFloor] = std::minmax_element(sweep.floors.begin(), sweep.floors.end());
  const bool counting = FragmentCounter::supported();
  const std::uint64_t defaultPoints = sweep.pointFloorPoints;
  const double pointFloorMs = sweep.pointFloorMs;

  std::printf("| run | frame ms | x floor | PSNR dB | splat | closing | merge | holefill | resolve | targets MB | front |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& run : runs) {
    std::printf("| %s | %.0f | %.1f | %.2f |", run.name.c_str(), run.frameMs, run.frameMs / run.floorMs, run.psnr);
    for (const Stage s : kStages) {
      const auto it = run.stagesMs.find(stageName(s));
      std::printf(" %.0f |", it == run.stagesMs.end() ? 0.0 : it->second);
    }
    std::printf(" %.0f | %s |\n", run.targetBytes / 1e6, run.pareto ? "yes" : "");
  }
  if (counting) printWork(runs);
  else std::printf("work not counted: this driver lacks GL_EXT_float_blend\n");
  std::printf("floor (one sampling pass per panorama per eye): %.1f ms per stereo frame, the median of %zu measured around the runs "
              "(%.1f to %.1f ms, a spread of %.0f%%: each run's x floor is against the two either side of it); stage times %s\n",
              floorMs, sweep.floors.size(), *lowestFloor, *highestFloor, 100.0 * (*highestFloor - *lowestFloor) / floorMs, timingMethod);
  if (defaultPoints > 0)
    std::printf("point floor (the default's %.2f M rasterized splat points, one pixel each, reading nothing): %.1f ms per stereo frame, %.0f%% "
                "of its splat, %.1fx the floor\n",
                defaultPoints / 1e6, pointFloorMs, 100.0 * pointFloorMs / runs[0].stagesMs.at("splat"), pointFloorMs / floorMs);
}

}  // namespace sosvr::gles
