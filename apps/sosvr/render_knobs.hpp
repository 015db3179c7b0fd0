#pragma once
// The renderer's knobs as command-line options, shared by `render`, `eval` and `bench`: one option per row of core's
// knob table (flag, help, default and range from the row), plus --preset or --settings, and --gpu-depth.
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "sosvr/core/render/render_settings.hpp"

namespace sosvr::app {

struct RenderKnobs {
  std::string preset;  ///< empty: each knob's default (the paper's algorithm)
  std::string settingsFile;  ///< --settings: knobs from a JSON file (knobsFromSettingsJson), instead of a preset
  std::string gpuDepth = "u16";
  std::map<std::string, std::string, std::less<>> given;  ///< knob name -> the text given on the command line

  /// The preset or the settings file (when given) with the knobs given on the command line over it; throws
  /// sosvr::Error naming the knob when a value is out of range, or the file and what is wrong with it.
  RenderSettings settings() const;
  /// "preset fast: depth_downsample 2, binning integer, ..." (every knob's value).
  std::string describe() const;
};

void addRenderKnobs(CLI::App& app, RenderKnobs& knobs);

}  // namespace sosvr::app
