#include "render_knobs.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/render_presets.hpp"

namespace sosvr::app {

namespace {

RenderSettings readSettingsFile(const std::string& path) {
  const std::vector<std::byte> bytes = readFileBytes(path);
  try {
    return knobsFromSettingsJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

}  // namespace

RenderSettings RenderKnobs::settings() const {
  RenderSettings s = !settingsFile.empty() ? readSettingsFile(settingsFile)
                     : preset.empty()      ? RenderSettings{}
                                           : renderPreset(preset).settings;
  for (const auto& [name, text] : given) setKnob(s, knobNamed(name), text);
  s.validate();
  return s;
}

std::string RenderKnobs::describe() const {
  const std::string from = !settingsFile.empty() ? "settings " + settingsFile + ": " : preset.empty() ? "" : "preset " + preset + ": ";
  return from + describeKnobs(settings());
}

void addRenderKnobs(CLI::App& app, RenderKnobs& k) {
  CLI::Option* preset = app.add_option("--preset", k.preset, "Start from a measured point of the speed/accuracy front: quality (supersampled 3x with the footprint-aware lookup: silhouettes blended by coverage; a softer view-dependent blend; holes filled from the background), balanced or fast; knobs given as well apply over it")->check(CLI::IsMember({"quality", "balanced", "fast"}));
  app.add_option("--settings", k.settingsFile,
                 "Start from the knobs in a JSON file: `sosvr analyze --json`'s output (its choice), a bench run or preset, or a knob "
                 "object; knobs given as well apply over it")
      ->excludes(preset);
  const RenderSettings defaults;
  for (const Knob& knob : knobTable()) {
    const std::string name(knob.name);
    if (knob.kind == Knob::Kind::Switch) {
      app.add_flag_callback(std::string(knob.flag), [&k, name] { k.given[name] = "false"; }, std::string(knob.help));
      continue;
    }
    // The row checks the value (CLI's message names the flag); the text is kept and applied over the preset.
    CLI::Validator inRange(
        [&knob](std::string& text) {
          return knobAccepts(knob, text) ? std::string() : "must be " + knob.rangeText() + ", not '" + text + "'";
        },
        knob.rangeText());
    app.add_option_function<std::string>(std::string(knob.flag), [&k, name](const std::string& text) { k.given[name] = text; },
                                         std::string(knob.help))
        ->default_str(knob.get(defaults))
        ->check(inRange);
  }
  app.add_option("--gpu-depth", k.gpuDepth, "Depth texture format: u16 (inverse, 2 bytes) or float")->capture_default_str()->check(CLI::IsMember({"u16", "float"}));
}

}  // namespace sosvr::app
