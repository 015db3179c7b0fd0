#pragma once
// A private X server for window tests: Xvfb on a free display number (it picks one and reports it through
// -displayfd), stopped when the object goes. Tests skip, saying why, where Xvfb is not installed.
#include <string>
#include <utility>
#include <sys/types.h>

namespace sosvr::test {

class XvfbServer {
 public:
  /// Starts Xvfb with one 24-bit screen of width × height; `display()` is empty when Xvfb could not start, and
  /// `why()` says what happened.
  XvfbServer(int width = 1280, int height = 720);
  XvfbServer(const XvfbServer&) = delete;
  XvfbServer& operator=(const XvfbServer&) = delete;
  ~XvfbServer();

  const std::string& display() const { return display_; }
  const std::string& why() const { return why_; }

  /// As another client would: a key press (an X keysym name: "Right", "Return", "a"), or with `release` its release,
  /// stamped `timeMs` (X server time; 0 as XSendEvent leaves it), or the window manager's close request
  /// (WM_DELETE_WINDOW) sent to `window`.
  void sendKey(unsigned long window, const char* keysym, bool release = false, unsigned long timeMs = 0) const;
  /// The pointer: a button pressed or released (`button` 1 left) or a motion, at window pixel (x, y).
  enum class Pointer { Press, Release, Move };
  void sendPointer(unsigned long window, Pointer what, int x, int y, int button = 1, unsigned long timeMs = 0) const;
  void sendClose(unsigned long window) const;
  /// The first top-level window whose title starts with `prefix`, and its whole title; {0, ""} when none.
  std::pair<unsigned long, std::string> findWindow(const std::string& prefix) const;

 private:
  pid_t pid_ = -1;
  std::string display_, why_;
};

}  // namespace sosvr::test
