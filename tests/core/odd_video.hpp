#pragma once
// Video files that sosvr's own writer never makes, for the reader's refusals: another pixel format, or timestamps off
// a constant frame-rate grid. Written with FFV1 (lossless, intra-only) straight through libavformat.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sosvr::test {

struct OddVideo {
  std::string pixelFormat = "gray16le";     ///< FFmpeg's name: "yuv444p", "gray16le", …
  int width = 32, height = 16;
  int fps = 30;                             ///< the stream's declared (average) rate
  std::vector<std::int64_t> timestampsMs;   ///< each frame's presentation time, milliseconds
};

/// Writes `video` into `path` (Matroska); throws std::runtime_error when FFmpeg refuses.
void writeOddVideo(const std::filesystem::path& path, const OddVideo& video);

}  // namespace sosvr::test
