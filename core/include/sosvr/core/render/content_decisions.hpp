#pragma once
// What a dataset's content lets the renderer skip (`sosvr analyze`), decided from its requirements: where the far
// field covers most of a panorama, its tiles are resolved by direction alone instead of splatted (the far-field
// skip, on by default); where the content needs only 3-DoF or 5-DoF at the eye's resolution, panoramas that agree
// need not all be looked up (fewer hypotheses). Each decision names the setting whose measurement shows it.
#include <string>
#include <vector>

#include "sosvr/core/render/knob_sweep.hpp"
#include "sosvr/core/render/scene_requirements.hpp"

namespace sosvr {

struct ContentDecision {
  std::string name;     ///< "far field", "3-DoF", "5-DoF"
  std::string because;  ///< what in the content decides it
  std::string skips;    ///< what the renderer then skips
  /// The setting measured beside the paper default: the one that skips (fewer hypotheses), or, where the default
  /// already skips (the far field), the one that does not, so that the skip's saving is measured.
  KnobPoint measured;
  bool defaultSkips = false;  ///< the paper default already skips it (`measured` is the default without the skip)
};

/// A far field over half of any panorama, and content needing under 6-DoF; none for 6-DoF content with little far field.
std::vector<ContentDecision> contentDecisions(const SceneRequirements& need);

}  // namespace sosvr
