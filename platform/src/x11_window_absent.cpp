// Built without X11 (no libx11-dev/libxrandr-dev at configure time): every window request fails with one line.
#include "sosvr/platform/x11_window.hpp"

namespace sosvr::platform {

namespace {
[[noreturn]] void noX11() {
  throw WindowError("this sosvr was built without X11 windows (install libx11-dev and libxrandr-dev, then reconfigure)");
}
}  // namespace

X11Connection X11Connection::open(const std::string&) { noX11(); }
X11Connection::X11Connection(X11Connection&& other) noexcept : display_(other.display_) { other.display_ = nullptr; }
X11Connection& X11Connection::operator=(X11Connection&& other) noexcept {
  display_ = other.display_;
  other.display_ = nullptr;
  return *this;
}
X11Connection::~X11Connection() = default;
std::vector<MonitorInfo> X11Connection::monitors() const { return {}; }

X11Window X11Window::create(const X11Connection&, unsigned long, const WindowOptions&) { noX11(); }
X11Window::X11Window(X11Window&&) noexcept {}
X11Window& X11Window::operator=(X11Window&&) noexcept { return *this; }
X11Window::~X11Window() = default;
void X11Window::setTitle(const std::string&) const {}
std::vector<WindowEvent> X11Window::pollEvents() { return {}; }

}  // namespace sosvr::platform
