#pragma once
// Programs built on first use and kept, keyed by their files and #define variant lines, so a knob that selects a
// compiled-in variant (hypothesis count, filter, closing radius) costs one compile, once.
#include <map>
#include <string>
#include <vector>

#include "sosvr/gles/program.hpp"

namespace sosvr::gles {

class ProgramCache {
 public:
  /// The program for these files and defines; throws GlError with the driver's log when it cannot be built.
  const Program& get(const std::string& vertexFile, const std::string& fragmentFile, const std::vector<std::string>& defines = {});

 private:
  std::map<std::string, Program> programs_;
};

}  // namespace sosvr::gles
