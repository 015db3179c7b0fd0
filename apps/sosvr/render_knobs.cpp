#include "render_knobs.hpp"

#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/render_presets.hpp"

namespace sosvr::app {

RenderSettings RenderKnobs::settings() const {
  RenderSettings s = preset.empty() ? RenderSettings{} : renderPreset(preset).settings;
  for (const auto& [name, text] : given) setKnob(s, knobNamed(name), text);
  s.validate();
  return s;
}

std::string RenderKnobs::describe() const { return (preset.empty() ? "" : "preset " + preset + ": ") + describeKnobs(settings()); }

void addRenderKnobs(CLI::App& app, RenderKnobs& k) {
  app.add_option("--preset", k.preset, "Start from a measured point of the speed/accuracy front: quality (supersampled 3x with the footprint-aware lookup: silhouettes blended by coverage; a softer view-dependent blend; holes filled from the background), balanced or fast; knobs given as well apply over it")->check(CLI::IsMember({"quality", "balanced", "fast"}));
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
