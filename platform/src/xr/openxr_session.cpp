#include "sosvr/platform/xr/openxr_session.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

#include <openxr/openxr_reflection.h>

#include "sosvr/platform/xr/openxr_error.hpp"

namespace sosvr::platform {

namespace {

constexpr XrPosef kIdentity{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.0f}};

XrSpace createReferenceSpace(XrSession session, XrReferenceSpaceType type, const XrPosef& pose) {
  auto info = xrStruct<XrReferenceSpaceCreateInfo>(XR_TYPE_REFERENCE_SPACE_CREATE_INFO);
  info.referenceSpaceType = type;
  info.poseInReferenceSpace = pose;
  XrSpace space = XR_NULL_HANDLE;
  xrCheck(xrCreateReferenceSpace(session, &info, &space), "xrCreateReferenceSpace");
  return space;
}

constexpr XrSpaceLocationFlags kTracked = XR_SPACE_LOCATION_ORIENTATION_VALID_BIT | XR_SPACE_LOCATION_POSITION_VALID_BIT;

}  // namespace

std::string sessionStateName(XrSessionState state) {
  std::string name;
  // clang-format off
  switch (state) {
#define SOSVR_XR_STATE_CASE(symbol, value) \
  case symbol:                             \
    name = #symbol;                        \
    break;
    XR_LIST_ENUM_XrSessionState(SOSVR_XR_STATE_CASE)
#undef SOSVR_XR_STATE_CASE
    default:
      return "state " + std::to_string(static_cast<int>(state));
  }
  // clang-format on
  name.erase(0, std::string_view("XR_SESSION_STATE_").size());
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

OpenXrSession::OpenXrSession(const OpenXrInstance& instance, const OpenXrGlesBinding* binding) : instance_(instance) {
  if (binding) instance.checkGlesRequirements();
  else if (!instance.enabled(XR_MND_HEADLESS_EXTENSION_NAME))
    throw OpenXrError("a session without graphics needs XR_MND_headless", XR_ERROR_VALIDATION_FAILURE);
  auto info = xrStruct<XrSessionCreateInfo>(XR_TYPE_SESSION_CREATE_INFO);
  info.next = binding ? binding->sessionChain() : nullptr;
  info.systemId = instance.system();
  xrCheck(xrCreateSession(instance.handle(), &info, &session_), "xrCreateSession");

  const auto types = xrEnumerate<XrReferenceSpaceType>(
      "xrEnumerateReferenceSpaces",
      [&](uint32_t n, uint32_t* count, XrReferenceSpaceType* out) { return xrEnumerateReferenceSpaces(session_, n, count, out); });
  if (std::find(types.begin(), types.end(), XR_REFERENCE_SPACE_TYPE_STAGE) != types.end()) baseType_ = XR_REFERENCE_SPACE_TYPE_STAGE;
  base_ = createReferenceSpace(session_, baseType_, kIdentity);
  world_ = base_;
  view_ = createReferenceSpace(session_, XR_REFERENCE_SPACE_TYPE_VIEW, kIdentity);
  if (instance.enabled(XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME))
    toXrTime_ = instance.function<PFN_xrConvertTimespecTimeToTimeKHR>("xrConvertTimespecTimeToTimeKHR");
  if (binding && instance.enabled(XR_KHR_VISIBILITY_MASK_EXTENSION_NAME))
    visibilityMask_ = instance.function<PFN_xrGetVisibilityMaskKHR>("xrGetVisibilityMaskKHR");
}

OpenXrSession::~OpenXrSession() {
  if (world_ != base_) xrDestroySpace(world_);
  if (base_ != XR_NULL_HANDLE) xrDestroySpace(base_);
  if (view_ != XR_NULL_HANDLE) xrDestroySpace(view_);
  if (session_ != XR_NULL_HANDLE) xrDestroySession(session_);
}

bool OpenXrSession::pollEvents() {
  auto event = xrStruct<XrEventDataBuffer>(XR_TYPE_EVENT_DATA_BUFFER);
  while (!ended_ && xrCheck(xrPollEvent(instance_.handle(), &event), "xrPollEvent") == XR_SUCCESS) {
    switch (event.type) {
      case XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED: {
        const auto& changed = reinterpret_cast<const XrEventDataSessionStateChanged&>(event);
        if (changed.session == session_) onStateChanged(changed.state);
        break;
      }
      case XR_TYPE_EVENT_DATA_VISIBILITY_MASK_CHANGED_KHR: maskChanged_ = true; break;
      case XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING:
        ended_ = lost_ = true;
        endReason_ = "the OpenXR runtime is about to lose the instance (XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING)";
        break;
      default:  // events lost, reference space changes, interaction profiles: nothing to act on here
        break;
    }
    event = xrStruct<XrEventDataBuffer>(XR_TYPE_EVENT_DATA_BUFFER);
  }
  return !ended_;
}

void OpenXrSession::onStateChanged(XrSessionState next) {
  history_.push_back(next);
  switch (next) {
    case XR_SESSION_STATE_READY: {
      auto begin = xrStruct<XrSessionBeginInfo>(XR_TYPE_SESSION_BEGIN_INFO);
      begin.primaryViewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
      xrCheck(xrBeginSession(session_, &begin), "xrBeginSession");
      running_ = true;
      break;
    }
    case XR_SESSION_STATE_STOPPING:
      xrCheck(xrEndSession(session_), "xrEndSession");
      running_ = false;
      break;
    case XR_SESSION_STATE_EXITING:
      ended_ = true;
      if (endReason_.empty()) endReason_ = "the session ended";
      break;
    case XR_SESSION_STATE_LOSS_PENDING:
      ended_ = lost_ = true;
      endReason_ = "the OpenXR runtime lost the session (XR_SESSION_STATE_LOSS_PENDING)";
      break;
    default: break;
  }
}

void OpenXrSession::requestExit() {
  if (running_) xrCheck(xrRequestExitSession(session_), "xrRequestExitSession");
  else ended_ = true;
  if (endReason_.empty()) endReason_ = "exit requested";
}

XrFrameState OpenXrSession::waitFrame() {
  auto wait = xrStruct<XrFrameWaitInfo>(XR_TYPE_FRAME_WAIT_INFO);
  auto state = xrStruct<XrFrameState>(XR_TYPE_FRAME_STATE);
  xrCheck(xrWaitFrame(session_, &wait, &state), "xrWaitFrame");
  return state;
}

void OpenXrSession::beginFrame() {
  auto begin = xrStruct<XrFrameBeginInfo>(XR_TYPE_FRAME_BEGIN_INFO);
  xrCheck(xrBeginFrame(session_, &begin), "xrBeginFrame");  // XR_FRAME_DISCARDED: the previous frame was dropped
}

void OpenXrSession::endFrame(XrTime displayTime, const std::vector<const XrCompositionLayerBaseHeader*>& layers) {
  auto end = xrStruct<XrFrameEndInfo>(XR_TYPE_FRAME_END_INFO);
  end.displayTime = displayTime;
  end.environmentBlendMode = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  end.layerCount = static_cast<uint32_t>(layers.size());
  end.layers = layers.empty() ? nullptr : layers.data();
  xrCheck(xrEndFrame(session_, &end), "xrEndFrame");
}

std::optional<std::array<XrView, 2>> OpenXrSession::locateViews(XrTime time) {
  auto info = xrStruct<XrViewLocateInfo>(XR_TYPE_VIEW_LOCATE_INFO);
  info.viewConfigurationType = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  info.displayTime = time;
  info.space = world_;
  auto state = xrStruct<XrViewState>(XR_TYPE_VIEW_STATE);
  std::array<XrView, 2> views{};
  views.fill(xrStruct<XrView>(XR_TYPE_VIEW));
  uint32_t count = 0;
  xrCheck(xrLocateViews(session_, &info, &state, 2, &count, views.data()), "xrLocateViews");
  if (count != 2 || (state.viewStateFlags & (XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT)) !=
                        (XR_VIEW_STATE_ORIENTATION_VALID_BIT | XR_VIEW_STATE_POSITION_VALID_BIT))
    return std::nullopt;
  return views;
}

std::optional<XrPosef> OpenXrSession::locateHead(XrTime time) const {
  auto location = xrStruct<XrSpaceLocation>(XR_TYPE_SPACE_LOCATION);
  xrCheck(xrLocateSpace(view_, world_, time, &location), "xrLocateSpace(VIEW)");
  if ((location.locationFlags & kTracked) != kTracked) return std::nullopt;
  return location.pose;
}

bool OpenXrSession::centreOnHead(XrTime time) {
  if (centred_) return true;
  auto location = xrStruct<XrSpaceLocation>(XR_TYPE_SPACE_LOCATION);
  xrCheck(xrLocateSpace(view_, base_, time, &location), "xrLocateSpace(VIEW)");
  if ((location.locationFlags & XR_SPACE_LOCATION_POSITION_VALID_BIT) == 0) return false;
  // Only the origin moves: the base space's axes (its up and its forward) stay the world's.
  world_ = createReferenceSpace(session_, baseType_, XrPosef{{0.0f, 0.0f, 0.0f, 1.0f}, location.pose.position});
  centred_ = true;
  return true;
}

std::optional<XrTime> OpenXrSession::now() const {
  if (!toXrTime_) return std::nullopt;
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  XrTime time = 0;
  xrCheck(toXrTime_(instance_.handle(), &ts, &time), "xrConvertTimespecTimeToTimeKHR");
  return time;
}

std::vector<int64_t> OpenXrSession::swapchainFormats() const {
  return xrEnumerate<int64_t>("xrEnumerateSwapchainFormats", [&](uint32_t n, uint32_t* count, int64_t* out) {
    return xrEnumerateSwapchainFormats(session_, n, count, out);
  });
}

std::vector<XrVector2f> OpenXrSession::hiddenTriangles(uint32_t view) const {
  if (!visibilityMask_) return {};
  auto mask = xrStruct<XrVisibilityMaskKHR>(XR_TYPE_VISIBILITY_MASK_KHR);
  const auto get = [&] {
    xrCheck(
        visibilityMask_(session_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, view, XR_VISIBILITY_MASK_TYPE_HIDDEN_TRIANGLE_MESH_KHR, &mask),
        "xrGetVisibilityMaskKHR");
  };
  get();  // the counts
  std::vector<XrVector2f> vertices(mask.vertexCountOutput);
  std::vector<uint32_t> indices(mask.indexCountOutput);
  mask.vertexCapacityInput = static_cast<uint32_t>(vertices.size());
  mask.vertices = vertices.data();
  mask.indexCapacityInput = static_cast<uint32_t>(indices.size());
  mask.indices = indices.data();
  get();
  std::vector<XrVector2f> triangles;
  for (size_t k = 0; k + 2 < indices.size(); k += 3)
    for (size_t corner = 0; corner < 3; ++corner) {
      const uint32_t i = indices[k + corner];
      if (i >= vertices.size()) throw OpenXrError("xrGetVisibilityMaskKHR gave an index past its vertices", XR_ERROR_RUNTIME_FAILURE);
      triangles.push_back(vertices[i]);
    }
  return triangles;
}

bool OpenXrSession::takeVisibilityMaskChange() { return std::exchange(maskChanged_, false); }

}  // namespace sosvr::platform
