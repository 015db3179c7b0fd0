#pragma once
// Y'CbCr ↔ R'G'B' for video colour: the matrix and range a stream is tagged with, 4:2:0 chroma at its siting. One
// affine map (yuvToRgb) serves the CPU (reading a frame as a still) and the GPU (the playback upload's shader), so
// both convert identically; the encoder's inverse averages chroma over each 2×2 block (centre siting). R'G'B' is
// sRGB-encoded (the transfer sosvr's colour carries); linearisation happens after the matrix.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace sosvr {

enum class YuvMatrix { Bt601, Bt709, Bt2020 };
enum class YuvRange { Limited, Full };
/// Where a 4:2:0 chroma sample sits relative to its 2×2 luma block.
enum class ChromaSiting {
  Left,     ///< horizontally on the left luma column, vertically between the rows (H.264's and MPEG-2's default)
  Center,   ///< in the block's middle (JPEG, and what sosvr's encoder writes)
  TopLeft,  ///< on the top-left luma sample
};

struct YuvColour {
  YuvMatrix matrix = YuvMatrix::Bt709;
  YuvRange range = YuvRange::Limited;
  ChromaSiting siting = ChromaSiting::Center;
};

std::string yuvColourText(const YuvColour& colour);  ///< "bt709 limited, centre chroma"

/// (Y', Cb, Cr, 1), each 8-bit code divided by 255 (what an R8 texture returns), to (R', G', B', 1) in [0, 1]
/// before clamping.
glm::dmat4 yuvToRgb(const YuvColour& colour);
/// The inverse: (R', G', B', 1) to (Y', Cb, Cr, 1) as codes / 255, unrounded.
glm::dmat4 rgbToYuv(const YuvColour& colour);

/// Chroma sample coordinate (in chroma samples, sample i at i) of luma pixel x along one axis: luma pixel centres at
/// x + 0.5, chroma sample i's centre at 2i + offset, offset 1 (centred) or 0.5 (co-sited with the first luma sample).
double chromaCoordinate(int x, double sitingOffset);
double horizontalSitingOffset(ChromaSiting siting);
double verticalSitingOffset(ChromaSiting siting);

/// Interleaved 8-bit R'G'B' (3 per pixel, W×H) to Y', Cb, Cr planes 4:2:0 (chroma ⌈W/2⌉×⌈H/2⌉, each the mean of the
/// block's pixels' chroma: centre siting), rounded to the nearest code and clamped to the range's codes.
void rgb8ToYuv420(std::span<const std::uint8_t> rgb, int width, int height, const YuvColour& colour,
                  std::array<std::vector<std::uint8_t>, 3>& planes);

/// 4:2:0 planes to R'G'B' in [0, 1] (3 floats per pixel): chroma bilinearly interpolated at each luma pixel from its
/// siting, clamped at the borders, as GL_LINEAR with GL_CLAMP_TO_EDGE samples it.
std::vector<float> yuv420ToRgb(const std::array<std::vector<std::uint8_t>, 3>& planes, int width, int height, const YuvColour& colour);

}  // namespace sosvr
