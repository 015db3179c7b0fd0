#pragma once
// A window on an X11 display, for the interactive session: a desktop window, or fullscreen on a named monitor (a
// headset in extended mode shows up as one, e.g. "HDMI-1"). Keys and close requests come back as WindowEvents. No
// X11 header leaks from here: the native handles are opaque.
#include <memory>
#include <string>
#include <vector>

#include "sosvr/platform/window_events.hpp"

namespace sosvr::platform {

struct WindowOptions {
  int width = 1280, height = 720;  ///< ignored when `monitor` is given: the window takes the monitor's size
  std::string title = "sosvr";
  std::string monitor;             ///< RandR monitor name: fullscreen on it, no decorations
  std::string display;             ///< X display name; empty: $DISPLAY
};

struct MonitorInfo {
  std::string name;
  int x = 0, y = 0, width = 0, height = 0;
  bool primary = false;
};

/// Move-only owner of a connection to an X server; closes it last.
class X11Connection {
 public:
  X11Connection() = default;
  X11Connection(const X11Connection&) = delete;
  X11Connection& operator=(const X11Connection&) = delete;
  X11Connection(X11Connection&& other) noexcept;
  X11Connection& operator=(X11Connection&& other) noexcept;
  ~X11Connection();

  /// Throws WindowError naming the display when it cannot be opened (or this build has no X11).
  static X11Connection open(const std::string& display = {});
  void* native() const { return display_; }  ///< the Xlib Display*
  explicit operator bool() const { return display_ != nullptr; }
  /// The monitors RandR reports, primary first.
  std::vector<MonitorInfo> monitors() const;

 private:
  void* display_ = nullptr;
};

/// Move-only owner of a top-level window; destroyed before its connection.
class X11Window {
 public:
  X11Window() = default;
  X11Window(const X11Window&) = delete;
  X11Window& operator=(const X11Window&) = delete;
  X11Window(X11Window&& other) noexcept;
  X11Window& operator=(X11Window&& other) noexcept;
  ~X11Window();

  /// Creates and maps a window with the given visual (an EGL config's EGL_NATIVE_VISUAL_ID; 0: the default) and
  /// waits until it is mapped. Throws WindowError for an unknown monitor (listing the known ones) or an X error.
  static X11Window create(const X11Connection& connection, unsigned long visualId, const WindowOptions& options);

  unsigned long native() const { return window_; }  ///< the X Window id
  int width() const { return width_; }
  int height() const { return height_; }
  void setTitle(const std::string& title) const;
  /// Every event since the last call, without blocking.
  std::vector<WindowEvent> pollEvents();

 private:
  void* display_ = nullptr;
  unsigned long window_ = 0;
  unsigned long deleteAtom_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace sosvr::platform
