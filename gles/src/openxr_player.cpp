#include "sosvr/gles/openxr_player.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/duration_histogram.hpp"
#include "sosvr/gles/depth_submit_pass.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/openxr_poses.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_output.hpp"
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

namespace {

// One view's submission this frame: its projection view and, where depth goes too, the depth info it points at.
struct SubmittedView {
  XrCompositionLayerProjectionView view = platform::xrStruct<XrCompositionLayerProjectionView>(XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW);
  XrCompositionLayerDepthInfoKHR depth = platform::xrStruct<XrCompositionLayerDepthInfoKHR>(XR_TYPE_COMPOSITION_LAYER_DEPTH_INFO_KHR);
};

class FrameLoop {
 public:
  FrameLoop(platform::OpenXrSession& session, const platform::OpenXrInstance& instance, const GpuSosDataset& dataset,
            const OpenXrPlayOptions& options)
      : session_(session), options_(options), renderer_(dataset, options.settings) {
    renderer_.prepare(options.settings);  // built now, not in the first frame the compositor waits for
    report_.runtime = instance.runtimeName();
    report_.system = instance.systemName();
    report_.space = session.baseSpaceType() == XR_REFERENCE_SPACE_TYPE_STAGE ? "stage" : "local";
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
    report_.colorFormat = glFormatName(*color);
    if (depth) report_.depthFormat = glFormatName(*depth);
    const auto& configViews = instance.views();
    report_.viewWidth = static_cast<int>(configViews[0].recommendedImageRectWidth);
    report_.viewHeight = static_cast<int>(configViews[0].recommendedImageRectHeight);
    XrSwapchainUsageFlags colorUsage = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT;
    if (options.recordInto) colorUsage |= XR_SWAPCHAIN_USAGE_TRANSFER_SRC_BIT;  // read back for the recording
    for (size_t v = 0; v < 2; ++v) {
      const int w = static_cast<int>(configViews[v].recommendedImageRectWidth),
                h = static_cast<int>(configViews[v].recommendedImageRectHeight);
      ViewChain& chain = chains_[v];
      chain.color = platform::OpenXrSwapchain(session.handle(), *color, w, h, colorUsage);
      for (uint32_t image : chain.color.images()) chain.colorTargets.push_back(foreignTarget(image, w, h, GL_COLOR_ATTACHMENT0));
      if (!depth) continue;
      chain.depth = platform::OpenXrSwapchain(session.handle(), *depth, w, h, XR_SWAPCHAIN_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
      for (uint32_t image : chain.depth.images()) chain.depthTargets.push_back(foreignTarget(image, w, h, GL_DEPTH_ATTACHMENT));
    }
    // Each view into its swapchain image, where the runtime puts it each frame (setEye); its hidden area the
    // runtime's own triangles, exact for the image it composites (no margin: it samples nothing beyond them).
    StereoLayout layout;
    for (const ViewChain& chain : chains_) layout.eyes.push_back({Fov{}, chain.color.width(), chain.color.height(), {}, {}});
    layout.hidden = [this](int side, int, int, double) { return hiddenTriangles_[static_cast<size_t>(side)]; };
    output_.emplace(std::move(layout));
    loadVisibilityMasks();
    report_.lateMeasure = session.now() ? "submitted after the predicted display time (the runtime's clock)"
                                        : "the frame took longer than the predicted display period (no XR_KHR_convert_timespec_time)";
  }

  OpenXrPlayReport run() {
    const Clock::time_point start = Clock::now();
    while (session_.pollEvents()) {
      const bool done = options_.frames > 0 && report_.framesSubmitted >= options_.frames;
      if (!exitRequested_ && (done || (options_.stopRequested && options_.stopRequested()))) {
        session_.requestExit();
        exitRequested_ = true;
        continue;
      }
      if (session_.running()) {
        frame();
        continue;
      }
      if (report_.framesWaited == 0 && Clock::now() - start > kReadyTimeout)
        throw Error("the OpenXR session did not become ready within 20 s (it is " + platform::sessionStateName(session_.state()) + ")");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return finish();
  }

 private:
  // The lens's hidden area per view (XR_KHR_visibility_mask), fetched again whenever the runtime says it changed.
  void loadVisibilityMasks() {
    report_.hiddenTriangles = 0;
    for (uint32_t v = 0; v < 2; ++v) {
      std::vector<glm::vec2>& triangles = hiddenTriangles_[v];
      triangles.clear();
      for (const XrVector2f& p : session_.hiddenTriangles(v)) triangles.emplace_back(p.x, p.y);
      report_.hiddenTriangles += static_cast<int>(triangles.size() / 3);
    }
    output_->invalidateHiddenAreas();
  }

  // xrWaitFrame, the views rendered where the runtime wants them and tracks the head, xrEndFrame.
  void frame() {
    if (session_.takeVisibilityMaskChange()) loadVisibilityMasks();
    const XrFrameState frame = session_.waitFrame();
    const Clock::time_point frameStart = Clock::now();
    ++report_.framesWaited;
    const double periodMs = static_cast<double>(frame.predictedDisplayPeriod) * 1e-6;
    periods_.add(periodMs);
    session_.beginFrame();
    // Once the exit is asked for, frames go on until the runtime stops the session, empty: --frames N submits N.
    std::optional<std::array<XrView, 2>> located;
    if (frame.shouldRender && !exitRequested_ && session_.centreOnHead(frame.predictedDisplayTime))
      located = session_.locateViews(frame.predictedDisplayTime);
    if (!located) {
      session_.endFrame(frame.predictedDisplayTime, {});
      if (!exitRequested_) ++report_.framesNotRendered;
      return;
    }
    const std::array<Pose, 2> eyes =
        eyePosesFromViews({poseFromXr((*located)[0].pose, "view 0"), poseFromXr((*located)[1].pose, "view 1")}, options_.mode);
    std::array<SubmittedView, 2> submitted;
    double frameMs = 0.0;
    std::map<Stage, double> frameStages;
    for (size_t v = 0; v < 2; ++v) {
      const EyeStats stats = renderView(v, eyes[v], (*located)[v].fov, frame.predictedDisplayTime, submitted[v]);
      frameMs += stats.frameMs();
      for (const auto& [stage, ms] : stats.stageMs) frameStages[stage] += ms;
    }
    std::array<XrCompositionLayerProjectionView, 2> views{submitted[0].view, submitted[1].view};
    auto layer = platform::xrStruct<XrCompositionLayerProjection>(XR_TYPE_COMPOSITION_LAYER_PROJECTION);
    layer.space = session_.worldSpace();
    layer.viewCount = 2;
    layer.views = views.data();
    session_.endFrame(frame.predictedDisplayTime, {reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)});
    renderMs_.add(frameMs);
    for (const auto& [stage, ms] : frameStages) stageMs_[stage].add(ms);
    const std::optional<XrTime> now = session_.now();
    const bool late = now ? *now > frame.predictedDisplayTime
                          : std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count() > periodMs;
    report_.framesLate += late;
    ++report_.framesSubmitted;
  }

  // One view into its swapchain image (and its distance into the depth image), released before xrEndFrame.
  EyeStats renderView(size_t v, const Pose& eyePose, const XrFovf& fov, XrTime displayTime, SubmittedView& out) {
    ViewChain& chain = chains_[v];
    const int side = static_cast<int>(v);
    output_->setEye(side, fovFromXr(fov), chain.color.width(), chain.color.height());
    const EyeCamera eye = output_->camera(side, eyePose);
    const uint32_t image = chain.color.acquire();
    const EyeStats stats = output_->renderEye(renderer_, side, eyePose, options_.settings, &chain.colorTargets[image], RowOrder::BottomUp);
    out.view.pose = poseToXr(eyePose);  // the pose rendered (after the mode's filter), so the runtime reprojects from it
    out.view.fov = fov;
    out.view.subImage = chain.color.subImage();
    if (chain.depth.handle() != XR_NULL_HANDLE) {
      const uint32_t depthImage = chain.depth.acquire();
      depthPass_.draw(renderer_.distanceTexture(), chain.depthTargets[depthImage], eye.fov, kDepthNear, RowOrder::BottomUp);
      out.depth.subImage = chain.depth.subImage();
      out.depth.minDepth = 0.0f;
      out.depth.maxDepth = 1.0f;
      out.depth.nearZ = kDepthNear;
      out.depth.farZ = INFINITY;
      out.view.next = &out.depth;
    }
    if (options_.recordInto) record(v, eye, displayTime);
    SOSVR_GL_CHECK("OpenXR view");
    chain.color.release();
    if (chain.depth.handle() != XR_NULL_HANDLE) chain.depth.release();
    return stats;
  }

  // The view as submitted (read back from the swapchain image) and its row of views.csv.
  void record(size_t v, const EyeCamera& eye, XrTime displayTime) {
    char name[48];
    std::snprintf(name, sizeof name, "frame_%05d_view_%zu.png", report_.framesSubmitted, v);
    writeColorImage(*options_.recordInto / name, renderer_.readColor());
    const Pose& p = eye.pose;
    const Fov& f = eye.fov;
    views_ += std::to_string(report_.framesSubmitted);
    views_ += ',';
    views_ += std::to_string(v);
    for (double value : {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w,
                         degrees(f.angleLeft), degrees(f.angleRight), degrees(f.angleUp), degrees(f.angleDown)}) {
      views_ += ',';
      views_ += csvNumber(value);
    }
    for (long long value : {static_cast<long long>(eye.width), static_cast<long long>(eye.height), static_cast<long long>(displayTime)}) {
      views_ += ',';
      views_ += std::to_string(value);
    }
    views_ += '\n';
  }

  OpenXrPlayReport finish() {
    for (XrSessionState s : session_.stateHistory()) report_.states.push_back(platform::sessionStateName(s));
    report_.endReason = session_.endReason();
    report_.lost = session_.lost();
    if (!periods_.empty()) report_.displayPeriodMs = periods_.percentileMs(0.5);
    if (!renderMs_.empty()) report_.renderMsMedian = renderMs_.percentileMs(0.5);
    for (const auto& [stage, times] : stageMs_) report_.stageMsMedian[stage] = times.percentileMs(0.5);
    if (options_.recordInto) {
      const std::filesystem::path csvPath = *options_.recordInto / "views.csv";
      std::ofstream csv(csvPath);
      csv << views_;
      if (!csv.flush()) throw Error("cannot write " + csvPath.string());
    }
    return report_;
  }

  platform::OpenXrSession& session_;
  const OpenXrPlayOptions& options_;
  std::array<ViewChain, 2> chains_;
  SosRenderer renderer_;
  DepthSubmitPass depthPass_;
  OpenXrPlayReport report_;
  std::string views_ = "frame,view,px,py,pz,qx,qy,qz,qw,fov_left,fov_right,fov_up,fov_down,width,height,display_time_ns\n";
  DurationHistogram periods_, renderMs_;  // fixed memory however long the session runs
  std::map<Stage, DurationHistogram> stageMs_;
  bool exitRequested_ = false;
  std::array<std::vector<glm::vec2>, 2> hiddenTriangles_;  // each view's, as the runtime last gave them
  std::optional<StereoOutput> output_;                     // the two views (made once the swapchains are)
};

}  // namespace

OpenXrPlayReport playOpenXr(platform::OpenXrSession& session, const platform::OpenXrInstance& instance, const GpuSosDataset& dataset,
                            const OpenXrPlayOptions& options) {
  return FrameLoop(session, instance, dataset, options).run();
}

}  // namespace sosvr::gles
