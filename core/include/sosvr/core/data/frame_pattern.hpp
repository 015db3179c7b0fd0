#pragma once
// File names of a sequence's frames: a printf-style pattern with one frame number, "top_left_%05d.png" (as FFmpeg's
// image2 demuxer and Blender write them). Pure functions over text.
#include <cstdint>
#include <string>
#include <string_view>

namespace sosvr {

/// Throws sosvr::Error naming the pattern unless it holds exactly one "%d" or "%0Nd" (N from 1 to 9); "%%" is a
/// literal percent sign, and any other "%" is refused.
void validateFramePattern(std::string_view pattern);
/// In a sequence, a file name with no '%' at all names a video stream (read through FFmpeg) instead of a pattern.
bool isVideoStreamName(std::string_view name);
/// The pattern with its placeholder replaced by `number` (zero-padded to N digits for "%0Nd"; number ≥ 0).
std::string framePatternName(std::string_view pattern, std::int64_t number);

}  // namespace sosvr
