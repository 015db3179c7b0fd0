#include "sosvr/gles/stage_timer.hpp"

#include <cstdlib>
#include <string>

#include "sosvr/gles/extensions.hpp"

namespace sosvr::gles {

namespace {

bool trustTimerQueries() {
  if (!hasGlExtension("GL_EXT_disjoint_timer_query")) return false;
  if (const char* choice = std::getenv("SOSVR_TIMING")) return std::string(choice) == "queries";
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return !(renderer && std::string(renderer).find("llvmpipe") != std::string::npos);
}

}  // namespace

StageTimer::StageTimer() : timerQueries_(trustTimerQueries()) {}

void StageTimer::begin(const std::string& stage) {
  Interval interval{stage, Query{NoCreate}, 0.0};
  if (timerQueries_) {
    if (pool_.empty()) pool_.emplace_back();
    interval.query = std::move(pool_.back());
    pool_.pop_back();
    interval.query.begin(GL_TIME_ELAPSED_EXT);
  } else {
    glFinish();
    started_ = std::chrono::steady_clock::now();
  }
  intervals_.push_back(std::move(interval));
}

void StageTimer::end() {
  if (timerQueries_) {
    intervals_.back().query.end();
  } else {
    glFinish();
    intervals_.back().wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
  }
}

std::map<std::string, double> StageTimer::collect() {
  std::map<std::string, double> ms;
  if (timerQueries_) glFinish();
  GLint disjoint = 0;
  if (timerQueries_) glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);
  for (auto& interval : intervals_) {
    double value = interval.wallMs;
    if (timerQueries_) {
      value = static_cast<double>(interval.query.waitResult()) / 1e6;
      pool_.push_back(std::move(interval.query));
    }
    ms[interval.stage] += value;
  }
  intervals_.clear();
  // A disjoint event (frequency change, context switch) makes the numbers meaningless; say so with NaN-free zeros.
  if (disjoint) for (auto& [stage, value] : ms) value = 0.0;
  return ms;
}

}  // namespace sosvr::gles
