#include "xvfb_server.hpp"

#include <X11/Xlib.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace sosvr::test {

XvfbServer::XvfbServer(int width, int height) {
  int pipeFds[2];
  if (pipe(pipeFds) != 0) {
    why_ = "pipe() failed";
    return;
  }
  const std::string fd = std::to_string(pipeFds[1]);
  const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
  std::vector<std::string> args = {"Xvfb", "-displayfd", fd, "-screen", "0", screen, "-nolisten", "tcp", "-noreset", "+extension", "RANDR"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);  // Xvfb's start-up chatter
  const int spawned = posix_spawnp(&pid_, "Xvfb", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipeFds[1]);
  if (spawned != 0) {
    pid_ = -1;
    close(pipeFds[0]);
    why_ = "Xvfb is not installed (Debian package xvfb)";
    return;
  }
  // Xvfb writes the display number and a newline once it accepts connections, or exits (the pipe then reads as
  // closed). Waited for as long as that takes on a loaded machine or under a sanitizer: only a hung server reaches
  // the limit.
  constexpr int kHangMs = 180000;
  std::string number;
  pollfd p{pipeFds[0], POLLIN, 0};
  bool closed = false;
  while (number.find('\n') == std::string::npos && poll(&p, 1, kHangMs) > 0) {
    char buffer[16];
    const ssize_t n = read(pipeFds[0], buffer, sizeof buffer);
    if (n <= 0) {
      closed = true;
      break;
    }
    number.append(buffer, static_cast<size_t>(n));
  }
  close(pipeFds[0]);
  if (number.find('\n') == std::string::npos) {
    int status = 0;
    if (closed) {
      kill(pid_, SIGTERM);  // in case it closed the pipe without exiting
      waitpid(pid_, &status, 0);
      pid_ = -1;
      why_ = "Xvfb exited before reporting a display (wait status " + std::to_string(status) + ")";
    } else {
      why_ = "Xvfb did not report a display within " + std::to_string(kHangMs / 1000) + " s (hung)";
    }
    return;
  }
  display_ = number.substr(0, number.find('\n'));
  display_.insert(display_.begin(), ':');
}

XvfbServer::~XvfbServer() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
}

void XvfbServer::sendKey(unsigned long window, const char* keysym, bool release, unsigned long timeMs) const {
  Display* dpy = XOpenDisplay(display_.c_str());
  if (!dpy) return;
  XEvent event{};
  event.xkey.type = release ? KeyRelease : KeyPress;
  event.xkey.time = timeMs;
  event.xkey.display = dpy;
  event.xkey.window = window;
  event.xkey.root = DefaultRootWindow(dpy);
  event.xkey.keycode = XKeysymToKeycode(dpy, XStringToKeysym(keysym));
  event.xkey.same_screen = True;
  XSendEvent(dpy, window, True, release ? KeyReleaseMask : KeyPressMask, &event);
  XCloseDisplay(dpy);
}

void XvfbServer::sendPointer(unsigned long window, Pointer what, int x, int y, int button, unsigned long timeMs) const {
  Display* dpy = XOpenDisplay(display_.c_str());
  if (!dpy) return;
  XEvent event{};
  long mask = 0;
  if (what == Pointer::Move) {
    event.xmotion.type = MotionNotify;
    event.xmotion.window = window;
    event.xmotion.x = x, event.xmotion.y = y;
    event.xmotion.time = timeMs;
    event.xmotion.same_screen = True;
    mask = PointerMotionMask;
  } else {
    event.xbutton.type = what == Pointer::Press ? ButtonPress : ButtonRelease;
    event.xbutton.window = window;
    event.xbutton.x = x, event.xbutton.y = y;
    event.xbutton.button = static_cast<unsigned>(button);
    event.xbutton.time = timeMs;
    event.xbutton.same_screen = True;
    mask = what == Pointer::Press ? ButtonPressMask : ButtonReleaseMask;
  }
  XSendEvent(dpy, window, True, mask, &event);
  XCloseDisplay(dpy);
}

void XvfbServer::sendClose(unsigned long window) const {
  Display* dpy = XOpenDisplay(display_.c_str());
  if (!dpy) return;
  XEvent close{};
  close.xclient.type = ClientMessage;
  close.xclient.window = window;
  close.xclient.message_type = XInternAtom(dpy, "WM_PROTOCOLS", False);
  close.xclient.format = 32;
  close.xclient.data.l[0] = static_cast<long>(XInternAtom(dpy, "WM_DELETE_WINDOW", False));
  XSendEvent(dpy, window, False, NoEventMask, &close);
  XCloseDisplay(dpy);
}

std::pair<unsigned long, std::string> XvfbServer::findWindow(const std::string& prefix) const {
  Display* dpy = XOpenDisplay(display_.c_str());
  if (!dpy) return {0, ""};
  Window root = 0, parent = 0, *children = nullptr;
  unsigned count = 0;
  std::pair<unsigned long, std::string> found{0, ""};
  if (XQueryTree(dpy, DefaultRootWindow(dpy), &root, &parent, &children, &count)) {
    for (unsigned i = 0; i < count && !found.first; ++i) {
      char* name = nullptr;
      if (XFetchName(dpy, children[i], &name) && name) {
        const std::string title(name);
        if (title.rfind(prefix, 0) == 0) found = {children[i], title};
        XFree(name);
      }
    }
    if (children) XFree(children);
  }
  XCloseDisplay(dpy);
  return found;
}

}  // namespace sosvr::test
