#include "sosvr/core/render/hole_fill.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/vec4.hpp>

namespace sosvr {

namespace {

// One level of the pyramid. All: premultiplied rgb and weight. Background: rgb and distance, zero where empty.
struct Level {
  int w, h;
  std::vector<glm::dvec4> v;

  glm::dvec4& operator()(int x, int y) { return v[static_cast<size_t>(y) * w + x]; }
  glm::dvec4 clamped(int x, int y) const { return v[static_cast<size_t>(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)]; }
};

// A fine texel's four bilinear parents: its centre x + 0.5 sits at (x + 0.5) / 2 in coarse texels.
struct Parents {
  int x0, y0;
  double weight[4];  // (x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)
};

Parents parentsOf(int x, int y) {
  const double cx = (x + 0.5) / 2.0 - 0.5, cy = (y + 0.5) / 2.0 - 0.5;
  const int x0 = static_cast<int>(std::floor(cx)), y0 = static_cast<int>(std::floor(cy));
  const double fx = cx - x0, fy = cy - y0;
  return {x0, y0, {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy}};
}

bool onFarLayer(const glm::dvec4& v, double farthest) { return v.w > 0.0 && v.w * (1.0 + kHoleFillLayerTolerance) >= farthest; }

// Background: the weighted mean of the texels (of positive weight) on the farthest surface among them, or zero.
glm::dvec4 farLayerMean(const glm::dvec4* v, const double* weight, int count) {
  double farthest = 0.0;
  for (int i = 0; i < count; ++i)
    if (weight[i] > 0.0) farthest = std::max(farthest, v[i].w);
  glm::dvec4 sum(0.0);
  double total = 0.0;
  for (int i = 0; i < count; ++i)
    if (weight[i] > 0.0 && onFarLayer(v[i], farthest)) sum += weight[i] * v[i], total += weight[i];
  return total > 0.0 ? sum / total : glm::dvec4(0.0);
}

Level push(const Level& f, HoleFillFrom from) {
  Level c{(f.w + 1) / 2, (f.h + 1) / 2, {}};
  c.v.assign(static_cast<size_t>(c.w) * c.h, glm::dvec4(0.0));
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      glm::dvec4 children[4];
      int count = 0;
      for (int cy = 2 * y; cy < std::min(2 * y + 2, f.h); ++cy)
        for (int cx = 2 * x; cx < std::min(2 * x + 2, f.w); ++cx) children[count++] = f.v[static_cast<size_t>(cy) * f.w + cx];
      if (from == HoleFillFrom::Background) {
        constexpr double kEqual[4] = {1.0, 1.0, 1.0, 1.0};
        c(x, y) = farLayerMean(children, kEqual, count);
      } else {
        for (int i = 0; i < count; ++i) c(x, y) += children[i];
      }
    }
  return c;
}

// Pull: what an empty fine texel takes from its bilinear parents, or zero when none of them holds anything.
glm::dvec4 pull(const Level& c, int x, int y, HoleFillFrom from) {
  const Parents p = parentsOf(x, y);
  glm::dvec4 parent[4];
  for (int i = 0; i < 4; ++i) parent[i] = c.clamped(p.x0 + (i & 1), p.y0 + (i >> 1));
  if (from == HoleFillFrom::All) {
    glm::dvec4 sum(0.0);  // premultiplied, so only weighted parents contribute
    for (int i = 0; i < 4; ++i) sum += p.weight[i] * parent[i];
    return sum.w > 0.0 ? sum / sum.w * 1e-3 : glm::dvec4(0.0);  // a small weight: coarser levels never override real data
  }
  return farLayerMean(parent, p.weight, 4);
}

}  // namespace

void fillHoles(ColorImage& color, const std::vector<std::uint8_t>& holes, const DepthImage& distance, HoleFillFrom from) {
  std::vector<Level> levels;
  Level base{color.width, color.height, std::vector<glm::dvec4>(static_cast<size_t>(color.width) * color.height)};
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x) {
      const size_t i = static_cast<size_t>(y) * color.width + x;
      if (holes[i]) continue;
      const glm::dvec3 rgb(color.at(x, y));
      const double d = distance.values[i];
      if (from == HoleFillFrom::Background) {
        base.v[i] = glm::dvec4(rgb, d);
      } else {
        const double w = 1.0 + std::min(d, 100.0);
        base.v[i] = glm::dvec4(rgb * w, w);
      }
    }
  levels.push_back(std::move(base));
  while (levels.back().w > 1 || levels.back().h > 1) levels.push_back(push(levels.back(), from));
  for (size_t l = levels.size() - 1; l-- > 0;)
    for (int y = 0; y < levels[l].h; ++y)
      for (int x = 0; x < levels[l].w; ++x)
        if (levels[l](x, y).w <= 0.0) levels[l](x, y) = pull(levels[l + 1], x, y, from);
  Level& top = levels[0];
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x) {
      const glm::dvec4 v = top(x, y);
      if (!holes[static_cast<size_t>(y) * color.width + x] || v.w <= 0.0) continue;
      color.set(x, y, glm::vec3(from == HoleFillFrom::Background ? glm::dvec3(v) : glm::dvec3(v) / v.w));
    }
}

}  // namespace sosvr
