#pragma once
// `sosvr bench --profile P`: a row per headset and setting, as a wearer's frame costs it: both eyes of the bench's head
// through the profile's lenses (each eye at the FOV its lens shows, what it never shows not shaded), predistorted onto
// its panel and scored there against the truth traced through the lenses; frame time against the floor around it,
// eye pixels shaded, render-target bytes and counted work.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/scenes/scene.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/hmd/optics/viewer_profile.hpp"

namespace sosvr::app {

struct HeadsetRun {
  std::string profile;
  std::string projection = "rectilinear";
  std::string setting;  ///< "default" or a preset's name
  double frameMs = 0.0, floorMs = 0.0;
  double panelPsnr = 0.0;      ///< over the panel pixels the lenses show, dB
  double shownFraction = 0.0;  ///< of the panel
  std::size_t eyePixels = 0;   ///< shaded in a stereo frame: internal (eye-scaled) pixels the lenses show
  std::size_t targetBytes = 0;
  std::map<std::string, gles::StageWork> work;  ///< per stage, a stereo frame's (empty where the driver cannot count)
};

/// Each profile at the paper default and each preset, `width`×`height` eye buffers, `repeats` timed frames after a
/// warm-up; `progress` gets the finished fraction.
std::vector<HeadsetRun> measureHeadsets(const std::vector<hmd::ViewerProfile>& profiles, const Scene& scene, const SosTexels& dataset,
                                        const gles::GpuSosDataset& gpu, int width, int height, int repeats,
                                        const std::function<void(double)>& progress);

void printHeadsets(const std::vector<HeadsetRun>& runs, int width, int height);
nlohmann::json headsetsJson(const std::vector<HeadsetRun>& runs);

}  // namespace sosvr::app
