#include "sosvr/gles/point_checks.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/point_draw.hpp"
#include "sosvr/gles/point_raster.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/saved_bindings.hpp"

namespace sosvr::gles {

namespace {

constexpr int kIdWidth = 256;  // 65536 slots

// The ids the target holds against the ids drawn: a slot should hold its id + 1.
std::uint64_t wrongIds(std::uint64_t first, std::uint64_t count) {
  std::vector<GLuint> pixels(static_cast<size_t>(kIdWidth) * kIdWidth * 4);
  glReadPixels(0, 0, kIdWidth, kIdWidth, GL_RGBA_INTEGER, GL_UNSIGNED_INT, pixels.data());
  std::uint64_t wrong = 0;
  for (std::uint64_t slot = 0; slot < count; ++slot) wrong += pixels[slot * 4] != first + slot + 1;
  return wrong;
}

}  // namespace

std::uint64_t checkPointIds(std::uint64_t first, std::uint64_t count) {
  if (count > static_cast<std::uint64_t>(kIdWidth) * kIdWidth) throw std::invalid_argument("checkPointIds: more ids than slots");
  const SavedBindings saved;
  const RenderTarget target = makeRenderTarget(GL_R32UI, kIdWidth, kIdWidth, "point id check");
  const Program program = buildProgram("point_id_check.vert", "point_id_check.frag");
  const Uniform<int> pointBase(program, "uPointBase");
  VertexArray vao;
  vao.bind();
  target.framebuffer.bind();
  glViewport(0, 0, kIdWidth, kIdWidth);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program.use();
  program.set("uFirst", static_cast<int>(first));
  program.set("uWidth", kIdWidth);
  const GLuint zero[4] = {0, 0, 0, 0};

  glClearBufferuiv(GL_COLOR, 0, zero);
  drawPointIds(pointBase, first, count);
  std::uint64_t wrong = wrongIds(first, count);

  std::vector<GLuint> ids(count);
  std::iota(ids.begin(), ids.end(), static_cast<GLuint>(first));
  Buffer indices;
  indices.setData(GL_ELEMENT_ARRAY_BUFFER, std::as_bytes(std::span<const GLuint>(ids)));
  glClearBufferuiv(GL_COLOR, 0, zero);
  usePointIndices(pointBase);
  glDrawElements(GL_POINTS, static_cast<GLsizei>(count), GL_UNSIGNED_INT, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  wrong += wrongIds(first, count);
  return wrong;
}

int countMisplacedPoints(glm::vec2 offset, int perSize) {
  const SavedBindings saved;
  PointProbe probe;
  unsigned state = 12345u;
  auto next = [&state] {  // a linear congruential generator: the same positions on every machine
    state = state * 1664525u + 1013904223u;
    return 4.0 + 8.0 * (state >> 8) / double(1u << 24);
  };
  // Pixel i is covered when x - s/2 <= i + 1/2 <= x + s/2: the first is ceil(x - s/2 - 1/2), and it is a tie when
  // that edge is (nearly) an integer, where the rule leaves the edge open.
  auto edge = [](double centre, int size) { return centre - size / 2.0 - 0.5; };
  auto nearTie = [&](double centre, int size) { return std::abs(edge(centre, size) - std::round(edge(centre, size))) < 1.0 / 64.0; };
  int misplaced = 0;
  for (int size = 1; size <= 5; ++size)
    for (int drawn = 0; drawn < perSize;) {
      const double x = next(), y = next();
      if (nearTie(x, size) || nearTie(y, size)) continue;
      ++drawn;
      const PointProbe::Covered c = probe.draw(glm::vec2(static_cast<float>(x), static_cast<float>(y)) + offset, static_cast<float>(size));
      misplaced += c.column != static_cast<int>(std::ceil(edge(x, size))) || c.row != static_cast<int>(std::ceil(edge(y, size))) ||
                   c.pixels != size * size;
    }
  return misplaced;
}

}  // namespace sosvr::gles
