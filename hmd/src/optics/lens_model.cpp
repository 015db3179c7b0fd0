#include "sosvr/hmd/optics/lens_model.hpp"

#include <cmath>
#include <functional>

namespace sosvr::hmd {

namespace {

double panotoolsForward(const std::array<double, 4>& k, double r) { return r * (k[3] + r * (k[2] + r * (k[1] + r * k[0]))); }
double panotoolsSlope(const std::array<double, 4>& k, double r) { return k[3] + r * (2 * k[2] + r * (3 * k[1] + r * 4 * k[0])); }
double cardboardForward(const std::array<double, 2>& k, double r) {
  const double r2 = r * r;
  return r * (1.0 + r2 * (k[0] + r2 * k[1]));
}
double cardboardSlope(const std::array<double, 2>& k, double r) {
  const double r2 = r * r;
  return 1.0 + r2 * (3 * k[0] + r2 * 5 * k[1]);
}

// Solves f(x) = y for x ≥ 0 with f increasing from f(0) = 0: Newton steps, falling back to bisection whenever a step
// leaves the bracket, to 1e-13 relative.
double solveIncreasing(const std::function<double(double)>& f, const std::function<double(double)>& slope, double y) {
  if (y <= 0.0) return 0.0;
  double lo = 0.0, hi = std::max(y, 1e-6);
  for (int i = 0; i < 200 && f(hi) < y; ++i) hi *= 2.0;
  double x = y;
  if (x >= hi) x = 0.5 * (lo + hi);
  for (int i = 0; i < 100; ++i) {
    const double fx = f(x) - y;
    if (std::abs(fx) <= 1e-13 * y) break;
    if (fx < 0.0) lo = x;
    else hi = x;
    const double d = slope(x);
    double next = d > 0.0 ? x - fx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    x = next;
  }
  return x;
}

}  // namespace

double LensModel::undistortedRadius(double rd) const {
  if (kind == LensModelKind::Panotools) return panotoolsForward(panotools, rd);
  return solveIncreasing([this](double r) { return cardboardForward(cardboard, r); },
                         [this](double r) { return cardboardSlope(cardboard, r); }, rd);
}

double LensModel::distortedRadius(double ru) const {
  if (kind == LensModelKind::Cardboard) return cardboardForward(cardboard, ru);
  return solveIncreasing([this](double r) { return panotoolsForward(panotools, r); },
                         [this](double r) { return panotoolsSlope(panotools, r); }, ru);
}

bool LensModel::monotonicUpTo(double maxRadius) const {
  for (int i = 0; i <= 1000; ++i) {
    const double r = maxRadius * i / 1000.0;
    const double slope = kind == LensModelKind::Panotools ? panotoolsSlope(panotools, r) : cardboardSlope(cardboard, r);
    if (slope <= 0.0) return false;
  }
  return true;
}

}  // namespace sosvr::hmd
