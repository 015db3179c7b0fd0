#pragma once
// The renderer's knobs as one table (a row per RenderSettings field): name, command-line flag, range, default and
// help. Validation, the CLI's options, describe(), bench's JSON and the presets all read it, so a new knob is one row.
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

struct Knob {
  enum class Kind {
    Integer,  ///< a whole number in [low, high], or one of `choices` where there are any
    Real,     ///< a finite number in [low, high] ((low, high] when lowOpen)
    Choice,   ///< one of `choices` by name
    Switch,   ///< on or off; the flag turns the default off ("--no-hole-fill")
  };
  std::string_view name;  ///< JSON key and describe() name: "depth_downsample"
  std::string_view flag;  ///< command-line option: "--depth-downsample"
  Kind kind = Kind::Integer;
  std::vector<std::string_view> choices;
  double low = 0.0, high = 0.0;
  bool lowOpen = false;
  std::string_view help;
  std::string (*get)(const RenderSettings&) = nullptr;       ///< the value as text ("4", "0.75", "bicubic", "true")
  void (*put)(RenderSettings&, std::string_view) = nullptr;  ///< sets it from that text, unchecked beyond its type
  /// Real: above this, whole numbers only ("(0, 1] or 2 to 4": eye scale, whose supersampling factors are whole).
  double wholeAbove = std::numeric_limits<double>::infinity();

  /// The allowed values in words, for messages and help: "1, 2 or 4", "0 to 16", "(0, 1]", "on or off".
  std::string rangeText() const;
};

/// Every knob, in the order describe() and the CLI list them.
std::span<const Knob> knobTable();
/// The row of that name or flag; throws sosvr::Error otherwise.
const Knob& knobNamed(std::string_view nameOrFlag);

/// Whether `text` is a value of `knob` within its range.
bool knobAccepts(const Knob& knob, std::string_view text);
/// Sets `knob` from text and checks it: throws sosvr::Error "<flag> must be <range> (got '<text>')".
void setKnob(RenderSettings& settings, const Knob& knob, std::string_view text);
/// Throws sosvr::Error of that form for the first knob out of its range (RenderSettings::validate).
void validateKnobs(const RenderSettings& settings);

/// "depth_downsample 1, binning half, ...": every knob, by name.
std::string describeKnobs(const RenderSettings& settings);
/// The knobs as a JSON object (numbers, names, booleans by kind), e.g. bench's runs[].knobs.
std::string knobsJson(const RenderSettings& settings);
/// Default settings with the knobs a JSON object names set (others keep their defaults); throws sosvr::Error naming
/// an unknown key or a bad value.
RenderSettings knobsFromJson(std::string_view json);
/// The knobs a settings file holds (`--settings F.json`): a knob object as knobsJson writes it, an object whose "knobs"
/// are one (a bench run or preset), or `sosvr analyze --json`'s output (its choice, "cheapest"). Throws sosvr::Error
/// "settings: ..." naming what is wrong.
RenderSettings knobsFromSettingsJson(std::string_view json);
/// The options that give `settings` from the defaults, in the table's order: "--eye-scale 0.5 --binning integer"
/// (only the knobs that differ; a switch that is off is its flag); empty for the defaults.
std::string knobsCommandLine(const RenderSettings& settings);
/// Default settings with name=value pairs applied in order (the presets' rows).
RenderSettings knobsFromPairs(std::span<const std::pair<std::string_view, std::string_view>> pairs);

}  // namespace sosvr
