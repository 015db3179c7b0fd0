#pragma once
// Lines of text on a dark panel, drawn on the CPU with the rating screen's text path (OpenImageIO and Debian's
// DejaVu Sans): a viewer's readout and key list.
#include <string>
#include <vector>

#include "sosvr/core/data/image.hpp"

namespace sosvr {

/// A panel `width` wide, as tall as the lines need at `fontSize` pixels (linear RGB). Throws sosvr::Error for a size
/// under 8 pixels, a width under 16, or a font that cannot be drawn.
ColorImage drawTextPanel(const std::vector<std::string>& lines, int width, int fontSize);

}  // namespace sosvr
