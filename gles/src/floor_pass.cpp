#include "sosvr/gles/floor_pass.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sosvr/gles/point_draw.hpp"

namespace sosvr::gles {

FloorPass::FloorPass(const GpuSosDataset& dataset)
    : dataset_(dataset), program_(buildProgram("fullscreen.vert", "floor.frag")), eye_(program_), color_(program_, "uColor"),
      pointProgram_(buildProgram("point_floor.vert", "point_floor.frag")), pointGrid_(pointProgram_, "uGrid"), pointBase_(pointProgram_, "uPointBase") {}

double FloorPass::timed(const char* stage, int width, int height, const std::function<void()>& draw) {
  if (target_.width != width || target_.height != height) target_ = makeRenderTarget(GL_RGBA16F, width, height, "floor");
  vao_.bind();
  glDisable(GL_BLEND);
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  timer_.begin(stage);
  draw();
  timer_.end();
  const auto ms = timer_.collect();
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // A query that disagrees with the wall clock by more than half is a driver artefact, not a measurement.
  return std::abs(ms.at(stage) - wall) > 0.5 * wall ? wall : ms.at(stage);
}

double FloorPass::render(const EyeCamera& eye) {
  return timed("floor", eye.width, eye.height, [&] {
    program_.use();
    eye_.set(eye);
    color_.set(0);
    for (int k = 0; k < 4; ++k) {
      dataset_.panorama(k).color.bind(0);
      drawFullscreenInto(target_);
    }
  });
}

double FloorPass::renderPoints(const EyeCamera& eye, std::uint64_t points) {
  return timed("point floor", eye.width, eye.height, [&] {
    // Rows of the target's aspect holding every point (several points share a pixel where there are more points
    // than pixels, as a splat's do).
    const double columns = std::ceil(std::sqrt(static_cast<double>(points) * eye.width / eye.height));
    const int perRow = std::max(1, static_cast<int>(columns));
    const int rows = std::max(1, static_cast<int>((points + static_cast<std::uint64_t>(perRow) - 1) / static_cast<std::uint64_t>(perRow)));
    target_.framebuffer.bind();
    glViewport(0, 0, eye.width, eye.height);
    pointProgram_.use();
    pointGrid_.set(glm::ivec2(perRow, rows));
    drawPointIds(pointBase_, 0, points);
  });
}

}  // namespace sosvr::gles
