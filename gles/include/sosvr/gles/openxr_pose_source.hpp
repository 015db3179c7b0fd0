#pragma once
// The head pose from an OpenXR runtime, for the commands that take a pose source (`study run --pose-source openxr`):
// a session without graphics (XR_MND_headless) located against the runtime's clock (XR_KHR_convert_timespec_time),
// its world space centred on the head's first tracked position like `sosvr xr`'s. The runtime's own prediction is
// used: asking for a later time asks the runtime to predict.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "sosvr/core/study/pose_source.hpp"
#include "sosvr/platform/xr/openxr_instance.hpp"
#include "sosvr/platform/xr/openxr_session.hpp"

namespace sosvr::gles {

class OpenXrPoseSource : public PoseSource {
 public:
  /// Connects to the runtime and waits (up to 10 s) until the session runs; throws platform::OpenXrError or
  /// sosvr::Error with one line naming what is missing (no runtime, no XR_MND_headless, no timespec clock).
  static std::unique_ptr<OpenXrPoseSource> open();
  ~OpenXrPoseSource() override;

  /// The head at `seconds` after open(); stale when the runtime stops tracking it or the session ended.
  PoseEstimate estimate(double seconds) override;
  double elapsedSeconds() const;
  std::string description() const;

 private:
  OpenXrPoseSource(platform::OpenXrInstance instance);

  platform::OpenXrInstance instance_;
  std::unique_ptr<platform::OpenXrSession> session_;
  XrTime origin_ = 0;
  Pose last_;
};

}  // namespace sosvr::gles
