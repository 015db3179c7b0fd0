#include "sosvr/gles/stereo_screen.hpp"

namespace sosvr::gles {

namespace {

void bindScreen(const ScreenTarget& screen) {
  if (screen.framebuffer) screen.framebuffer->bind();
  else glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace

StereoScreen::StereoScreen() : meshes_{pass_.uploadPassThrough(), pass_.uploadPassThrough()}, passThrough_(pass_.uploadPassThrough()) {}

void StereoScreen::setLensMesh(int side, std::span<const float> vertices, std::span<const uint32_t> indices) {
  meshes_[static_cast<size_t>(side)] = pass_.upload(vertices, indices);
}

void StereoScreen::clear(const ScreenTarget& screen, const glm::vec3& colour) const {
  bindScreen(screen);
  glViewport(0, 0, screen.width, screen.height);
  glClearColor(colour.r, colour.g, colour.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void StereoScreen::drawEye(const ScreenTarget& screen, int side, const Texture2D& eye) const {
  bindScreen(screen);
  const int half = screen.width / 2;
  pass_.draw(meshes_[static_cast<size_t>(side)], eye, side * half, 0, half, screen.height, !screen.window(), screen.window());
}

void StereoScreen::drawImage(const ScreenTarget& screen, const Texture2D& image, int x, int y, int width, int height) const {
  bindScreen(screen);
  // GL's viewport counts from the bottom; a texture target is read back as an image, top row first.
  const int bottom = screen.window() ? screen.height - y - height : y;
  pass_.draw(passThrough_, image, x, bottom, width, height, !screen.window(), screen.window());
}

}  // namespace sosvr::gles
