#include "viewer_window.hpp"

#include "sosvr/gles/panel_pass.hpp"
#include "sosvr/gles/readback.hpp"

namespace sosvr::app {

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

gles::StereoOutput& ViewerWindow::output(bool stereo) {
  std::optional<gles::StereoOutput>& output = stereo ? stereo_ : mono_;
  const gles::ScreenTarget window{nullptr, width(), height()};
  const int eyeWidth = stereo ? width() / 2 : width();
  if (!output || output->eye(0).width != eyeWidth || output->eye(0).height != height()) {
    output.emplace(gles::windowLayout(width(), height(), verticalFovDegrees_, stereo));
    output->setScreen(window);
  }
  return *output;
}

ViewerFrame ViewerWindow::draw(const Pose& head, RenderMode mode, const RenderSettings& settings, bool stereo, bool markHoles) {
  renderer_.setMarkHoles(markHoles);
  return output(stereo).render(renderer_, head, mode, settings);
}

ColorImage ViewerWindow::readWindow() const { return gles::readSrgb8Color(nullptr, width(), height(), gles::RowOrder::BottomUp); }

ViewerWindow::Panel ViewerWindow::uploadPanel(const ColorImage& image) const {
  return {gles::uploadPanelImage(image), image.width, image.height};
}

void ViewerWindow::drawPanel(const Panel& panel, int x, int y) {
  if (panel.texture) output(false).drawImage(panel.texture, x, y, panel.width, panel.height);
}

}  // namespace sosvr::app
