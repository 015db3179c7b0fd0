#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal (logs and CI stay clean).
#include <string>

namespace sosvr::app {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Redraws at `fraction` ∈ [0, 1] (throttled to whole percents).
  void update(double fraction);

 private:
  std::string label_;
  bool enabled_;
  int lastPercent_ = -1;
};

}  // namespace sosvr::app
