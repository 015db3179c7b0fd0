#include "sosvr/core/metrics/view_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

constexpr double kPeak = 255.0;
constexpr int kSearchRadius = 2;                  // the 5×5 window of corresponding-pixel search
constexpr std::array<int, 3> kPlaneWeights = {4, 1, 1};  // search cost and averaging, Y:Cb:Cr

void requireSameSize(const YuvImage& a, const YuvImage& b) {
  if (a.width != b.width || a.height != b.height || a.width < 1 || a.height < 1)
    throw Error("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                std::to_string(b.width) + "x" + std::to_string(b.height));
}

// Neumaier's compensated sum, as the reference tool sums weighted rows.
class CompensatedSum {
 public:
  void add(double v) {
    const double t = sum_ + v;
    compensation_ += std::abs(sum_) >= std::abs(v) ? (sum_ - t) + v : (v - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0, compensation_ = 0.0;
};

// Row j's weight for an equirectangular image of `height` rows over 180°.
double rowWeight(int j, int height) { return std::cos((j + 0.5 - height / 2.0) * std::numbers::pi / height); }

double psnrOf(double sse, double pixels) { return 10.0 * std::log10(pixels * kPeak * kPeak / (sse > 0.0 ? sse : 1.0)); }

// Squared error of each row of one plane.
std::vector<double> rowErrors(const YuvImage& a, const YuvImage& b, int plane) {
  std::vector<double> rows(static_cast<size_t>(a.height), 0.0);
  for (int y = 0; y < a.height; ++y) {
    std::int64_t sse = 0;
    for (int x = 0; x < a.width; ++x) {
      const int d = a.at(plane, x, y) - b.at(plane, x, y);
      sse += d * d;
    }
    rows[static_cast<size_t>(y)] = static_cast<double>(sse);
  }
  return rows;
}

// One direction of IV-PSNR: every pixel of `from`, offset by `shift`, matched to the closest pixel of `to` within the
// window (first strict minimum in scan order; edges repeated); per-plane squared errors of the winners, by row.
std::array<std::vector<double>, 3> correspondingErrors(const YuvImage& from, const YuvImage& to, const std::array<int, 3>& shift,
                                                       const std::vector<std::uint8_t>* mask) {
  std::array<std::vector<double>, 3> rows;
  for (auto& r : rows) r.assign(static_cast<size_t>(from.height), 0.0);
  for (int y = 0; y < from.height; ++y) {
    std::array<std::int64_t, 3> sse{0, 0, 0};
    for (int x = 0; x < from.width; ++x) {
      if (mask && !(*mask)[static_cast<size_t>(y) * from.width + x]) continue;
      std::array<int, 3> v{};
      for (int p = 0; p < 3; ++p) v[static_cast<size_t>(p)] = from.at(p, x, y) + shift[static_cast<size_t>(p)];
      int best = -1;
      std::array<int, 3> winner{};
      for (int dy = -kSearchRadius; dy <= kSearchRadius; ++dy) {
        const int qy = std::clamp(y + dy, 0, to.height - 1);
        for (int dx = -kSearchRadius; dx <= kSearchRadius; ++dx) {
          const int qx = std::clamp(x + dx, 0, to.width - 1);
          std::array<int, 3> d2{};
          int cost = 0;
          for (int p = 0; p < 3; ++p) {
            const int d = v[static_cast<size_t>(p)] - to.at(p, qx, qy);
            d2[static_cast<size_t>(p)] = d * d;
            cost += kPlaneWeights[static_cast<size_t>(p)] * d * d;
          }
          if (best < 0 || cost < best) best = cost, winner = d2;
        }
      }
      for (size_t p = 0; p < 3; ++p) sse[p] += winner[p];
    }
    for (size_t p = 0; p < 3; ++p) rows[p][static_cast<size_t>(y)] = static_cast<double>(sse[p]);
  }
  return rows;
}

double directionScore(const std::array<std::vector<double>, 3>& rows, double pixels, int height, bool erp) {
  double score = 0.0;
  for (size_t p = 0; p < 3; ++p) {
    CompensatedSum sse;
    for (int j = 0; j < height; ++j) sse.add(rows[p][static_cast<size_t>(j)] * (erp ? rowWeight(j, height) : 1.0));
    score += kPlaneWeights[p] * psnrOf(sse.value(), pixels);
  }
  return score / 6.0;
}

// The mean shift over the pixels `mask` keeps (all without one), rounded ties to even and clipped to ±1% of 255.
std::array<int, 3> maskedColorShift(const YuvImage& reference, const YuvImage& test, const std::vector<std::uint8_t>* mask) {
  const int limit = static_cast<int>(std::lround(0.01 * kPeak));
  std::array<int, 3> shift{};
  for (size_t p = 0; p < 3; ++p) {
    std::int64_t sum = 0, count = 0;
    for (size_t i = 0; i < reference.planes[p].size(); ++i) {
      if (mask && !(*mask)[i]) continue;
      sum += test.planes[p][i] - reference.planes[p][i];
      ++count;
    }
    const double mean = count > 0 ? static_cast<double>(sum) / static_cast<double>(count) : 0.0;
    shift[p] = std::clamp(static_cast<int>(std::nearbyint(mean)), -limit, limit);  // the FPU's rounding: ties to even
  }
  return shift;
}

}  // namespace

PlaneScores planePsnr(const YuvImage& reference, const YuvImage& test) {
  requireSameSize(reference, test);
  std::array<double, 3> out{};
  for (int p = 0; p < 3; ++p) {
    double sse = 0.0;
    for (double row : rowErrors(reference, test, p)) sse += row;  // exact: integers far below 2^53
    out[static_cast<size_t>(p)] = psnrOf(sse, static_cast<double>(reference.width) * reference.height);
  }
  return {out[0], out[1], out[2]};
}

PlaneScores wsPsnr(const YuvImage& reference, const YuvImage& test) {
  requireSameSize(reference, test);
  const int h = reference.height;
  CompensatedSum weights;
  for (int j = 0; j < h; ++j) weights.add(rowWeight(j, h));
  std::array<double, 3> out{};
  for (int p = 0; p < 3; ++p) {
    const std::vector<double> rows = rowErrors(reference, test, p);
    CompensatedSum sse;
    for (int j = 0; j < h; ++j) sse.add(rows[static_cast<size_t>(j)] * rowWeight(j, h));
    out[static_cast<size_t>(p)] = psnrOf(sse.value() * h / weights.value(), static_cast<double>(reference.width) * h);
  }
  return {out[0], out[1], out[2]};
}

std::array<int, 3> globalColorShift(const YuvImage& reference, const YuvImage& test) {
  requireSameSize(reference, test);
  return maskedColorShift(reference, test, nullptr);
}

double ivPsnr(const YuvImage& reference, const YuvImage& test, bool erp, const std::vector<std::uint8_t>* mask) {
  requireSameSize(reference, test);
  if (mask && mask->size() != static_cast<size_t>(reference.width) * reference.height) throw Error("IV-PSNR: the mask is not the images' size");
  const std::array<int, 3> g = maskedColorShift(reference, test, mask);
  const std::array<int, 3> minusG = {-g[0], -g[1], -g[2]};
  const double pixels = mask ? static_cast<double>(std::count(mask->begin(), mask->end(), std::uint8_t{1}))
                             : static_cast<double>(reference.width) * reference.height;
  const double r2t = directionScore(correspondingErrors(reference, test, g, mask), pixels, reference.height, erp);
  const double t2r = directionScore(correspondingErrors(test, reference, minusG, mask), pixels, reference.height, erp);
  return std::min(r2t, t2r);
}

}  // namespace sosvr
