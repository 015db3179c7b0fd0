#include "sosvr/gles/eye_stats.hpp"

namespace sosvr::gles {

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Splat: return "splat";
    case Stage::Closing: return "closing";
    case Stage::Merge: return "merge";
    case Stage::HoleFill: return "holefill";
    case Stage::Resolve: return "resolve";
  }
  return "?";
}

StageWork& StageWork::operator+=(const StageWork& other) {
  fragments += other.fragments;
  draws += other.draws;
  bytesWritten += other.bytesWritten;
  bytesRead += other.bytesRead;
  vertices += other.vertices;
  points += other.points;
  return *this;
}

StageWork drawWork(std::uint64_t fragments, std::uint64_t bytesOut, std::uint64_t bytesIn) {
  return {fragments, 1, fragments * bytesOut, fragments * bytesIn, 3, 0};  // one full-screen triangle
}

double EyeStats::frameMs() const {
  if (!stagesAttributed) return wallMs;
  double total = 0.0;
  for (const auto& [stage, ms] : stageMs) total += ms;
  return total;
}

double EyeStats::stageMsOf(Stage stage) const {
  const auto it = stageMs.find(stage);
  return it == stageMs.end() ? 0.0 : it->second;
}

}  // namespace sosvr::gles
