#pragma once
// The size limits an image header is held to before anything is allocated for it, and the line that refuses one.
#include <string>

#include "sosvr/core/data/image_io.hpp"

namespace sosvr {

inline bool exceeds(long long width, long long height, const ImageLimits& limits) {
  return width > limits.maxSide || height > limits.maxSide || width * height > limits.maxPixels;
}

inline std::string limitText(const ImageLimits& limits) {
  return "the limit of " + std::to_string(limits.maxSide) + " per side and " + std::to_string(limits.maxPixels) + " in all";
}

inline std::string tooLarge(const std::string& name, long long width, long long height, const ImageLimits& limits) {
  return name + ": image of " + std::to_string(width) + "x" + std::to_string(height) + " pixels exceeds " + limitText(limits);
}

}  // namespace sosvr
