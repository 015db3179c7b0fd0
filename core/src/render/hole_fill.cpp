#include "sosvr/core/render/hole_fill.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/vec4.hpp>

namespace sosvr {

void fillHoles(ColorImage& color, const std::vector<std::uint8_t>& holes, const DepthImage& distance) {
  struct Level {
    int w, h;
    std::vector<glm::dvec4> v;  // premultiplied rgb, weight
  };
  std::vector<Level> levels;
  Level base{color.width, color.height, std::vector<glm::dvec4>(static_cast<size_t>(color.width) * color.height)};
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x) {
      const size_t i = static_cast<size_t>(y) * color.width + x;
      const double w = holes[i] ? 0.0 : 1.0 + std::min<double>(distance.values[i], 100.0);
      base.v[i] = glm::dvec4(glm::dvec3(color.at(x, y)) * w, w);
    }
  levels.push_back(std::move(base));
  while (levels.back().w > 1 || levels.back().h > 1) {
    const Level& f = levels.back();
    Level c{(f.w + 1) / 2, (f.h + 1) / 2, {}};
    c.v.assign(static_cast<size_t>(c.w) * c.h, glm::dvec4(0.0));
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) c.v[static_cast<size_t>(y / 2) * c.w + x / 2] += f.v[static_cast<size_t>(y) * f.w + x];
    levels.push_back(std::move(c));
  }
  for (size_t l = levels.size() - 1; l-- > 0;) {
    Level& f = levels[l];
    const Level& c = levels[l + 1];
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) {
        glm::dvec4& v = f.v[static_cast<size_t>(y) * f.w + x];
        if (v.w > 0.0) continue;
        // Bilinear in premultiplied form: the fine centre (x + 0.5) is at (x + 0.5)/2 in coarse texels.
        const double cx = (x + 0.5) / 2.0 - 0.5, cy = (y + 0.5) / 2.0 - 0.5;
        const int x0 = static_cast<int>(std::floor(cx)), y0 = static_cast<int>(std::floor(cy));
        const double fx = cx - x0, fy = cy - y0;
        auto at = [&](int px, int py) { return c.v[static_cast<size_t>(std::clamp(py, 0, c.h - 1)) * c.w + std::clamp(px, 0, c.w - 1)]; };
        const glm::dvec4 p = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
        if (p.w > 0.0) v = p / p.w * 1e-3;  // a small weight: coarser levels never override real data
      }
  }
  const Level& top = levels[0];
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x) {
      const size_t i = static_cast<size_t>(y) * color.width + x;
      if (holes[i] && top.v[i].w > 0.0) color.set(x, y, glm::vec3(glm::dvec3(top.v[i]) / top.v[i].w));
    }
}

}  // namespace sosvr
