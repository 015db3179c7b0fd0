#include "sosvr/gles/point_raster.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sosvr/gles/program.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

namespace {

constexpr int kProbeSize = 16;

// The first covered column (or row) of a one-pixel point at (x, y).
int firstCovered(const Program& program, glm::vec2 position, bool row) {
  const GLfloat clear[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, clear);
  program.set("uPosition", position);
  glDrawArrays(GL_POINTS, 0, 1);
  std::array<std::uint8_t, kProbeSize * kProbeSize * 4> pixels{};
  glReadPixels(0, 0, kProbeSize, kProbeSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  int first = kProbeSize;
  for (int j = 0; j < kProbeSize; ++j)
    for (int i = 0; i < kProbeSize; ++i)
      if (pixels[static_cast<size_t>(j * kProbeSize + i) * 4] != 0) first = std::min(first, row ? j : i);
  return first;
}

// The rule puts a one-pixel point at x into column floor(x): the step to column 8 is at x = 8. Returns where this
// driver steps, less 8.
float stepOffset(const Program& program, bool row) {
  float lo = 7.5f, hi = 8.5f;
  for (int k = 0; k < 10; ++k) {
    const float mid = 0.5f * (lo + hi);
    const glm::vec2 position = row ? glm::vec2(8.3f, mid) : glm::vec2(mid, 8.3f);
    (firstCovered(program, position, row) >= 8 ? hi : lo) = mid;
  }
  const float offset = 0.5f * (lo + hi) - 8.0f;
  const float rounded = std::round(offset * 256.0f) / 256.0f;
  return std::abs(rounded) <= 1.0f / 256.0f ? 0.0f : rounded;
}

}  // namespace

glm::vec2 measurePointRasterOffset() {
  GLint framebuffer = 0, program = 0, vertexArray = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
  glGetIntegerv(GL_VIEWPORT, viewport);
  const bool depthTest = glIsEnabled(GL_DEPTH_TEST), blend = glIsEnabled(GL_BLEND);
  const RenderTarget target = makeRenderTarget(GL_RGBA8, kProbeSize, kProbeSize, "point raster probe");
  const Program probe = buildProgram("point_probe.vert", "point_probe.frag");
  VertexArray vao;
  vao.bind();
  target.framebuffer.bind();
  glViewport(0, 0, kProbeSize, kProbeSize);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  probe.use();
  probe.set("uViewport", glm::vec2(kProbeSize, kProbeSize));
  probe.set("uSize", 1.0f);
  // A driver that covers the step's pixel early acts as if the point were further along: the splat moves its points
  // back by as much, by adding the (signed) step offset.
  const glm::vec2 offset(stepOffset(probe, false), stepOffset(probe, true));
  // What was bound may have been deleted while bound (a program or array object lives on only while in use).
  const auto live = [](GLint name, GLboolean (*isName)(GLuint)) { return name != 0 && isName(static_cast<GLuint>(name)) ? static_cast<GLuint>(name) : 0u; };
  glBindFramebuffer(GL_FRAMEBUFFER, live(framebuffer, glIsFramebuffer));
  glUseProgram(live(program, glIsProgram));
  glBindVertexArray(live(vertexArray, glIsVertexArray));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  if (depthTest) glEnable(GL_DEPTH_TEST);
  if (blend) glEnable(GL_BLEND);
  return offset;
}

}  // namespace sosvr::gles
