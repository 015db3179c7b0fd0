#pragma once
// `sosvr selftest`: the conformance check an integrator runs on a device, without the source tree or ctest. It checks
// the capabilities `probe` checks, the driver behaviours the renderer relies on that can be checked at run time
// (docs/portability.md), and renders every built-in scene through the passes and knob classes against the
// double-precision CPU reference and ray-traced truth at the suite's own bounds (conformance_bounds.hpp).
#include <functional>
#include <string>
#include <vector>

namespace sosvr::gles {

struct SelfTestCheck {
  std::string group;   ///< capability, behaviour, reference or truth
  std::string name;    ///< what was checked
  bool pass = false;
  std::string figure;  ///< what was measured
  std::string bound;   ///< what it is held to
};

struct SelfTestReport {
  std::string renderer, version;  ///< GL_RENDERER, GL_VERSION
  std::vector<SelfTestCheck> checks;
  double seconds = 0.0;
  int failed() const;
};

/// Runs every check with the current context, calling `onCheck` as each completes (for a line per check while the
/// rest run). A check that throws (a shader that does not compile, a driver error) fails with the error as its figure.
/// `scenes`, when not empty, limits the scene checks to those built-in scenes (the capability and behaviour checks
/// always run).
SelfTestReport runSelfTest(const std::function<void(const SelfTestCheck&)>& onCheck = {}, const std::vector<std::string>& scenes = {});

}  // namespace sosvr::gles
