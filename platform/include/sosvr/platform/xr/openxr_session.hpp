#pragma once
// An OpenXR session and its life cycle (OpenXR 1.0 §9.3): events drained every frame, xrBeginSession at READY,
// xrEndSession at STOPPING, the loop ended at EXITING, LOSS_PENDING or instance loss. The world space is the STAGE
// space where the runtime offers it (LOCAL otherwise), moved so that its origin is the head's position when the
// runtime first tracks it: the SOS centre at the initial head position (DESIGN.md "OpenXR").
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sosvr/platform/xr/openxr_binding.hpp"
#include "sosvr/platform/xr/openxr_headers.hpp"
#include "sosvr/platform/xr/openxr_instance.hpp"

namespace sosvr::platform {

/// "XR_SESSION_STATE_FOCUSED" → "focused".
std::string sessionStateName(XrSessionState state);

class OpenXrSession {
 public:
  /// A session on `binding`'s GLES context (the runtime's GLES requirements are checked first), or, with no binding,
  /// a headless one (XR_MND_headless enabled on `instance`): poses without frames. Throws OpenXrError.
  OpenXrSession(const OpenXrInstance& instance, const OpenXrGlesBinding* binding);
  OpenXrSession(const OpenXrSession&) = delete;
  OpenXrSession& operator=(const OpenXrSession&) = delete;
  ~OpenXrSession();

  /// Drains the runtime's events and acts on state changes; false once the loop must end (see endReason()).
  bool pollEvents();
  XrSessionState state() const { return history_.empty() ? XR_SESSION_STATE_UNKNOWN : history_.back(); }
  /// Every state the session entered, in order (from IDLE).
  const std::vector<XrSessionState>& stateHistory() const { return history_; }
  /// Between xrBeginSession and xrEndSession: frames may be waited for and submitted.
  bool running() const { return running_; }
  /// Why the loop ended: empty while it runs; set with lost() when the runtime lost the session or the instance.
  const std::string& endReason() const { return endReason_; }
  bool lost() const { return lost_; }
  /// xrRequestExitSession while running (the runtime then goes through STOPPING to EXITING); ends at once otherwise.
  void requestExit();

  XrFrameState waitFrame();
  void beginFrame();
  /// Submits `layers` (none when nothing was rendered) for `displayTime`.
  void endFrame(XrTime displayTime, const std::vector<const XrCompositionLayerBaseHeader*>& layers);

  /// The stereo views at `time` in the world space; nothing unless both orientation and position are valid.
  std::optional<std::array<XrView, 2>> locateViews(XrTime time);
  /// The head (VIEW space) in the world space at `time`, where the runtime tracks it.
  std::optional<XrPosef> locateHead(XrTime time) const;
  /// Moves the world origin to the head's position at `time`, once; true when done (or done before).
  bool centreOnHead(XrTime time);

  XrSpace worldSpace() const { return world_; }
  XrReferenceSpaceType baseSpaceType() const { return baseType_; }  ///< STAGE or LOCAL
  XrSession handle() const { return session_; }
  /// The runtime's clock now, where XR_KHR_convert_timespec_time is enabled (CLOCK_MONOTONIC, as the runtime's).
  std::optional<XrTime> now() const;
  /// The swapchain formats the runtime takes, in its order of preference.
  std::vector<int64_t> swapchainFormats() const;
  /// View `view`'s hidden triangle mesh (XR_KHR_visibility_mask, where enabled: else empty), three vertices per
  /// triangle on the view's z = −1 plane.
  std::vector<XrVector2f> hiddenTriangles(uint32_t view) const;
  /// True once after the runtime said the visibility masks changed (XrEventDataVisibilityMaskChangedKHR).
  bool takeVisibilityMaskChange();

 private:
  void onStateChanged(XrSessionState next);

  const OpenXrInstance& instance_;
  XrSession session_ = XR_NULL_HANDLE;
  XrSpace base_ = XR_NULL_HANDLE;   // STAGE or LOCAL, as the runtime defines it
  XrSpace world_ = XR_NULL_HANDLE;  // base moved to the initial head position (base until then)
  XrSpace view_ = XR_NULL_HANDLE;
  XrReferenceSpaceType baseType_ = XR_REFERENCE_SPACE_TYPE_LOCAL;
  std::vector<XrSessionState> history_;
  bool running_ = false, ended_ = false, lost_ = false, centred_ = false, maskChanged_ = false;
  std::string endReason_;
  PFN_xrConvertTimespecTimeToTimeKHR toXrTime_ = nullptr;
  PFN_xrGetVisibilityMaskKHR visibilityMask_ = nullptr;
};

}  // namespace sosvr::platform
