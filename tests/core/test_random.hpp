#pragma once
// Seeded random inputs for the geometry tests: every run sees the same cases.
#include <cmath>
#include <numbers>
#include <random>

namespace sosvr::test {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  /// Log-uniform in [lo, hi]: depths from centimetres to kilometres get equal attention.
  double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace sosvr::test
