#include "headset_display.hpp"

#include "lens_layout.hpp"

namespace sosvr::app {

namespace {

platform::WindowOptions windowFor(const HeadsetDisplayOptions& o) {
  platform::WindowOptions w = o.window;
  if (o.viewer && w.monitor.empty()) w.width = o.viewer->screen_width_px, w.height = o.viewer->screen_height_px;
  return w;
}

// Each eye buffer the size of its half of the window; through the lenses of a viewer profile, or a desktop window's
// vertical angle.
gles::StereoLayout layoutFor(const HeadsetDisplayOptions& o, int windowWidth, int windowHeight) {
  if (!o.viewer) return gles::windowLayout(windowWidth, windowHeight, o.verticalFovDegrees, true);
  return Lenses(*o.viewer, o.distortGrid).layout(windowWidth / 2, windowHeight, true);
}

}  // namespace

HeadsetDisplay::HeadsetDisplay(const HeadsetDisplayOptions& options)
    : context_(platform::WindowContext::create(windowFor(options))),
      output_(layoutFor(options, context_.window().width(), context_.window().height())) {
  context_.setSwapInterval(options.vsync ? 1 : 0);
  output_.setScreen(gles::ScreenTarget{nullptr, context_.window().width(), context_.window().height()});
}

double HeadsetDisplay::showStimulus(gles::SosRenderer& renderer, const Pose& head, RenderMode mode, const RenderSettings& settings) {
  const double ms = output_.render(renderer, head, mode, settings).frameMs();
  context_.swapBuffers();
  return ms;
}

void HeadsetDisplay::showBlank() {
  output_.clearScreen(glm::vec3(0.22f));  // a mid grey (sRGB code 56): no flash between stimuli
  context_.swapBuffers();
}

void HeadsetDisplay::showPanel(const Pose& head, const gles::WorldPanel& panel, const gles::Texture2D& image) {
  const std::vector<Pose> eyes = output_.eyePoses(head, RenderMode::Stereo6Dof);
  output_.clearScreen(glm::vec3(0.0f));
  for (int side = 0; side < 2; ++side) {
    panel_.render(output_.camera(side, eyes[static_cast<size_t>(side)]), panel, image, glm::vec3(0.02f, 0.02f, 0.025f));
    output_.drawOnScreen(side, panel_.outputTexture());
  }
  context_.swapBuffers();
}

}  // namespace sosvr::app
