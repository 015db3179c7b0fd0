// Raw planar YUV frames (sosvr compare --yuv) and the metrics over them: the first two bytes choose a size of 1..32
// per axis, the third the layout; the rest is the frame. Only sosvr::Error; the window search stays inside any size.
#include "fuzz_target.hpp"
#include "sosvr/core/data/yuv_image.hpp"
#include "sosvr/core/metrics/view_metrics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3) return 0;
  const int width = 1 + data[0] % 32, height = 1 + data[1] % 32;
  const auto layout = data[2] % 2 ? sosvr::YuvLayout::Yuv420p : sosvr::YuvLayout::Yuv444p;
  sosvr::fuzz::expectOnlyErrors([&] {
    const sosvr::YuvImage a = sosvr::parseRawYuv(sosvr::fuzz::asBytes(data + 3, size - 3), width, height, layout, "f.yuv");
    sosvr::YuvImage b = a;
    for (auto& plane : b.planes)
      for (auto& v : plane) v = static_cast<uint8_t>(255 - v);
    sosvr::planePsnr(a, b);
    sosvr::wsPsnr(a, b);
    sosvr::ivPsnr(a, b, true);
  });
  return 0;
}
