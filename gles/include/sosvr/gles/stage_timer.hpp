#pragma once
// Per-stage GPU time: EXT_disjoint_timer_query where present (GL_TIME_ELAPSED_EXT, no stall until collect()), else
// glFinish-bounded wall time around each stage.
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "sosvr/gles/query.hpp"

namespace sosvr::gles {

class StageTimer {
 public:
  StageTimer();
  bool usesTimerQueries() const { return timerQueries_; }
  /// Starts timing `stage`; stages may repeat (their times add up) but not nest.
  void begin(const std::string& stage);
  void end();
  /// Milliseconds per stage since the last collect(); waits for the GPU.
  std::map<std::string, double> collect();

 private:
  struct Interval {
    std::string stage;
    Query query{NoCreate};
    double wallMs = 0.0;
  };
  bool timerQueries_ = false;
  std::vector<Interval> intervals_;
  std::vector<Query> pool_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace sosvr::gles
