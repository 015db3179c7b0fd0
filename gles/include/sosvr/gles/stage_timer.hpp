#pragma once
// Per-stage GPU time: EXT_disjoint_timer_query where present and trustworthy (GL_TIME_ELAPSED_EXT, no stall until
// collect()), else glFinish-bounded wall time around each stage. llvmpipe lists the extension, but its queries miss
// rasterization deferred past the end of the query (measured: 0.5 ms reported for a 75 ms pass), so on llvmpipe the
// stages are bounded by glFinish instead; SOSVR_TIMING=queries or =finish overrides the choice.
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
  /// "timer queries" or "glFinish-bounded".
  const char* method() const { return timerQueries_ ? "timer queries" : "glFinish-bounded"; }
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
