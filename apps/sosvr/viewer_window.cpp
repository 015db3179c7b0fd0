#include "viewer_window.hpp"

#include <algorithm>
#include <cmath>

#include "sosvr/gles/panel_pass.hpp"
#include "sosvr/gles/readback.hpp"

namespace sosvr::app {

double ViewerFrame::frameMs() const {
  double ms = 0.0;
  for (const auto& e : eyes) ms += e.frameMs();
  return ms;
}

double ViewerFrame::holeFraction() const {
  double sum = 0.0;
  for (const auto& e : eyes) sum += e.holeFraction;
  return eyes.empty() ? 0.0 : sum / static_cast<double>(eyes.size());
}

ViewerWindow::ViewerWindow(const platform::WindowOptions& window, const SosTexels& dataset, const RenderSettings& expected,
                           double verticalFovDegrees)
    : context_(platform::WindowContext::create(window)),
      verticalFovDegrees_(verticalFovDegrees),
      // With the colour mip chain whatever `expected` needs: the preset key may switch to one that reads it.
      gpu_(dataset, gles::GpuDepthFormat::InverseU16, gles::ColorLevels::MipChain),
      renderer_(gpu_, expected) {
  context_.setSwapInterval(0);  // as fast as the machine allows: the pose is taken when a frame starts, input never waits
  renderer_.prepare(expected);  // the first frame takes no longer than the next
}

EyeCamera ViewerWindow::camera(const Pose& eye, int width, int height) const {
  // The vertical angle given, the horizontal one from the eye's aspect: square pixels.
  const double up = std::tan(verticalFovDegrees_ * M_PI / 360.0), right = up * width / height;
  return EyeCamera{eye, Fov{-std::atan(right), std::atan(right), std::atan(up), -std::atan(up)}, width, height};
}

ViewerFrame ViewerWindow::draw(const Pose& head, RenderMode mode, const RenderSettings& settings, bool stereo, bool markHoles) {
  ViewerFrame frame;
  renderer_.setMarkHoles(markHoles);
  screen_.clear(screen(), glm::vec3(0.0f));
  if (!stereo) {
    const EyeCamera eye = camera(eyePoses(head, mode, 0.0)[0], width(), height());
    frame.eyes.push_back(renderer_.renderEye(eye, settings));
    frame.cameras.push_back(eye);
    screen_.drawImage(screen(), renderer_.outputTexture(), 0, 0, width(), height());
    return frame;
  }
  const auto eyes = eyePoses(head, mode);
  for (int side = 0; side < 2; ++side) {
    const EyeCamera eye = camera(eyes[static_cast<size_t>(side)], width() / 2, height());
    frame.eyes.push_back(renderer_.renderEye(eye, settings));
    frame.cameras.push_back(eye);
    screen_.drawEye(screen(), side, renderer_.outputTexture());
  }
  return frame;
}

ColorImage ViewerWindow::readWindow() const { return gles::readSrgb8Color(nullptr, width(), height(), gles::RowOrder::BottomUp); }

ViewerWindow::Panel ViewerWindow::uploadPanel(const ColorImage& image) const {
  return {gles::uploadPanelImage(image), image.width, image.height};
}

void ViewerWindow::drawPanel(const Panel& panel, int x, int y) const {
  if (panel.texture) screen_.drawImage(screen(), panel.texture, x, y, panel.width, panel.height);
}

}  // namespace sosvr::app
