#pragma once
// Reading a panorama image at continuous coordinates: nearest, bilinear or bicubic (Catmull-Rom), wrapping across the
// azimuth seam and clamping at the poles. The lookup shader mirrors these exactly.
#include <glm/vec3.hpp>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

/// Colour at continuous coordinates (x, y) (pixel (i, j) centred at (j + 0.5, i + 0.5)).
glm::dvec3 sampleColor(const ColorImage& image, double x, double y, LookupFilter filter);

/// The depth texel containing (x, y) (nearest), wrapping in x and clamping in y.
float nearestDepth(const DepthImage& depth, double x, double y);

/// Depth at continuous coordinates: bilinear where the 2×2 texels agree within `tolerance` (relative) and are finite,
/// so planes stay planes; the nearest texel otherwise (a depth edge must not be smeared).
double interpolatedDepth(const DepthImage& depth, double x, double y, double tolerance);

}  // namespace sosvr
