#pragma once
// One OpenXR swapchain with GLES images (XR_KHR_opengl_es_enable), move-only: acquire and wait for the next image,
// render into its GL texture name, release it before xrEndFrame.
#include <cstdint>
#include <vector>

#include "sosvr/platform/xr/openxr_headers.hpp"

namespace sosvr::platform {

class OpenXrSwapchain {
 public:
  OpenXrSwapchain() = default;  ///< the empty state
  /// A single-sample, one-layer swapchain of `format` (a GL internal format the runtime listed); throws OpenXrError.
  OpenXrSwapchain(XrSession session, int64_t format, int width, int height, XrSwapchainUsageFlags usage);
  OpenXrSwapchain(const OpenXrSwapchain&) = delete;
  OpenXrSwapchain& operator=(const OpenXrSwapchain&) = delete;
  OpenXrSwapchain(OpenXrSwapchain&& other) noexcept;
  OpenXrSwapchain& operator=(OpenXrSwapchain&& other) noexcept;
  ~OpenXrSwapchain();

  /// Acquires the next image and waits until the runtime lets it be written; returns its index in images().
  uint32_t acquire();
  void release();

  XrSwapchain handle() const { return swapchain_; }
  const std::vector<uint32_t>& images() const { return images_; }  ///< GL texture names, owned by the runtime
  int width() const { return width_; }
  int height() const { return height_; }
  /// The whole image, for a composition layer's subImage.
  XrSwapchainSubImage subImage() const;

 private:
  void reset() noexcept;

  XrSwapchain swapchain_ = XR_NULL_HANDLE;
  std::vector<uint32_t> images_;
  int width_ = 0, height_ = 0;
};

}  // namespace sosvr::platform
