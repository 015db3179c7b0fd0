#pragma once
// What a window reports, independent of the window system: keys pressed and released (the named ones sosvr's screens
// use, and printable characters), the pointer's buttons and motion, a request to close, a new size.
#include <stdexcept>
#include <string>

namespace sosvr::platform {

enum class Key { Left, Right, Up, Down, Enter, Space, Escape, Character, Other };

struct WindowEvent {
  enum class Type { KeyPressed, KeyReleased, PointerPressed, PointerReleased, PointerMoved, CloseRequested, Resized };
  Type type = Type::KeyPressed;
  Key key = Key::Other;
  char character = 0;         ///< for Key::Character: the key's character without modifiers ('w', '1', '=')
  int width = 0, height = 0;  ///< for Resized
  int x = 0, y = 0;           ///< for pointer events: window pixels from the top left
  int button = 0;             ///< for PointerPressed and PointerReleased: 1 left, 2 middle, 3 right
  unsigned long timeMs = 0;   ///< key and pointer events: the window system's time of the event (ms, wraps at 2^32)
};

/// A window could not be opened or used; the message names the display or monitor.
class WindowError : public std::runtime_error {
 public:
  explicit WindowError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace sosvr::platform
