#include "sosvr/gles/program_cache.hpp"

namespace sosvr::gles {

const Program& ProgramCache::get(const std::string& vertexFile, const std::string& fragmentFile,
                                 const std::vector<std::string>& defines) {
  std::string key = vertexFile + "|" + fragmentFile;
  for (const auto& d : defines) key += "|" + d;
  auto it = programs_.find(key);
  if (it == programs_.end()) it = programs_.emplace(key, buildProgram(vertexFile, fragmentFile, defines)).first;
  return it->second;
}

}  // namespace sosvr::gles
