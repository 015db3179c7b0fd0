#include "sosvr/gles/floor_pass.hpp"

#include <chrono>
#include <cmath>

namespace sosvr::gles {

FloorPass::FloorPass(const GpuSosDataset& dataset)
    : dataset_(dataset), program_(buildProgram("fullscreen.vert", "floor.frag")), eye_(program_), color_(program_, "uColor") {}

double FloorPass::render(const EyeCamera& eye) {
  if (target_.width != eye.width || target_.height != eye.height) target_ = makeRenderTarget(GL_RGBA16F, eye.width, eye.height, "floor");
  vao_.bind();
  glDisable(GL_BLEND);
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  timer_.begin("floor");
  program_.use();
  eye_.set(eye);
  color_.set(0);
  for (int k = 0; k < 4; ++k) {
    dataset_.panorama(k).color.bind(0);
    drawFullscreenInto(target_);
  }
  timer_.end();
  const auto ms = timer_.collect();
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // A query that disagrees with the wall clock by more than half is a driver artefact, not a measurement.
  return std::abs(ms.at("floor") - wall) > 0.5 * wall ? wall : ms.at("floor");
}

}  // namespace sosvr::gles
