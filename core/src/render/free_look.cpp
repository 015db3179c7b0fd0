#include "sosvr/core/render/free_look.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace sosvr {

namespace {

constexpr double kPitchLimit = 89.0 * 3.14159265358979323846 / 180.0;

size_t index(Hold h) { return static_cast<size_t>(h); }

}  // namespace

FreeLook::FreeLook(FreeLookSettings settings) : settings_(settings), speed_(settings.metresPerSecond) {}

void FreeLook::drag(double dxPixels, double dyPixels, double seconds) {
  commit(seconds);
  committed_.yaw -= dxPixels * settings_.radiansPerPixel;
  committed_.pitch = std::clamp(committed_.pitch - dyPixels * settings_.radiansPerPixel, -kPitchLimit, kPitchLimit);
}

FreeLook::State FreeLook::at(double seconds) const {
  State s = committed_;
  auto heldFor = [&](Hold h) { return held_[index(h)] ? std::max(0.0, seconds - since_[index(h)]) : 0.0; };
  const double turn = settings_.turnRadiansPerSecond;
  s.yaw += turn * (heldFor(Hold::TurnLeft) - heldFor(Hold::TurnRight));
  s.pitch = std::clamp(s.pitch + turn * (heldFor(Hold::TurnUp) - heldFor(Hold::TurnDown)), -kPitchLimit, kPitchLimit);
  // Movement follows the heading the head had when the key went down: forward is −z turned by the yaw, level.
  const glm::dvec3 forward(-std::sin(committed_.yaw), 0.0, -std::cos(committed_.yaw)),
      right(std::cos(committed_.yaw), 0.0, -std::sin(committed_.yaw));
  s.position += speed_ * (forward * (heldFor(Hold::Forward) - heldFor(Hold::Back)) + right * (heldFor(Hold::Right) - heldFor(Hold::Left)) +
                          glm::dvec3(0, 1, 0) * (heldFor(Hold::Up) - heldFor(Hold::Down)));
  return s;
}

void FreeLook::commit(double seconds) {
  committed_ = at(seconds);
  for (size_t k = 0; k < held_.size(); ++k)
    if (held_[k]) since_[k] = seconds;
}

void FreeLook::press(Hold hold, double seconds) {
  if (held_[index(hold)]) return;
  commit(seconds);  // what the other holds did until now; from now on this one too
  held_[index(hold)] = true;
  since_[index(hold)] = seconds;
}

void FreeLook::release(Hold hold, double seconds) {
  if (!held_[index(hold)]) return;
  commit(seconds);
  held_[index(hold)] = false;
}

void FreeLook::releaseAll(double seconds) {
  commit(seconds);
  held_.fill(false);
}

void FreeLook::reset() {
  committed_ = State{};
  held_.fill(false);
}

void FreeLook::scaleSpeed(double factor, double seconds) {
  commit(seconds);
  speed_ = std::clamp(speed_ * factor, settings_.metresPerSecond / 16.0, settings_.metresPerSecond * 16.0);
}

Pose FreeLook::pose(double seconds) const {
  const State s = at(seconds);
  const glm::dquat orientation = glm::angleAxis(s.yaw, glm::dvec3(0, 1, 0)) * glm::angleAxis(s.pitch, glm::dvec3(1, 0, 0));
  return Pose{s.position, orientation};
}

double FreeLook::yaw(double seconds) const { return at(seconds).yaw; }
double FreeLook::pitch(double seconds) const { return at(seconds).pitch; }

}  // namespace sosvr
