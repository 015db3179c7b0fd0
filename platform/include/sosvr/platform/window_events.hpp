#pragma once
// What a window reports, independent of the window system: the keys sosvr's interactive screens use, a request to
// close, a new size.
#include <stdexcept>
#include <string>

namespace sosvr::platform {

enum class Key { Left, Right, Up, Down, Enter, Space, Escape, Other };

struct WindowEvent {
  enum class Type { KeyPressed, CloseRequested, Resized };
  Type type = Type::KeyPressed;
  Key key = Key::Other;
  int width = 0, height = 0;  ///< for Resized
};

/// A window could not be opened or used; the message names the display or monitor.
class WindowError : public std::runtime_error {
 public:
  explicit WindowError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace sosvr::platform
