// Cost of the quality metrics at the eye size (1344×1600): sosvr eval and bench compute both for every view.
#include <random>

#include <benchmark/benchmark.h>

#include "sosvr/core/metrics/metrics.hpp"

namespace {

sosvr::ColorImage noise(unsigned seed) {
  sosvr::ColorImage image(1344, 1600);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : image.rgb) v = unit(rng);
  return image;
}

void BM_Psnr(benchmark::State& state) {
  const auto a = noise(1), b = noise(2);
  for (auto _ : state) benchmark::DoNotOptimize(sosvr::psnr(a, b));
}
BENCHMARK(BM_Psnr)->Unit(benchmark::kMillisecond);

void BM_Ssim(benchmark::State& state) {
  const auto a = noise(1), b = noise(2);
  for (auto _ : state) benchmark::DoNotOptimize(sosvr::ssim(a, b));
}
BENCHMARK(BM_Ssim)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
