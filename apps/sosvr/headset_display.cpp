#include "headset_display.hpp"

#include <algorithm>
#include <cmath>

#include "sosvr/hmd/optics/distortion_mesh.hpp"
#include "sosvr/hmd/optics/visibility_mask.hpp"

namespace sosvr::app {

namespace {

platform::WindowOptions windowFor(const HeadsetDisplayOptions& o) {
  platform::WindowOptions w = o.window;
  if (o.viewer && w.monitor.empty()) w.width = o.viewer->screen_width_px, w.height = o.viewer->screen_height_px;
  return w;
}

}  // namespace

HeadsetDisplay::HeadsetDisplay(const HeadsetDisplayOptions& options)
    : context_(platform::WindowContext::create(windowFor(options))), viewer_(options.viewer) {
  context_.setSwapInterval(options.vsync ? 1 : 0);
  const int half = context_.window().width() / 2, height = context_.window().height();
  eyeWidth_ = std::max(16, static_cast<int>(std::lround(half * options.eyeScale)));
  eyeHeight_ = std::max(16, static_cast<int>(std::lround(height * options.eyeScale)));
  for (int side = 0; side < 2; ++side) {
    if (viewer_) {
      const hmd::DistortionMesh& mesh = meshes_.emplace_back(
          hmd::buildDistortionMesh(*viewer_, side == 0 ? hmd::Eye::Left : hmd::Eye::Right, options.distortGrid, options.distortGrid));
      lensFov_[static_cast<size_t>(side)] = mesh.eye_fov;
      screen_.setLensMesh(side, mesh.vertexFloats(), mesh.indices);
    } else {  // a desktop window: the vertical angle given, the horizontal one from the eye's aspect
      const double up = std::tan(options.verticalFovDegrees * M_PI / 360.0), right = up * half / height;
      lensFov_[static_cast<size_t>(side)] = Fov{-std::atan(right), std::atan(right), std::atan(up), -std::atan(up)};
    }
  }
}

EyeCamera HeadsetDisplay::eyeCamera(const Pose& eye, int side) const {
  return EyeCamera{eye, lensFov_[static_cast<size_t>(side)], eyeWidth_, eyeHeight_};
}

const gles::HiddenArea* HeadsetDisplay::hiddenArea(int side, const RenderSettings& settings) {
  if (meshes_.empty()) return nullptr;
  const double margin = gles::hiddenAreaMarginPixels(settings);
  auto [it, added] = hiddenAreas_.try_emplace(margin);
  if (added)
    for (size_t s = 0; s < 2; ++s) it->second[s] = gles::HiddenArea(hmd::visibilityMask(meshes_[s], eyeWidth_, eyeHeight_, margin).hiddenTriangles);
  return &it->second[static_cast<size_t>(side)];
}

gles::ScreenTarget HeadsetDisplay::window() const { return {nullptr, context_.window().width(), context_.window().height()}; }

double HeadsetDisplay::showStimulus(gles::SosRenderer& renderer, const Pose& head, RenderMode mode, const RenderSettings& settings) {
  const auto eyes = eyePoses(head, mode);
  double ms = 0.0;
  for (int side = 0; side < 2; ++side) {
    renderer.setHiddenArea(hiddenArea(side, settings));  // what the lens never shows is not shaded
    ms += renderer.renderEye(eyeCamera(eyes[static_cast<size_t>(side)], side), settings).frameMs();
    if (side == 0) screen_.clear(window(), glm::vec3(0.0f));
    screen_.drawEye(window(), side, renderer.outputTexture());
  }
  context_.swapBuffers();
  return ms;
}

void HeadsetDisplay::showBlank() {
  screen_.clear(window(), glm::vec3(0.22f));  // a mid grey (sRGB code 56): no flash between stimuli
  context_.swapBuffers();
}

void HeadsetDisplay::showPanel(const Pose& head, const gles::WorldPanel& panel, const gles::Texture2D& image) {
  const auto eyes = eyePoses(head, RenderMode::Stereo6Dof);
  for (int side = 0; side < 2; ++side) {
    panel_.render(eyeCamera(eyes[static_cast<size_t>(side)], side), panel, image, glm::vec3(0.02f, 0.02f, 0.025f));
    if (side == 0) screen_.clear(window(), glm::vec3(0.0f));
    screen_.drawEye(window(), side, panel_.outputTexture());
  }
  context_.swapBuffers();
}

}  // namespace sosvr::app
