#include "sosvr/platform/xr/openxr_swapchain.hpp"

#include <utility>

#include "sosvr/platform/xr/openxr_error.hpp"

namespace sosvr::platform {

OpenXrSwapchain::OpenXrSwapchain(XrSession session, int64_t format, int width, int height, XrSwapchainUsageFlags usage)
    : width_(width), height_(height) {
  auto info = xrStruct<XrSwapchainCreateInfo>(XR_TYPE_SWAPCHAIN_CREATE_INFO);
  info.usageFlags = usage;
  info.format = format;
  info.sampleCount = 1;
  info.width = static_cast<uint32_t>(width);
  info.height = static_cast<uint32_t>(height);
  info.faceCount = 1;
  info.arraySize = 1;
  info.mipCount = 1;
  xrCheck(xrCreateSwapchain(session, &info, &swapchain_), "xrCreateSwapchain");
  const auto images = xrEnumerate(
      "xrEnumerateSwapchainImages",
      [&](uint32_t n, uint32_t* count, XrSwapchainImageOpenGLESKHR* out) {
        return xrEnumerateSwapchainImages(swapchain_, n, count, reinterpret_cast<XrSwapchainImageBaseHeader*>(out));
      },
      xrStruct<XrSwapchainImageOpenGLESKHR>(XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_ES_KHR));
  for (const auto& image : images) images_.push_back(image.image);
}

uint32_t OpenXrSwapchain::acquire() {
  auto acquireInfo = xrStruct<XrSwapchainImageAcquireInfo>(XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO);
  uint32_t index = 0;
  xrCheck(xrAcquireSwapchainImage(swapchain_, &acquireInfo, &index), "xrAcquireSwapchainImage");
  auto wait = xrStruct<XrSwapchainImageWaitInfo>(XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO);
  wait.timeout = XR_INFINITE_DURATION;
  xrCheck(xrWaitSwapchainImage(swapchain_, &wait), "xrWaitSwapchainImage");
  return index;
}

void OpenXrSwapchain::release() {
  auto releaseInfo = xrStruct<XrSwapchainImageReleaseInfo>(XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO);
  xrCheck(xrReleaseSwapchainImage(swapchain_, &releaseInfo), "xrReleaseSwapchainImage");
}

XrSwapchainSubImage OpenXrSwapchain::subImage() const {
  XrSwapchainSubImage sub{};
  sub.swapchain = swapchain_;
  sub.imageRect = {{0, 0}, {width_, height_}};
  sub.imageArrayIndex = 0;
  return sub;
}

OpenXrSwapchain::OpenXrSwapchain(OpenXrSwapchain&& other) noexcept
    : swapchain_(std::exchange(other.swapchain_, XR_NULL_HANDLE)),
      images_(std::move(other.images_)),
      width_(other.width_),
      height_(other.height_) {}

OpenXrSwapchain& OpenXrSwapchain::operator=(OpenXrSwapchain&& other) noexcept {
  if (this != &other) {
    reset();
    swapchain_ = std::exchange(other.swapchain_, XR_NULL_HANDLE);
    images_ = std::move(other.images_);
    width_ = other.width_;
    height_ = other.height_;
  }
  return *this;
}

OpenXrSwapchain::~OpenXrSwapchain() { reset(); }

void OpenXrSwapchain::reset() noexcept {
  if (swapchain_ != XR_NULL_HANDLE) xrDestroySwapchain(swapchain_);
  swapchain_ = XR_NULL_HANDLE;
  images_.clear();
}

}  // namespace sosvr::platform
