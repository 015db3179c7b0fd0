#include "dataset_warnings.hpp"

#include <cstdio>
#include <filesystem>

namespace sosvr::app {

void warnImplausible(const SosParams& params, const std::string& where) {
  for (const std::string& line : params.plausibilityWarnings())
    std::fprintf(stderr, "sosvr: warning: %s: %s\n", where.c_str(), line.c_str());
}

SosDataset readSosDatasetWarning(const std::string& folder, SosReadTimes* times) {
  SosDataset dataset = readSosDataset(folder, times);
  warnImplausible(dataset.manifest.params, (std::filesystem::path(folder) / "sos.json").string());
  return dataset;
}

SosTexels readSosTexelsWarning(const std::string& folder) {
  SosTexels texels = readSosTexels(folder);
  warnImplausible(texels.manifest.params, (std::filesystem::path(folder) / "sos.json").string());
  return texels;
}

}  // namespace sosvr::app
