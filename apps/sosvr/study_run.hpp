#pragma once
// `sosvr study run`: one subject's session from a plan. Headless (offscreen, as fast as it goes: dry runs and
// tests) or interactive: a window or the headset's monitor in real time, the rest screen, the rating screen in the
// headset answered with the keyboard.
#include <cstdint>
#include <string>

#include "render_knobs.hpp"

namespace sosvr::app {

struct StudyRunOptions {
  std::string plan;
  int subject = 1;
  std::string sos;
  std::string out;
  std::string poseSource = "synthetic";
  std::string rater;  ///< empty: keyboard in a window, scripted headless
  std::uint64_t seed = 1;
  bool headless = false;
  int renderEvery = 90;
  std::string size = "336x400";  ///< headless eye size
  // interactive
  std::string display;           ///< X display; empty: $DISPLAY
  std::string monitor;           ///< fullscreen on this RandR monitor (the headset's, in extended mode)
  std::string window = "1280x720";
  std::string distort;           ///< viewer profile: predistort for the headset's lenses
  bool vsync = true;
  RenderKnobs knobs;  ///< how the stimuli are rendered (the paper's algorithm by default)
};

/// Exit code 0, or 1 when the operator stopped the session (the completed trials are written); throws sosvr::Error
/// (and window/GL errors) for what cannot run.
int runStudy(const StudyRunOptions& options);

}  // namespace sosvr::app
