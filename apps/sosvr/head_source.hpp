#pragma once
// Where a command's head poses come from when they come from a device: a HID headset or tracker (the HMD layer:
// live, or a replayed capture with its duration) or an OpenXR runtime's head. `render --hmd` and
// `study run --pose-source` open theirs here.
#include <functional>
#include <memory>
#include <string>

#include "sosvr/core/study/pose_source.hpp"
#include "sosvr/hmd/fusion/hmd_pose_source.hpp"

namespace sosvr::app {

struct HeadSource {
  std::unique_ptr<PoseSource> poses;
  std::function<double()> now;  ///< a live source's clock (seconds since it opened); empty for a replay
  std::string description;
  double replaySeconds = 0.0;  ///< a replay's duration

  bool live() const { return static_cast<bool>(now); }
};

/// True for the specs openHeadSource takes: "openxr", "replay:FILE", "device" and "device:PATH".
bool isHeadSourceSpec(const std::string& spec);

/// Opens `spec`; throws sosvr::Error (or the layers' errors) with one line naming what failed.
HeadSource openHeadSource(const std::string& spec, const hmd::HmdSourceOptions& options = {});

}  // namespace sosvr::app
