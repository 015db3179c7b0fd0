#include "bench_headsets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "lens_layout.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/metrics/view_quality.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/render/render_presets.hpp"
#include "sosvr/gles/bench_sweep.hpp"
#include "sosvr/gles/floor_pass.hpp"
#include "sosvr/gles/fragment_counter.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_output.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"
#include "sosvr/hmd/optics/panel_truth.hpp"

namespace sosvr::app {

namespace {

struct Setting {
  std::string name;
  RenderSettings settings;
};

std::vector<Setting> headsetSettings() {
  std::vector<Setting> out{{"default", RenderSettings{}}};
  for (const RenderPreset& p : renderPresets()) out.push_back({std::string(p.name), p.settings});
  return out;
}

}  // namespace

std::vector<HeadsetRun> measureHeadsets(const std::vector<hmd::ViewerProfile>& profiles, const Scene& scene, const SosTexels& dataset,
                                        const gles::GpuSosDataset& gpu, int width, int height, int repeats,
                                        const std::function<void(double)>& progress) {
  const std::vector<Setting> settings = headsetSettings();
  // The quality preset's footprint lookup reads a colour mip chain: its own upload, as in the sweep.
  const gles::GpuSosDataset withLevels(dataset, gles::ColorLevels::MipChain);
  // One renderer per setting, built once for every profile (its programs compile once).
  std::vector<std::unique_ptr<gles::SosRenderer>> renderers;
  for (const Setting& setting : settings)
    renderers.push_back(std::make_unique<gles::SosRenderer>(
        gles::colorLevelsFor(setting.settings) == gles::ColorLevels::MipChain ? withLevels : gpu, setting.settings));
  gles::FloorPass floor(gpu);
  const bool counting = gles::FragmentCounter::supported();
  std::vector<HeadsetRun> runs;
  for (size_t p = 0; p < profiles.size(); ++p) {
    const Lenses lenses(profiles[p], hmd::kDefaultDistortionGrid);
    gles::StereoOutput output(lenses.layout(width, height, true));
    output.useOffscreenScreen(profiles[p].screen_width_px, profiles[p].screen_height_px);
    const std::vector<Pose> eyes = output.eyePoses(gles::benchHead(), RenderMode::Stereo6Dof);
    TraceOptions trace;
    trace.samplesPerAxis = 2;
    const hmd::PanelTruth truth = hmd::tracePanelTruth(scene, profiles[p], {eyes[0], eyes[1]}, trace);
    auto measureFloor = [&] {
      std::vector<double> frames;
      for (int rep = 0; rep < repeats + 1; ++rep) {
        double f = 0.0;
        for (int side = 0; side < 2; ++side) f += floor.render(output.camera(side, eyes[static_cast<size_t>(side)]));
        if (rep > 0) frames.push_back(f);
      }
      return median(frames);
    };
    double before = measureFloor();
    for (size_t s = 0; s < settings.size(); ++s) {
      const RenderSettings& knobs = settings[s].settings;
      gles::SosRenderer& renderer = *renderers[s];
      HeadsetRun run;
      run.profile = profiles[p].name;
      run.setting = settings[s].name;
      std::vector<double> frames;
      for (int rep = -1; rep < repeats; ++rep) {  // a warm-up frame compiles the setting's variants
        const double ms = output.render(renderer, gles::benchHead(), RenderMode::Stereo6Dof, knobs).frameMs();
        if (rep >= 0) frames.push_back(ms);
      }
      run.frameMs = median(frames);
      const ViewQuality q = shownQuality(output.readOffscreenScreen(), EyeView{truth.color, truth.distance}, truth.shown);
      run.panelPsnr = q.psnr;
      run.shownFraction = static_cast<double>(std::count(truth.shown.begin(), truth.shown.end(), std::uint8_t{1})) / truth.shown.size();
      const double scaled = static_cast<double>(std::max(1L, std::lround(width * knobs.eyeScale))) * std::max(1L, std::lround(height * knobs.eyeScale));
      run.eyePixels = static_cast<size_t>(std::llround(2.0 * scaled * (1.0 - lenses.hiddenFraction(width, height, gles::hiddenAreaMarginPixels(knobs)))));
      run.targetBytes = renderer.targetMemoryBytes();
      if (counting) {
        renderer.setCountWork(true);
        for (int side = 0; side < 2; ++side)
          for (const auto& [stage, w] : output.renderEye(renderer, side, eyes[static_cast<size_t>(side)], knobs).work)
            run.work[gles::stageName(stage)] += w;
        renderer.setCountWork(false);
      }
      const double after = measureFloor();
      run.floorMs = 0.5 * (before + after);
      before = after;
      runs.push_back(run);
      if (progress) progress((p * settings.size() + s + 1.0) / static_cast<double>(profiles.size() * settings.size()));
    }
  }
  return runs;
}

void printHeadsets(const std::vector<HeadsetRun>& runs, int width, int height) {
  std::printf("\nheadsets: both eyes of the bench's head, %dx%d eye buffers through each profile's lenses (what they never show not "
              "shaded), predistorted onto its panel; PSNR there against the truth traced through the lenses, over the pixels they show\n",
              width, height);
  std::printf("| profile | projection | setting | ms | x floor | panel PSNR dB | eye pixels shaded | targets MiB |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const HeadsetRun& r : runs)
    std::printf("| %s | %s | %s | %.1f | %.1f | %.2f | %zu | %.1f |\n", r.profile.c_str(), r.projection.c_str(), r.setting.c_str(), r.frameMs,
                r.frameMs / r.floorMs, r.panelPsnr, r.eyePixels, r.targetBytes / 1048576.0);
}

nlohmann::json headsetsJson(const std::vector<HeadsetRun>& runs) {
  nlohmann::json out = nlohmann::json::array();
  for (const HeadsetRun& r : runs) {
    out.push_back({{"profile", r.profile}, {"projection", r.projection}, {"preset", r.setting}, {"frame_ms", r.frameMs},
                   {"floor_ms", r.floorMs}, {"frame_over_floor", r.frameMs / r.floorMs}, {"panel_psnr", r.panelPsnr},
                   {"panel_shown_fraction", r.shownFraction}, {"eye_pixels", r.eyePixels}, {"target_bytes", r.targetBytes}, {"work", gles::stageWorkJson(r.work)}});
  }
  return out;
}

}  // namespace sosvr::app
