#pragma once
// A pass's programs, built on first use and kept with their uniforms located: one per variant of #define lines, so a
// knob that selects a compiled-in variant (hypothesis count, filter, closing radius) costs one compile, once, and a
// draw looks nothing up by name.
#include <map>
#include <string>
#include <vector>

#include "sosvr/gles/program.hpp"

namespace sosvr::gles {

/// `Bound` holds a Program and the Uniform<T>s of it a pass sets; it is constructed from the linked program.
template <class Bound>
class ProgramVariants {
 public:
  ProgramVariants(std::string vertexFile, std::string fragmentFile)
      : vertexFile_(std::move(vertexFile)), fragmentFile_(std::move(fragmentFile)) {}

  /// The variant for `defines`; throws GlError with the driver's log when it cannot be built, or when Bound names a
  /// uniform the shaders do not declare.
  const Bound& get(const std::vector<std::string>& defines = {}) {
    std::string key;
    for (const auto& d : defines) key += d + "|";
    auto it = variants_.find(key);
    if (it == variants_.end()) it = variants_.emplace(key, Bound(buildProgram(vertexFile_, fragmentFile_, defines))).first;
    return it->second;
  }

 private:
  std::string vertexFile_, fragmentFile_;
  std::map<std::string, Bound> variants_;
};

}  // namespace sosvr::gles
