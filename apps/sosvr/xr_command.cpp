// `sosvr xr`: sosvr as an OpenXR application (any runtime: Monado on Linux, a headset's own). The runtime owns
// tracking, timing and the lenses; sosvr renders the views it asks for into its swapchains.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "command.hpp"
#include "render_knobs.hpp"
#include "sosvr/core/data/interruption.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/openxr_player.hpp"
#include "sosvr/platform/headless_context.hpp"
#include "sosvr/platform/xr/openxr_binding.hpp"
#include "sosvr/platform/xr/openxr_instance.hpp"
#include "sosvr/platform/xr/openxr_session.hpp"

namespace sosvr::app {

namespace {

struct XrOptions {
  std::string sos, scene, sceneSize = "512x256";
  std::string mode = "6";
  RenderKnobs knobs;
  int frames = 0;
  std::string record, json;
  bool noDepth = false;
};

nlohmann::json reportJson(const gles::OpenXrPlayReport& r) {
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [stage, ms] : r.stageMsMedian) stages[gles::stageName(stage)] = ms;
  return {{"runtime", r.runtime},
          {"system", r.system},
          {"space", r.space},
          {"color_format", r.colorFormat},
          {"depth_format", r.depthFormat},
          {"hidden_triangles", r.hiddenTriangles},
          {"view_width", r.viewWidth},
          {"view_height", r.viewHeight},
          {"states", r.states},
          {"display_period_ms", r.displayPeriodMs},
          {"frames_waited", r.framesWaited},
          {"frames_submitted", r.framesSubmitted},
          {"frames_not_rendered", r.framesNotRendered},
          {"frames_late", r.framesLate},
          {"late_measure", r.lateMeasure},
          {"render_ms_median", r.renderMsMedian},
          {"stages_ms_median", stages},
          {"end_reason", r.endReason},
          {"lost", r.lost}};
}

int runXr(const XrOptions& o) {
  if (o.sos.empty() == o.scene.empty()) throw Error("give exactly one of --sos DIR or --scene NAME");
  const RenderSettings settings = o.knobs.settings();
  const RenderMode mode = parseRenderMode(o.mode);
  if (!o.json.empty()) requireWritableOutput(o.json);
  std::optional<StagingDirectory> recording;  // all or nothing, and refused now rather than after the session
  if (!o.record.empty()) recording.emplace(o.record);

  // The runtime first: a missing runtime or extension is one line before any loading.
  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const platform::OpenXrGlesBinding binding = platform::OpenXrGlesBinding::egl(context);
  platform::OpenXrInstanceOptions instanceOptions;
  instanceOptions.required = binding.instanceExtensions();
  instanceOptions.optional = {XR_KHR_COMPOSITION_LAYER_DEPTH_EXTENSION_NAME, XR_KHR_CONVERT_TIMESPEC_TIME_EXTENSION_NAME,
                              XR_KHR_VISIBILITY_MASK_EXTENSION_NAME};
  const platform::OpenXrInstance instance = platform::OpenXrInstance::create(instanceOptions);
  std::printf("OpenXR runtime %s, system %s\n", instance.runtimeName().c_str(), instance.systemName().c_str());

  SosSourceRequest request;
  request.folder = o.sos;
  request.scene = o.scene;
  std::tie(request.width, request.height) = parseSize(o.sceneSize);
  const SosSource source = openSosSource(request);
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  const gles::GpuSosDataset gpu(source.texels,
                                o.knobs.gpuDepth == "float" ? gles::GpuDepthFormat::Float : gles::GpuDepthFormat::InverseU16,
                                gles::colorLevelsFor(settings));

  platform::OpenXrSession session(instance, &binding);
  gles::OpenXrPlayOptions play;
  play.mode = mode;
  play.settings = settings;
  play.frames = o.frames;
  play.submitDepth = !o.noDepth;
  if (recording) play.recordInto = recording->path();
  play.stopRequested = [] { return interruptSignal() != 0; };
  const gles::OpenXrPlayReport report = gles::playOpenXr(session, instance, gpu, play);

  std::printf("%s on %s; views %dx%d %s%s%s; %s space; mode %s, %s\n", o.sos.empty() ? o.scene.c_str() : o.sos.c_str(),
              caps.renderer.c_str(), report.viewWidth, report.viewHeight, report.colorFormat.c_str(),
              report.depthFormat.empty() ? "" : " + depth ", report.depthFormat.c_str(), report.space.c_str(),
              std::string(renderModeName(mode)).c_str(), o.knobs.describe().c_str());
  std::string states;
  for (const std::string& s : report.states) states += (states.empty() ? "" : " > ") + s;
  std::printf("session: %s\n", states.c_str());
  if (report.hiddenTriangles > 0) std::printf("lens visibility mask: %d hidden triangles not shaded\n", report.hiddenTriangles);
  std::printf("frames: %d submitted, %d late (%s), %d not rendered, of %d waited; display period %.1f ms\n", report.framesSubmitted,
              report.framesLate, report.lateMeasure.c_str(), report.framesNotRendered, report.framesWaited, report.displayPeriodMs);
  std::string stages;
  for (const auto& [stage, ms] : report.stageMsMedian) {
    char part[48];
    std::snprintf(part, sizeof part, "%s%s %.1f", stages.empty() ? "" : ", ", gles::stageName(stage), ms);
    stages += part;
  }
  std::printf("render (both views, median): %.1f ms (%s)\n", report.renderMsMedian, stages.c_str());
  // A signal ended the session cleanly, but a stopped run is not a result: nothing is written (exit 130 or 143).
  throwIfInterrupted();
  if (!o.json.empty()) writeJsonFile(o.json, reportJson(report));
  if (recording) {
    recording->commit();
    std::printf("recorded %d frames into %s\n", report.framesSubmitted, o.record.c_str());
  }
  if (report.lost) throw Error(report.endReason);
  return 0;
}

}  // namespace

Command addXrCommand(CLI::App& parent) {
  auto o = std::make_shared<XrOptions>();
  CLI::App* sub =
      parent.add_subcommand("xr", "Run as an OpenXR application: the runtime's head pose and views, rendered into its swapchains");
  auto* sos = sub->add_option("--sos", o->sos, "SOS dataset folder")->check(CLI::ExistingDirectory);
  sub->add_option("--scene", o->scene, "A built-in scene, traced in memory instead of --sos")->excludes(sos);
  sub->add_option("--scene-size", o->sceneSize, "Panorama size WxH for --scene")
      ->capture_default_str()
      ->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--mode", o->mode, "Render mode 1-6 (mono/stereo x 3/5/6-DoF)")
      ->capture_default_str()
      ->check(validatorFrom([](const std::string& v) { parseRenderMode(v); }, "MODE"));
  addRenderKnobs(*sub, o->knobs);
  sub->add_option("--frames", o->frames, "Submit this many frames, then end the session (default: until the runtime ends it)")
      ->check(CLI::Range(1, 100000000));
  sub->add_option("--record", o->record, "Write each submitted view (frame_NNNNN_view_V.png) and views.csv into this folder");
  sub->add_option("--json", o->json, "Write the session's report (states, frames submitted and late, display period, stage times)");
  sub->add_flag("--no-depth", o->noDepth, "Do not submit the merged distance as a depth layer (XR_KHR_composition_layer_depth)");
  return {sub, [o] { return runXr(*o); }};
}

}  // namespace sosvr::app
