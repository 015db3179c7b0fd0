#pragma once
// The sRGB transfer function (IEC 61966-2-1). 8- and 16-bit colour files are sRGB-encoded; float files are linear.
#include <cstdint>

namespace sosvr {

float srgbToLinear(float encoded);
float linearToSrgb(float linear);
/// Linear value → nearest 8-bit sRGB code (clamped to [0, 1] first): round(linearToSrgb(v) · 255), found by binary
/// search over the 255 linear values where the code steps (eight comparisons instead of a pow).
std::uint8_t linearToSrgb8(float linear);
/// 8-bit sRGB code → linear, exact for every code (a table).
float srgb8ToLinear(std::uint8_t code);

}  // namespace sosvr
