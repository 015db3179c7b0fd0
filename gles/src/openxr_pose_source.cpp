#include "sosvr/gles/openxr_pose_source.hpp"

#include <chrono>
#include <thread>

#include "sosvr/core/error.hpp"
#include "sosvr/gles/openxr_poses.hpp"

namespace sosvr::gles {

namespace {

constexpr auto kRunningTimeout = std::chrono::seconds(10);

}  // namespace

std::unique_ptr<OpenXrPoseSource> OpenXrPoseSource::open() {
  platform::OpenXrInstanceOptions options;
  options.applicationName = "sosvr pose source";
  options.required = {XR_MND_HEADLESS_EXTENSION_NAME, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME};
  std::unique_ptr<OpenXrPoseSource> self(new OpenXrPoseSource(platform::OpenXrInstance::create(options)));
  self->session_ = std::make_unique<platform::OpenXrSession>(self->instance_, nullptr);
  const auto start = std::chrono::steady_clock::now();
  while (!self->session_->running()) {
    if (!self->session_->pollEvents()) throw Error("the OpenXR session ended before it ran: " + self->session_->endReason());
    if (std::chrono::steady_clock::now() - start > kRunningTimeout)
      throw Error("the OpenXR session did not start within 10 s (it is " + platform::sessionStateName(self->session_->state()) + ")");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  self->origin_ = *self->session_->now();
  return self;
}

OpenXrPoseSource::OpenXrPoseSource(platform::OpenXrInstance instance) : instance_(std::move(instance)) {}

OpenXrPoseSource::~OpenXrPoseSource() {
  session_.reset();  // before the instance
}

PoseEstimate OpenXrPoseSource::estimate(double seconds) {
  if (!session_->pollEvents() || !session_->running()) return {last_, true};
  const XrTime time = origin_ + static_cast<XrTime>(seconds * 1e9);
  if (!session_->centreOnHead(time)) return {last_, true};
  const std::optional<XrPosef> head = session_->locateHead(time);
  if (!head) return {last_, true};
  last_ = poseFromXr(*head, "the head");
  return {last_, false};
}

double OpenXrPoseSource::elapsedSeconds() const { return static_cast<double>(*session_->now() - origin_) * 1e-9; }

std::string OpenXrPoseSource::description() const { return "OpenXR " + instance_.systemName() + " (" + instance_.runtimeName() + ")"; }

}  // namespace sosvr::gles
