#include "head_source.hpp"

#include "sosvr/core/error.hpp"
#ifdef SOSVR_HAVE_OPENXR
#include "sosvr/gles/openxr_pose_source.hpp"
#endif

namespace sosvr::app {

bool isHeadSourceSpec(const std::string& spec) {
  return spec == "openxr" || spec.starts_with("replay:") || spec == "device" || spec.starts_with("device:");
}

HeadSource openHeadSource(const std::string& spec, const hmd::HmdSourceOptions& options) {
  HeadSource head;
  if (spec == "openxr") {
#ifdef SOSVR_HAVE_OPENXR
    auto source = gles::OpenXrPoseSource::open();
    gles::OpenXrPoseSource* raw = source.get();
    head.description = raw->description();
    head.now = [raw] { return raw->elapsedSeconds(); };  // the runtime's clock: a live head
    head.poses = std::move(source);
    return head;
#else
    throw Error("openxr: this sosvr was built without the OpenXR loader (install libopenxr-dev and rebuild)");
#endif
  }
  auto source = hmd::HmdPoseSource::open(spec, options);
  hmd::HmdPoseSource* raw = source.get();
  head.description = raw->description();
  if (spec.starts_with("replay:")) head.replaySeconds = raw->durationSeconds();
  else head.now = [raw] { return raw->elapsedSeconds(); };
  head.poses = std::move(source);
  return head;
}

}  // namespace sosvr::app
