#include "sosvr/gles/openxr_player.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/gles/depth_submit_pass.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/openxr_poses.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/platform/xr/openxr_swapchain.hpp"

namespace sosvr::gles {

namespace {

using Clock = std::chrono::steady_clock;

// The runtime's depth for a layer: an infinite-far projection from 5 cm (nearer than any SOS content is seen from).
constexpr float kDepthNear = 0.05f;
// A session that does not reach READY in this long is a stuck runtime, not a slow one.
constexpr auto kReadyTimeout = std::chrono::seconds(20);

// The first format of the runtime's list (its preference order) that sosvr can use.
std::optional<int64_t> firstOffered(const std::vector<int64_t>& offered, std::initializer_list<int64_t> usable) {
  for (int64_t f : offered)
    if (std::find(usable.begin(), usable.end(), f) != usable.end()) return f;
  return std::nullopt;
}

RenderTarget foreignTarget(uint32_t texture, int width, int height, GLenum attachment) {
  RenderTarget t;
  t.framebuffer = Framebuffer();
  t.framebuffer.attachForeign(attachment, texture);
  if (attachment == GL_DEPTH_ATTACHMENT) t.framebuffer.setDrawBuffers({GL_NONE});
  t.framebuffer.requireComplete("OpenXR swapchain image");
  t.width = width;
  t.height = height;
  return t;
}

// One view's swapchains and a framebuffer on each of their images.
struct ViewChain {
  platform::OpenXrSwapchain color, depth;
  std::vector<RenderTarget> colorTargets, depthTargets;
};

std::string csvNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

double degrees(double radians) { return radians * 180.0 / M_PI; }

}  // namespace

std::string glFormatName(int64_t format) {
  switch (format) {
    case GL_SRGB8_ALPHA8: return "GL_SRGB8_ALPHA8";
    case GL_SRGB8: return "GL_SRGB8";
    case GL_RGBA8: return "GL_RGBA8";
    case GL_RGBA16F: return "GL_RGBA16F";
    case GL_RGB10_A2: return "GL_RGB10_A2";
    case 0x805B: return "GL_RGBA16";
    case GL_DEPTH_COMPONENT16: return "GL_DEPTH_COMPONENT16";
    case GL_DEPTH_COMPONENT24: return "GL_DEPTH_COMPONENT24";
    case GL_DEPTH_COMPONENT32F: return "GL_DEPTH_COMPONENT32F";
    case GL_DEPTH24_STENCIL8: return "GL_DEPTH24_STENCIL8";
    case GL_DEPTH32F_STENCIL8: return "GL_DEPTH32F_STENCIL8";
    default: {
      char text[24];
      std::snprintf(text, sizeof text, "0x%llx", static_cast<unsigned long long>(format));
      return text;
    }
  }
}

OpenXrPlayReport playOpenXr(platform::OpenXrSession& session, const platform::OpenXrInstance& instance, const GpuSosDataset& dataset,
                            const OpenXrPlayOptions& options) {
  OpenXrPlayReport report;
  report.runtime = instance.runtimeName();
  report.system = instance.systemName();
  report.space = session.baseSpaceType() == XR_REFERENCE_SPACE_TYPE_STAGE ? "stage" : "local";
  const std::vector<int64_t> formats = session.swapchainFormats();
  // sRGB only: the renderer writes linear colour that the image encodes, which is what the runtime then reads.
  const std::optional<int64_t> color = firstOffered(formats, {GL_SRGB8_ALPHA8, GL_SRGB8});
  if (!color) {
    std::string offered;
    for (int64_t f : formats) offered += (offered.empty() ? "" : ", ") + glFormatName(f);
    throw Error("the OpenXR runtime offers no sRGB swapchain format (it offers " + offered + ")");
  }
  std::optional<int64_t> depth;
  if (options.submitDepth && instance.enabled(XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME))
    depth = firstOffered(formats, {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT16});
  report.colorFormat = glFormatName(*color);
  if (depth) report.depthFormat = glFormatName(*depth);

  const auto& configViews = instance.views();
  report.viewWidth = static_cast<int>(configViews[0].recommendedImageRectWidth);
  report.viewHeight = static_cast<int>(configViews[0].recommendedImageRectHeight);
  XrSwapchainUsageFlags colorUsage = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT;
  if (options.recordInto) colorUsage |= XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT;  // read back for the recording
  std::array<ViewChain, 2> chains;
  for (size_t v = 0; v < 2; ++v) {
    const int w = static_cast<int>(configViews[v].recommendedImageRectWidth), h = static_cast<int>(configViews[v].recommendedImageRectHeight);
    ViewChain& chain = chains[v];
    chain.color = platform::OpenXrSwapchain(session.handle(), *color, w, h, colorUsage);
    for (uint32_t image : chain.color.images()) chain.colorTargets.push_back(foreignTarget(image, w, h, GL_COLOR_ATTACHMENT0));
    if (depth) {
      chain.depth = platform::OpenXrSwapchain(session.handle(), *depth, w, h, XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
      for (uint32_t image : chain.depth.images()) chain.depthTargets.push_back(foreignTarget(image, w, h, GL_DEPTH_ATTACHMENT));
    }
  }

  SosRenderer renderer(dataset, options.settings);
  DepthSubmitPass depthPass;
  std::string views = "frame,view,px,py,pz,qx,qy,qz,qw,fov_left,fov_right,fov_up,fov_down,width,height,display_time_ns\n";
  report.lateMeasure = session.now() ? "submitted after the predicted display time (the runtime's clock)"
                                     : "the frame took longer than the predicted display period (no XR_KHR_convert_timespec_time)";

  std::vector<double> periods, renderMs;
  std::map<Stage, std::vector<double>> stageMs;
  bool exitRequested = false;
  const Clock::time_point start = Clock::now();
  while (session.pollEvents()) {
    const bool done = options.frames > 0 && report.framesSubmitted >= options.frames;
    if (!exitRequested && (done || (options.stopRequested && options.stopRequested()))) {
      session.requestExit();
      exitRequested = true;
      continue;
    }
    if (!session.running()) {
      if (report.framesWaited == 0 && Clock::now() - start > kReadyTimeout)
        throw Error("the OpenXR session did not become ready within 20 s (it is " + platform::sessionStateName(session.state()) + ")");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    const XrFrameState frame = session.waitFrame();
    const Clock::time_point frameStart = Clock::now();
    ++report.framesWaited;
    periods.push_back(static_cast<double>(frame.predictedDisplayPeriod) * 1e-6);
    session.beginFrame();

    std::vector<const XrCompositionLayerBaseHeader*> layers;
    auto layer = platform::xrStruct<XrCompositionLayerProjection>(XR_TYPE_COMPOSITION_LAYER_PROJECTION);
    std::array<XrCompositionLayerProjectionView, 2> projected{};
    std::array<XrCompositionLayerDepthInfoKHR, 2> depthInfo{};
    std::optional<std::array<XrView, 2>> located;
    if (frame.shouldRender && session.centreOnHead(frame.predictedDisplayTime)) located = session.locateViews(frame.predictedDisplayTime);
    if (located) {
      const std::array<Pose, 2> eyes = eyePosesFromViews({poseFromXr((*located)[0].pose, "view 0"), poseFromXr((*located)[1].pose, "view 1")}, options.mode);
      double frameMs = 0.0;
      std::map<Stage, double> frameStages;
      for (size_t v = 0; v < 2; ++v) {
        ViewChain& chain = chains[v];
        const EyeCamera eye{eyes[v], fovFromXr((*located)[v].fov), chain.color.width(), chain.color.height()};
        const uint32_t image = chain.color.acquire();
        const EyeStats stats = renderer.renderEye(eye, options.settings, chain.colorTargets[image], RowOrder::BottomUp);
        frameMs += stats.frameMs();
        for (const auto& [stage, ms] : stats.stageMs) frameStages[stage] += ms;
        projected[v] = platform::xrStruct<XrCompositionLayerProjectionView>(XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW);
        projected[v].pose = poseToXr(eyes[v]);  // the pose rendered (after the mode's filter), so the runtime reprojects from it
        projected[v].fov = (*located)[v].fov;
        projected[v].subImage = chain.color.subImage();
        if (depth) {
          const uint32_t depthImage = chain.depth.acquire();
          depthPass.draw(renderer.distanceTexture(), chain.depthTargets[depthImage], eye.fov, kDepthNear, RowOrder::BottomUp);
          depthInfo[v] = platform::xrStruct<XrCompositionLayerDepthInfoKHR>(XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR);
          depthInfo[v].subImage = chain.depth.subImage();
          depthInfo[v].minDepth = 0.0f;
          depthInfo[v].maxDepth = 1.0f;
          depthInfo[v].nearZ = kDepthNear;
          depthInfo[v].farZ = INFINITY;
          projected[v].next = &depthInfo[v];
        }
        if (options.recordInto) {
          char name[48];
          std::snprintf(name, sizeof name, "frame_%05d_view_%zu.png", report.framesSubmitted, v);
          writeColorImage(*options.recordInto / name, renderer.readColor());
          const Pose& p = eyes[v];
          const Fov& f = eye.fov;
          views += std::to_string(report.framesSubmitted);
          views += ',';
          views += std::to_string(v);
          for (double value : {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w,
                               degrees(f.angleLeft), degrees(f.angleRight), degrees(f.angleUp), degrees(f.angleDown)}) {
            views += ',';
            views += csvNumber(value);
          }
          for (long long value : {static_cast<long long>(eye.width), static_cast<long long>(eye.height),
                                  static_cast<long long>(frame.predictedDisplayTime)}) {
            views += ',';
            views += std::to_string(value);
          }
          views += '\n';
        }
        SOSVR_GL_CHECK("OpenXR view");
        chain.color.release();
        if (depth) chain.depth.release();
      }
      layer.space = session.worldSpace();
      layer.viewCount = 2;
      layer.views = projected.data();
      layers.push_back(reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer));
      renderMs.push_back(frameMs);
      for (const auto& [stage, ms] : frameStages) stageMs[stage].push_back(ms);
    }
    session.endFrame(frame.predictedDisplayTime, layers);
    if (!located) {
      ++report.framesNotRendered;
      continue;
    }
    const std::optional<XrTime> now = session.now();
    const bool late = now ? *now > frame.predictedDisplayTime
                          : std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count() > periods.back();
    if (late) ++report.framesLate;
    if (options.onFrame) options.onFrame(report.framesSubmitted);
    ++report.framesSubmitted;
  }

  for (XrSessionState s : session.stateHistory()) report.states.push_back(platform::sessionStateName(s));
  report.endReason = session.endReason();
  report.lost = session.lost();
  if (!periods.empty()) report.displayPeriodMs = median(periods);
  if (!renderMs.empty()) report.renderMsMedian = median(renderMs);
  for (const auto& [stage, values] : stageMs) report.stageMsMedian[stage] = median(values);
  if (options.recordInto) {
    const std::filesystem::path csvPath = *options.recordInto / "views.csv";
    std::ofstream csv(csvPath);
    csv << views;
    if (!csv.flush()) throw Error("cannot write " + csvPath.string());
  }
  return report;
}

}  // namespace sosvr::gles
