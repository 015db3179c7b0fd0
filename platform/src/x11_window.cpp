#include "sosvr/platform/x11_window.hpp"

#include <chrono>
#include <cstdlib>
#include <thread>
#include <utility>

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/XKBlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/Xrandr.h>
#include <X11/keysym.h>

namespace sosvr::platform {

namespace {

Display* xlib(void* display) { return static_cast<Display*>(display); }

Key keyOf(KeySym sym) {
  switch (sym) {
    case XK_Left: case XK_KP_Left: return Key::Left;
    case XK_Right: case XK_KP_Right: return Key::Right;
    case XK_Up: case XK_KP_Up: return Key::Up;
    case XK_Down: case XK_KP_Down: return Key::Down;
    case XK_Return: case XK_KP_Enter: return Key::Enter;
    case XK_space: return Key::Space;
    case XK_Escape: return Key::Escape;
    default: return sym >= 0x20 && sym < 0x7f ? Key::Character : Key::Other;  // Latin-1 printable keysyms are ASCII
  }
}

WindowEvent keyEvent(WindowEvent::Type type, XKeyEvent& key) {
  const KeySym sym = XLookupKeysym(&key, 0);
  WindowEvent event{type, keyOf(sym)};
  if (event.key == Key::Character) event.character = static_cast<char>(sym);
  event.timeMs = key.time;
  return event;
}

// Xlib's default error handler exits the process; a failed request here becomes a WindowError instead.
int gLastXError = 0;
int recordXError(Display*, XErrorEvent* event) {
  gLastXError = event->error_code;
  return 0;
}

}  // namespace

X11Connection X11Connection::open(const std::string& display) {
  XSetErrorHandler(recordXError);
  X11Connection out;
  out.display_ = XOpenDisplay(display.empty() ? nullptr : display.c_str());
  if (!out.display_) {
    const std::string name = display.empty() ? (std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") : display;
    throw WindowError(name.empty() ? "no X display: DISPLAY is not set (use --display or run inside an X session)"
                                   : "cannot open X display '" + name + "'");
  }
  return out;
}

X11Connection::X11Connection(X11Connection&& other) noexcept : display_(std::exchange(other.display_, nullptr)) {}

X11Connection& X11Connection::operator=(X11Connection&& other) noexcept {
  if (this != &other) {
    if (display_) XCloseDisplay(xlib(display_));
    display_ = std::exchange(other.display_, nullptr);
  }
  return *this;
}

X11Connection::~X11Connection() {
  if (display_) XCloseDisplay(xlib(display_));
}

std::vector<MonitorInfo> X11Connection::monitors() const {
  std::vector<MonitorInfo> out;
  Display* dpy = xlib(display_);
  int eventBase = 0, errorBase = 0, count = 0;
  if (!XRRQueryExtension(dpy, &eventBase, &errorBase)) return out;
  XRRMonitorInfo* list = XRRGetMonitors(dpy, DefaultRootWindow(dpy), True, &count);
  for (int i = 0; i < count; ++i) {
    char* name = XGetAtomName(dpy, list[i].name);
    MonitorInfo m{name ? name : "", list[i].x, list[i].y, list[i].width, list[i].height, list[i].primary != 0};
    if (name) XFree(name);
    if (m.primary) out.insert(out.begin(), m);
    else out.push_back(m);
  }
  if (list) XRRFreeMonitors(list);
  return out;
}

X11Window X11Window::create(const X11Connection& connection, unsigned long visualId, const WindowOptions& options) {
  Display* dpy = xlib(connection.native());
  const int screen = DefaultScreen(dpy);
  int x = 0, y = 0, width = options.width, height = options.height;
  const bool fullscreen = !options.monitor.empty();
  if (fullscreen) {
    const auto monitors = connection.monitors();
    std::string known;
    bool found = false;
    for (const auto& m : monitors) {
      known += (known.empty() ? "" : ", ") + m.name;
      if (m.name == options.monitor) x = m.x, y = m.y, width = m.width, height = m.height, found = true;
    }
    if (!found) throw WindowError("no monitor '" + options.monitor + "' on this display (there are: " + (known.empty() ? "none" : known) + ")");
  }
  if (width < 1 || height < 1) throw WindowError("a window needs a positive size");

  XVisualInfo wanted{};
  wanted.visualid = visualId;
  int matches = 0;
  XVisualInfo* info = visualId ? XGetVisualInfo(dpy, VisualIDMask, &wanted, &matches) : nullptr;
  Visual* visual = info ? info->visual : DefaultVisual(dpy, screen);
  const int depth = info ? info->depth : DefaultDepth(dpy, screen);
  if (info) XFree(info);

  XSetWindowAttributes attributes{};
  attributes.colormap = XCreateColormap(dpy, RootWindow(dpy, screen), visual, AllocNone);
  attributes.event_mask =
      KeyPressMask | KeyReleaseMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask | StructureNotifyMask | ExposureMask;
  attributes.background_pixel = BlackPixel(dpy, screen);
  attributes.border_pixel = 0;
  // Fullscreen on a headset's monitor: no window manager decorations or placement.
  attributes.override_redirect = fullscreen ? True : False;
  gLastXError = 0;
  X11Window out;
  out.display_ = dpy;
  out.window_ = XCreateWindow(dpy, RootWindow(dpy, screen), x, y, static_cast<unsigned>(width), static_cast<unsigned>(height), 0, depth,
                              InputOutput, visual, CWColormap | CWEventMask | CWBackPixel | CWBorderPixel | CWOverrideRedirect,
                              &attributes);
  XSync(dpy, False);
  if (!out.window_ || gLastXError) throw WindowError("XCreateWindow failed (X error " + std::to_string(gLastXError) + ")");
  out.width_ = width;
  out.height_ = height;
  Atom deleteAtom = XInternAtom(dpy, "WM_DELETE_WINDOW", False);
  XSetWMProtocols(dpy, out.window_, &deleteAtom, 1);
  out.deleteAtom_ = deleteAtom;
  out.setTitle(options.title);
  // A held key repeats as presses only, with one release at the end (not a release and a press per repeat).
  XkbSetDetectableAutoRepeat(dpy, True, nullptr);
  XMapRaised(dpy, out.window_);
  if (fullscreen) XSetInputFocus(dpy, out.window_, RevertToParent, CurrentTime);  // override-redirect gets no focus from a WM
  // Wait for the map (a window manager may take a moment); an unmapped window's surface shows nothing.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (;;) {
    XEvent event;
    if (XCheckTypedWindowEvent(dpy, out.window_, MapNotify, &event)) break;
    if (std::chrono::steady_clock::now() > deadline) throw WindowError("the window was not mapped within 5 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return out;
}

X11Window::X11Window(X11Window&& other) noexcept
    : display_(std::exchange(other.display_, nullptr)),
      window_(std::exchange(other.window_, 0)),
      deleteAtom_(other.deleteAtom_),
      width_(other.width_),
      height_(other.height_) {}

X11Window& X11Window::operator=(X11Window&& other) noexcept {
  if (this != &other) {
    if (window_) XDestroyWindow(xlib(display_), window_);
    display_ = std::exchange(other.display_, nullptr);
    window_ = std::exchange(other.window_, 0);
    deleteAtom_ = other.deleteAtom_;
    width_ = other.width_;
    height_ = other.height_;
  }
  return *this;
}

X11Window::~X11Window() {
  if (window_) {
    XDestroyWindow(xlib(display_), window_);
    XFlush(xlib(display_));
  }
}

void X11Window::setTitle(const std::string& title) const {
  Display* dpy = xlib(display_);
  XStoreName(dpy, window_, title.c_str());
  const Atom utf8 = XInternAtom(dpy, "UTF8_STRING", False), netName = XInternAtom(dpy, "_NET_WM_NAME", False);
  XChangeProperty(dpy, window_, netName, utf8, 8, PropModeReplace, reinterpret_cast<const unsigned char*>(title.data()),
                  static_cast<int>(title.size()));
  XFlush(dpy);
}

std::vector<WindowEvent> X11Window::pollEvents() {
  std::vector<WindowEvent> out;
  Display* dpy = xlib(display_);
  while (XPending(dpy) > 0) {
    XEvent event;
    XNextEvent(dpy, &event);
    if (event.xany.window != window_) continue;
    switch (event.type) {
      case KeyPress: out.push_back(keyEvent(WindowEvent::Type::KeyPressed, event.xkey)); break;
      case KeyRelease: out.push_back(keyEvent(WindowEvent::Type::KeyReleased, event.xkey)); break;
      case ButtonPress:
      case ButtonRelease: {
        WindowEvent e{event.type == ButtonPress ? WindowEvent::Type::PointerPressed : WindowEvent::Type::PointerReleased};
        e.x = event.xbutton.x, e.y = event.xbutton.y, e.button = static_cast<int>(event.xbutton.button), e.timeMs = event.xbutton.time;
        out.push_back(e);
        break;
      }
      case MotionNotify: {
        WindowEvent e{WindowEvent::Type::PointerMoved};
        e.x = event.xmotion.x, e.y = event.xmotion.y, e.timeMs = event.xmotion.time;
        out.push_back(e);
        break;
      }
      case ClientMessage:
        if (static_cast<unsigned long>(event.xclient.data.l[0]) == deleteAtom_)
          out.push_back(WindowEvent{WindowEvent::Type::CloseRequested});
        break;
      case ConfigureNotify:
        if (event.xconfigure.width != width_ || event.xconfigure.height != height_) {
          width_ = event.xconfigure.width;
          height_ = event.xconfigure.height;
          WindowEvent e{WindowEvent::Type::Resized};
          e.width = width_, e.height = height_;
          out.push_back(e);
        }
        break;
      default: break;
    }
  }
  return out;
}

}  // namespace sosvr::platform
