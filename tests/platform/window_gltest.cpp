// Windows on a private X server (Xvfb): a GLES 3 context drawing into the window, keys and close requests coming
// back as events, fullscreen on a named monitor, and one clear line for a display or monitor that is not there.
#include <array>
#include <chrono>
#include <thread>

#include <GLES3/gl3.h>
#include <gtest/gtest.h>

#include "sosvr/platform/window_context.hpp"
#include "require.hpp"
#include "xvfb_server.hpp"

namespace sosvr::platform {
namespace {

class Window : public testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new test::XvfbServer(1280, 720); }
  static void TearDownTestSuite() { delete server_; }
  void SetUp() override {
    if (server_->display().empty()) SOSVR_SKIP_UNLESS_REQUIRED(server_->why());
  }
  static WindowOptions options(int w = 320, int h = 200) {
    WindowOptions o;
    o.width = w, o.height = h, o.display = server_->display();
    return o;
  }
  static test::XvfbServer* server_;
};
test::XvfbServer* Window::server_ = nullptr;

// Polls until `count` events have arrived. X events take milliseconds; the 60 s limit is for a hang only (a loaded
// machine or a sanitizer build can delay them past the fixed second this waited before).
std::vector<WindowEvent> waitForEvents(X11Window& window, size_t count) {
  std::vector<WindowEvent> all;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (all.size() < count && std::chrono::steady_clock::now() < deadline) {
    for (const auto& e : window.pollEvents()) all.push_back(e);
    if (all.size() < count) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return all;
}

TEST_F(Window, DrawsWithGles3IntoTheWindowAndPresents) {
  WindowContext context = WindowContext::create(options());
  EXPECT_EQ(context.display().kind(), DisplayKind::X11);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))).rfind("OpenGL ES 3", 0), 0u);
  glViewport(0, 0, 320, 200);
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::array<unsigned char, 4> pixel{};
  glReadPixels(160, 100, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
  EXPECT_NEAR(pixel[0], 64, 1);
  EXPECT_NEAR(pixel[1], 128, 1);
  EXPECT_NEAR(pixel[2], 191, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  context.setSwapInterval(0);
  for (int k = 0; k < 3; ++k) context.swapBuffers();
}

TEST_F(Window, KeysAndACloseRequestArriveAsEvents) {
  WindowContext context = WindowContext::create(options());
  const unsigned long id = context.window().native();
  server_->sendKey(id, "Right");
  server_->sendKey(id, "Left");
  server_->sendKey(id, "Return");
  server_->sendKey(id, "a");
  const auto keys = waitForEvents(context.window(), 4);
  ASSERT_EQ(keys.size(), 4u);
  EXPECT_EQ(keys[0].key, Key::Right);
  EXPECT_EQ(keys[1].key, Key::Left);
  EXPECT_EQ(keys[2].key, Key::Enter);
  EXPECT_EQ(keys[3].key, Key::Character);
  EXPECT_EQ(keys[3].character, 'a');
  // The window manager's close button: WM_DELETE_WINDOW.
  server_->sendClose(id);
  const auto closing = waitForEvents(context.window(), 1);
  ASSERT_EQ(closing.size(), 1u);
  EXPECT_EQ(closing[0].type, WindowEvent::Type::CloseRequested);
}

TEST_F(Window, FullscreenTakesTheNamedMonitorsSize) {
  const auto monitors = X11Connection::open(server_->display()).monitors();
  ASSERT_FALSE(monitors.empty());
  WindowOptions o = options();
  o.monitor = monitors[0].name;
  WindowContext context = WindowContext::create(o);
  EXPECT_EQ(context.window().width(), monitors[0].width);
  EXPECT_EQ(context.window().height(), monitors[0].height);
  EXPECT_EQ(monitors[0].width, 1280);
}

TEST_F(Window, AMissingMonitorOrDisplayIsOneClearLine) {
  WindowOptions o = options();
  o.monitor = "HDMI-9";
  try {
    WindowContext::create(o);
    FAIL() << "no error";
  } catch (const WindowError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("no monitor 'HDMI-9' on this display (there are: ", 0), 0u) << e.what();
  }
  o.monitor.clear();
  o.display = ":4095";
  try {
    WindowContext::create(o);
    FAIL() << "no error";
  } catch (const WindowError& e) {
    EXPECT_STREQ(e.what(), "cannot open X display ':4095'");
  }
}

}  // namespace
}  // namespace sosvr::platform
