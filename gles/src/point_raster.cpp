#include "sosvr/gles/point_raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "sosvr/gles/program.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/saved_bindings.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

PointProbe::PointProbe()
    : target_(makeRenderTarget(GL_RGBA8, kSize, kSize, "point raster probe")), program_(buildProgram("point_probe.vert", "point_probe.frag")) {
  vao_.bind();
  target_.framebuffer.bind();
  glViewport(0, 0, kSize, kSize);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program_.use();
  program_.set("uViewport", glm::vec2(kSize, kSize));
}

PointProbe::Covered PointProbe::draw(glm::vec2 position, float size) {
  const GLfloat clear[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, clear);
  program_.set("uPosition", position);
  program_.set("uSize", size);
  glDrawArrays(GL_POINTS, 0, 1);
  std::array<std::uint8_t, kSize * kSize * 4> pixels{};
  glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  Covered c;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i)
      if (pixels[static_cast<size_t>(j * kSize + i) * 4] != 0) {
        c.column = std::min(c.column, i);
        c.row = std::min(c.row, j);
        ++c.pixels;
      }
  return c;
}

namespace {

// The rule puts a one-pixel point at x into column floor(x): the step to column 8 is at x = 8. Returns where this
// driver steps, less 8, found by bisection to 1/1024 px.
float stepOffset(PointProbe& probe, bool row) {
  float lo = 7.5f, hi = 8.5f;
  for (int k = 0; k < 10; ++k) {
    const float mid = 0.5f * (lo + hi);
    const PointProbe::Covered c = probe.draw(row ? glm::vec2(8.3f, mid) : glm::vec2(mid, 8.3f), 1.0f);
    ((row ? c.row : c.column) >= 8 ? hi : lo) = mid;
  }
  const float offset = 0.5f * (lo + hi) - 8.0f;
  const float rounded = std::round(offset * 256.0f) / 256.0f;
  return std::abs(rounded) <= 1.0f / 256.0f ? 0.0f : rounded;
}

}  // namespace

glm::vec2 measurePointRasterOffset() {
  const SavedBindings saved;
  PointProbe probe;
  // A driver that covers the step's pixel early acts as if the point were further along: the splat moves its points
  // back by as much, by adding the (signed) step offset.
  return {stepOffset(probe, false), stepOffset(probe, true)};
}

}  // namespace sosvr::gles
