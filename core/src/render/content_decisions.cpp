#include "sosvr/core/render/content_decisions.hpp"

#include <algorithm>
#include <cstdio>

#include "sosvr/core/geometry/sos_mapping.hpp"

namespace sosvr {

namespace {

// "Most of a panorama": where over half of one is far field, the skip saves most of that panorama's splat.
constexpr double kMostOfAPanorama = 0.5;

std::string percent(double fraction) {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * fraction);
  return text;
}

}  // namespace

std::vector<ContentDecision> contentDecisions(const SceneRequirements& need) {
  std::vector<ContentDecision> out;
  const auto widest = std::max_element(need.farFraction.begin(), need.farFraction.end());
  if (*widest > kMostOfAPanorama) {
    RenderSettings withoutSkip;
    withoutSkip.skipFarField = false;
    const std::string panorama(panoramaName(kPanoramas[static_cast<size_t>(widest - need.farFraction.begin())]));
    out.push_back({"far field", percent(*widest) + " of the " + panorama + " panorama lies beyond the far field",
                   "the far-field tiles are not splatted: their pixels are looked up by direction alone", {"no far-field skip", withoutSkip, ""},
                   true});
  }
  if (need.degreesOfFreedom == 3) {
    RenderSettings one;
    one.hypotheses = 1;
    out.push_back({"3-DoF", "no parallax reaches half a pixel anywhere in the volume",
                   "three of the four panoramas: each pixel is looked up in the nearest one alone", {"hypotheses 1", one, ""}, false});
  } else if (need.degreesOfFreedom == 5) {
    RenderSettings two;
    two.hypotheses = 2;
    out.push_back({"5-DoF", "the vertical parallax stays under half a pixel (the top and bottom panoramas agree)",
                   "two of the four panoramas: each pixel is looked up in the nearest two (the planes agreeing, one vantage's pair)", {"hypotheses 2", two, ""}, false});
  }
  return out;
}

}  // namespace sosvr
