#include "sosvr/gles/stereo_output.hpp"

#include <algorithm>
#include <cmath>

#include "sosvr/core/error.hpp"
#include "sosvr/gles/readback.hpp"

namespace sosvr::gles {

StereoLayout windowLayout(int width, int height, double verticalFovDegrees, bool stereo) {
  const int eyeWidth = std::max(1, stereo ? width / 2 : width);
  const double up = std::tan(verticalFovDegrees * M_PI / 360.0), right = up * eyeWidth / std::max(1, height);
  const Fov fov{-std::atan(right), std::atan(right), std::atan(up), -std::atan(up)};
  StereoLayout layout;
  layout.eyes.assign(stereo ? 2 : 1, DisplayEye{fov, eyeWidth, std::max(1, height), {}, {}});
  return layout;
}

double StereoFrame::frameMs() const {
  double ms = 0.0;
  for (const EyeStats& e : eyes) ms += e.frameMs();
  return ms;
}

double StereoFrame::holeFraction() const {
  double sum = 0.0;
  for (const EyeStats& e : eyes) sum += e.holeFraction;
  return eyes.empty() ? 0.0 : sum / static_cast<double>(eyes.size());
}

StereoOutput::StereoOutput(StereoLayout layout) : layout_(std::move(layout)) {
  if (layout_.eyes.size() != 1 && layout_.eyes.size() != 2)
    throw Error("a stereo output has one or two eyes, not " + std::to_string(layout_.eyes.size()));
  for (std::size_t side = 0; side < layout_.eyes.size(); ++side) {
    const DisplayEye& e = layout_.eyes[side];
    setEye(static_cast<int>(side), e.fov, e.width, e.height);
    if (!e.lensVertices.empty()) stereoScreen_.setLensMesh(static_cast<int>(side), e.lensVertices, e.lensIndices);
  }
}

void StereoOutput::setEye(int side, const Fov& fov, int width, int height) {
  if (width <= 0 || height <= 0)
    throw Error("eye " + std::to_string(side) + ": a buffer of " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
  DisplayEye& e = layout_.eyes.at(static_cast<std::size_t>(side));
  e.fov = fov, e.width = width, e.height = height;
}

std::vector<Pose> StereoOutput::eyePoses(const Pose& head, RenderMode mode) const {
  if (eyeCount() == 1) return {sosvr::eyePoses(head, mode, 0.0)[0]};
  const auto both = sosvr::eyePoses(head, mode, layout_.ipd);
  return {both[0], both[1]};
}

EyeCamera StereoOutput::camera(int side, const Pose& eye) const {
  const DisplayEye& e = this->eye(side);
  return EyeCamera{eye, e.fov, e.width, e.height};
}

const HiddenArea* StereoOutput::hiddenArea(int side, const RenderSettings& settings) {
  if (!layout_.hidden) return nullptr;
  const DisplayEye& e = eye(side);
  const double margin = hiddenAreaMarginPixels(settings);
  auto [it, added] = hiddenAreas_.try_emplace({side, e.width, e.height, margin});
  if (added) it->second = HiddenArea(layout_.hidden(side, e.width, e.height, margin));
  return &it->second;
}

void StereoOutput::useOffscreenScreen(int width, int height) {
  offscreen_ = Texture2D();
  // sRGB8: the linear samples of the eye image are stored encoded, as an image written from it expects.
  offscreen_.allocate(GL_SRGB8_ALPHA8, width, height).setLabel("headset screen");
  offscreenFramebuffer_ = Framebuffer();
  offscreenFramebuffer_.attach(GL_COLOR_ATTACHMENT0, offscreen_).requireComplete("headset screen");
  screen_ = ScreenTarget{&offscreenFramebuffer_, width, height};
}

ColorImage StereoOutput::readOffscreenScreen() const {
  if (!offscreenFramebuffer_) throw Error("StereoOutput::readOffscreenScreen: no offscreen screen");
  return readSrgb8Color(offscreenFramebuffer_, screen_->width, screen_->height);
}

EyeStats StereoOutput::renderEye(SosRenderer& renderer, int side, const Pose& eye, const RenderSettings& settings,
                                 const RenderTarget* destination, RowOrder order) {
  if (destination && screen_) throw Error("StereoOutput::renderEye: an eye goes onto the screen or into a destination, not both");
  renderer.setHiddenArea(hiddenArea(side, settings));  // what the lens never shows is not shaded
  const EyeCamera cam = camera(side, eye);
  const EyeStats stats = destination ? renderer.renderEye(cam, settings, *destination, order) : renderer.renderEye(cam, settings);
  renderer.setHiddenArea(nullptr);  // the area is this output's: a later render by someone else shades every pixel
  if (screen_) drawOnScreen(side, renderer.outputTexture());
  return stats;
}

StereoFrame StereoOutput::render(SosRenderer& renderer, const Pose& head, RenderMode mode, const RenderSettings& settings,
                                 std::span<const int> sides, const AfterEye& afterEye) {
  static constexpr int kAll[] = {0, 1};
  if (sides.empty()) sides = std::span<const int>(kAll, eyeCount());
  const std::vector<Pose> poses = eyePoses(head, mode);
  StereoFrame frame;
  clearScreen(glm::vec3(0.0f));  // the screen's pixels no eye covers (beyond a lens's mesh) are black
  for (const int side : sides) {
    const Pose& pose = poses.at(static_cast<std::size_t>(side));
    frame.cameras.push_back(camera(side, pose));
    frame.eyes.push_back(renderEye(renderer, side, pose, settings));
    if (afterEye) afterEye(side, frame.cameras.back(), frame.eyes.back());
  }
  return frame;
}

void StereoOutput::clearScreen(const glm::vec3& colour) const {
  if (screen_) stereoScreen_.clear(*screen_, colour);
}

void StereoOutput::drawOnScreen(int side, const Texture2D& image) const {
  if (!screen_) throw Error("StereoOutput::drawOnScreen: no screen set");
  if (eyeCount() == 1) stereoScreen_.drawImage(*screen_, image, 0, 0, screen_->width, screen_->height);
  else stereoScreen_.drawEye(*screen_, side, image);
}

void StereoOutput::drawImage(const Texture2D& image, int x, int y, int width, int height) const {
  if (!screen_) throw Error("StereoOutput::drawImage: no screen set");
  stereoScreen_.drawImage(*screen_, image, x, y, width, height);
}

}  // namespace sosvr::gles
