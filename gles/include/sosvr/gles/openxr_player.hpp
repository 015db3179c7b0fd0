#pragma once
// sosvr as an OpenXR application: the frame loop over an OpenXrSession. Each frame waits for the runtime's predicted
// display time, locates the two views there, renders each (its pose and asymmetric FOV as given, filtered by the
// render mode) straight into that view's sRGB swapchain image, and submits a projection layer, with the merged
// distance as depth where XR_KHR_composition_layer_depth is enabled. Optionally records what it submitted.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/platform/xr/openxr_session.hpp"

namespace sosvr::gles {

struct OpenXrPlayOptions {
  RenderMode mode = RenderMode::Stereo6Dof;
  RenderSettings settings;
  int frames = 0;  ///< submit this many frames, then ask the runtime to end the session (0: until it ends it)
  /// Writes frame_NNNNN_view_V.png (each view as submitted, read back from its swapchain image) and views.csv into
  /// this existing folder (the caller's StagingDirectory, so that a recording is all or nothing).
  std::optional<std::filesystem::path> recordInto;
  bool submitDepth = true;              ///< where the runtime enables XR_KHR_composition_layer_depth
  std::function<bool()> stopRequested;  ///< polled once a frame (a signal): ends the session cleanly
};

struct OpenXrPlayReport {
  std::string runtime, system, space;  ///< space: "stage" or "local"
  std::string colorFormat;             ///< e.g. "GL_SRGB8_ALPHA8"
  std::string depthFormat;             ///< empty when no depth was submitted
  int hiddenTriangles = 0;             ///< the lens's hidden area (XR_KHR_visibility_mask), both views; 0 without it
  int viewWidth = 0, viewHeight = 0;
  std::vector<std::string> states;        ///< every session state entered, in order
  double displayPeriodMs = 0.0;           ///< the runtime's predicted display period (median)
  int framesWaited = 0;                   ///< xrWaitFrame calls
  int framesSubmitted = 0;                ///< frames with a projection layer
  int framesNotRendered = 0;              ///< the runtime said shouldRender = false, or the views were not tracked
  int framesLate = 0;                     ///< submitted after their predicted display time (see lateMeasure)
  std::string lateMeasure;                ///< how lateness is measured: the runtime's clock, or the display period
  double renderMsMedian = 0.0;            ///< both views' frame time (EyeStats::frameMs), median over submitted frames
  std::map<Stage, double> stageMsMedian;  ///< per stage, both views summed, median over submitted frames
  std::string endReason;
  bool lost = false;  ///< the runtime lost the session or the instance
};

/// Runs the frame loop until the session ends; throws platform::OpenXrError, GlError or sosvr::Error on failure (a
/// lost session is not one: the report says so).
OpenXrPlayReport playOpenXr(platform::OpenXrSession& session, const platform::OpenXrInstance& instance, const GpuSosDataset& dataset,
                            const OpenXrPlayOptions& options);

/// "GL_SRGB8_ALPHA8" etc. for the formats sosvr meets in swapchain lists; "0x…" for others.
std::string glFormatName(int64_t format);

}  // namespace sosvr::gles
