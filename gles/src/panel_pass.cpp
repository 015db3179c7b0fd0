#include "sosvr/gles/panel_pass.hpp"

#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr::gles {

Texture2D uploadPanelImage(const ColorImage& image) {
  std::vector<std::uint8_t> rgba(static_cast<size_t>(image.width) * image.height * 4, 255);
  for (size_t i = 0; i < static_cast<size_t>(image.width) * image.height; ++i)
    for (size_t c = 0; c < 3; ++c) rgba[i * 4 + c] = linearToSrgb8(image.rgb[i * 3 + c]);
  Texture2D texture;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  texture.allocate(GL_SRGB8_ALPHA8, image.width, image.height)
      .setImage(0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data())
      .setFilter(GL_LINEAR, GL_LINEAR)
      .setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE)
      .setLabel("panel image");
  return texture;
}

PanelPass::PanelPass()
    : program_(buildProgram("fullscreen.vert", "panel.frag")),
      eye_(program_),
      centre_(program_, "uCentre"),
      halfRight_(program_, "uHalfRight"),
      halfUp_(program_, "uHalfUp"),
      background_(program_, "uBackground"),
      panel_(program_, "uPanel"),
      vao_() {
  program_.setLabel("panel");
  vao_.setLabel("panel (attribute-less)");
}

void PanelPass::render(const EyeCamera& eye, const WorldPanel& panel, const Texture2D& image, glm::vec3 background) {
  if (target_.width != eye.width || target_.height != eye.height)
    target_ = makeRenderTarget(GL_SRGB8_ALPHA8, eye.width, eye.height, "panel view", GL_LINEAR);
  target_.framebuffer.bind();
  glViewport(0, 0, eye.width, eye.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program_.use();
  eye_.set(eye);
  centre_.set(glm::vec3(panel.centre - eye.pose.position));  // subtracted in double
  halfRight_.set(glm::vec3(panel.halfRight));
  halfUp_.set(glm::vec3(panel.halfUp));
  background_.set(background);
  image.bind(0);
  panel_.set(0);
  vao_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

}  // namespace sosvr::gles
