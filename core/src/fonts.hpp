#pragma once
// The font text is drawn with (plots in PNG, the rating screen): Debian's fonts-dejavu-core, installed by setup.sh.
namespace sosvr {

inline constexpr const char* kSansFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

}  // namespace sosvr
