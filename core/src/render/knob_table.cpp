#include "sosvr/core/render/knob_table.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

using Kind = Knob::Kind;

std::string numberText(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;  // shortest text that reads back exactly
  return std::string(text, end);
}

std::optional<double> parseNumber(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<int> parseInteger(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The text → field half of a row: a type error here, the range check in setKnob.
int integerOf(std::string_view text) {
  const auto v = parseInteger(text);
  if (!v) throw Error("'" + std::string(text) + "' is not a whole number");
  return *v;
}
double realOf(std::string_view text) {
  const auto v = parseNumber(text);
  if (!v) throw Error("'" + std::string(text) + "' is not a number");
  return *v;
}
bool switchOf(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  throw Error("'" + std::string(text) + "' is not true or false");
}
std::string switchText(bool on) { return on ? "true" : "false"; }

// Built on first use (not at static initialisation: the presets read it from another file's statics).
const std::array<Knob, 21>& knobRows() {
  static const std::array<Knob, 21> rows = {{
    {"depth_downsample", "--depth-downsample", Kind::Integer, {"1", "2", "4", "8"}, 1, 8, false,
     "Splat every n-th depth sample per axis (fewer, larger points)",
     [](const RenderSettings& s) { return std::to_string(s.depthDownsample); },
     [](RenderSettings& s, std::string_view t) { s.depthDownsample = integerOf(t); }},
    {"edge_density", "--edge-density", Kind::Choice, {"downsampled", "full"}, 0, 0, false,
     "With --depth-downsample 2, 4 or 8: depth edges downsampled like the rest, or splatted at every sample (silhouettes "
     "where the full splat puts them; only smooth surfaces take fewer points)",
     [](const RenderSettings& s) { return std::string(edgeDensityName(s.edgeDensity)); },
     [](RenderSettings& s, std::string_view t) { s.edgeDensity = parseEdgeDensity(t); }},
    {"binning", "--binning", Kind::Choice, {"half", "integer"}, 0, 0, false,
     "Splat target: half (2x per axis, the paper's) or integer (1x)",
     [](const RenderSettings& s) { return std::string(binningName(s.binning)); },
     [](RenderSettings& s, std::string_view t) { s.binning = parseBinning(t); }},
    {"closing_radius", "--closing-radius", Kind::Integer, {}, 0, 16, false, "Morphological closing radius (binned pixels)",
     [](const RenderSettings& s) { return std::to_string(s.closingRadius); },
     [](RenderSettings& s, std::string_view t) { s.closingRadius = integerOf(t); }},
    {"filter", "--filter", Kind::Choice, {"nearest", "bilinear", "bicubic"}, 0, 0, false, "Colour lookup filter",
     [](const RenderSettings& s) { return std::string(lookupFilterName(s.filter)); },
     [](RenderSettings& s, std::string_view t) { s.filter = parseLookupFilter(t); }},
    {"footprint", "--footprint", Kind::Choice, {"off", "trilinear"}, 0, 0, false,
     "Colour read at the eye pixel's footprint: off (the panorama itself, the paper's) or trilinear (the mip chain "
     "where a pixel covers more than two texels; a third more colour memory, 8 more colour reads per hypothesis)",
     [](const RenderSettings& s) { return std::string(footprintName(s.footprint)); },
     [](RenderSettings& s, std::string_view t) { s.footprint = parseFootprint(t); }},
    {"hypotheses", "--hypotheses", Kind::Integer, {"1", "2", "4"}, 1, 4, false, "Panoramas used: 4, or the nearest 2 or 1",
     [](const RenderSettings& s) { return std::to_string(s.hypotheses); },
     [](RenderSettings& s, std::string_view t) { s.hypotheses = integerOf(t); }},
    {"eye_scale", "--eye-scale", Kind::Real, {}, 0.0, 4.0, true,
     "Internal resolution relative to the output; 2, 3 or 4 supersample (silhouette pixels average their footprint, "
     "the rest keep their centre: the factor squared in time and target memory)",
     [](const RenderSettings& s) { return numberText(s.eyeScale); },
     [](RenderSettings& s, std::string_view t) { s.eyeScale = realOf(t); }, 1.0},
    {"beta", "--beta", Kind::Real, {}, 0.0, 1e4, false, "Softmax sharpness of the view-dependent blend (1/m)",
     [](const RenderSettings& s) { return numberText(s.beta); },
     [](RenderSettings& s, std::string_view t) { s.beta = realOf(t); }},
    {"depth_tolerance", "--tolerance", Kind::Real, {}, 0.0, 10.0, false, "Relative depth tolerance for blending hypotheses",
     [](const RenderSettings& s) { return numberText(s.depthTolerance); },
     [](RenderSettings& s, std::string_view t) { s.depthTolerance = realOf(t); }},
    {"refine", "--refine", Kind::Integer, {}, 0, 8, false, "Depth refinement steps per hypothesis in the merge",
     [](const RenderSettings& s) { return std::to_string(s.refineIterations); },
     [](RenderSettings& s, std::string_view t) { s.refineIterations = integerOf(t); }},
    {"max_point_size", "--max-point-size", Kind::Integer, {}, 1, 64, false, "Largest splat (binned pixels)",
     [](const RenderSettings& s) { return std::to_string(s.maxPointSize); },
     [](RenderSettings& s, std::string_view t) { s.maxPointSize = integerOf(t); }},
    {"splat_targets", "--splat-targets", Kind::Choice, {"sequential", "packed"}, 0, 0, false,
     "Splat distances: sequential (the depth buffer alone, one hypothesis at a time, each closed into its channel) or "
     "packed (one binned RGBA32F target holding all four, closed once: twice the render-target memory, the same "
     "distances to 1e-5)",
     [](const RenderSettings& s) { return std::string(splatTargetsName(s.splatTargets)); },
     [](RenderSettings& s, std::string_view t) { s.splatTargets = parseSplatTargets(t); }},
    {"target_precision", "--target-precision", Kind::Choice, {"float", "half"}, 0, 0, false,
     "Distance targets: float (32-bit) or half (16-bit float splat and hypothesis targets, 16-bit depth: 40% less "
     "render-target memory and bandwidth, distances to about 4e-4)",
     [](const RenderSettings& s) { return std::string(targetPrecisionName(s.targetPrecision)); },
     [](RenderSettings& s, std::string_view t) { s.targetPrecision = parseTargetPrecision(t); }},
    {"hole_fill", "--no-hole-fill", Kind::Switch, {}, 0, 0, false, "Leave holes black",
     [](const RenderSettings& s) { return switchText(s.holeFill); },
     [](RenderSettings& s, std::string_view t) { s.holeFill = switchOf(t); }},
    {"hole_fill_from", "--hole-fill-from", Kind::Choice, {"all", "background"}, 0, 0, false,
     "Where a hole's colour comes from: all (the covered pixels around it, weighted by distance) or background (at "
     "each push-pull level only the farthest surface: a disocclusion takes what it uncovers, not the occluder)",
     [](const RenderSettings& s) { return std::string(holeFillFromName(s.holeFillFrom)); },
     [](RenderSettings& s, std::string_view t) { s.holeFillFrom = parseHoleFillFrom(t); }},
    {"cull_tiles", "--no-cull", Kind::Switch, {}, 0, 0, false, "Splat tiles outside the frustum too (for measuring the culling)",
     [](const RenderSettings& s) { return switchText(s.cullTiles); },
     [](RenderSettings& s, std::string_view t) { s.cullTiles = switchOf(t); }},
    {"sample_lists", "--no-sample-lists", Kind::Switch, {}, 0, 0, false,
     "Splat every sample of the drawn tiles, infinite ones too (for measuring the finite-sample lists)",
     [](const RenderSettings& s) { return switchText(s.listFiniteSamples); },
     [](RenderSettings& s, std::string_view t) { s.listFiniteSamples = switchOf(t); }},
    {"skip_far_field", "--no-far-field-skip", Kind::Switch, {}, 0, 0, false, "Splat far-field tiles too (for measuring the skip)",
     [](const RenderSettings& s) { return switchText(s.skipFarField); },
     [](RenderSettings& s, std::string_view t) { s.skipFarField = switchOf(t); }},
    {"closing_mask", "--no-closing-mask", Kind::Switch, {}, 0, 0, false,
     "Close every eye pixel, the far field too (for measuring the closing's mask)",
     [](const RenderSettings& s) { return switchText(s.maskClosing); },
     [](RenderSettings& s, std::string_view t) { s.maskClosing = switchOf(t); }},
    {"pixel_classes", "--no-pixel-classes", Kind::Switch, {}, 0, 0, false,
     "Merge every pixel with the whole merge (for measuring the classes)",
     [](const RenderSettings& s) { return switchText(s.classifyPixels); },
     [](RenderSettings& s, std::string_view t) { s.classifyPixels = switchOf(t); }},
  }};
  return rows;
}

bool inRangeText(const Knob& knob, std::string_view text) {
  switch (knob.kind) {
    case Kind::Integer: {
      const auto v = parseInteger(text);
      if (!v) return false;
      if (!knob.choices.empty()) {
        for (const auto c : knob.choices)
          if (c == text) return true;
        return false;
      }
      return *v >= knob.low && *v <= knob.high;
    }
    case Kind::Real: {
      const auto v = parseNumber(text);
      return v && std::isfinite(*v) && (knob.lowOpen ? *v > knob.low : *v >= knob.low) && *v <= knob.high &&
             (*v <= knob.wholeAbove || *v == std::floor(*v));
    }
    case Kind::Choice:
      for (const auto c : knob.choices)
        if (c == text) return true;
      return false;
    case Kind::Switch: return text == "true" || text == "false";
  }
  return false;
}

[[noreturn]] void outOfRange(const Knob& knob, std::string_view text) {
  throw Error(std::string(knob.name) + " (" + std::string(knob.flag) + ") must be " + knob.rangeText() + ", not '" +
              std::string(text) + "'");
}

}  // namespace

std::string Knob::rangeText() const {
  auto list = [&] {
    std::string out;
    for (size_t i = 0; i < choices.size(); ++i) out += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + std::string(choices[i]);
    return out;
  };
  switch (kind) {
    case Kind::Integer: return choices.empty() ? numberText(low) + " to " + numberText(high) : list();
    case Kind::Real: {
      if (!(wholeAbove < high)) return std::string(lowOpen ? "in (" : "in [") + numberText(low) + ", " + numberText(high) + "]";
      return std::string(lowOpen ? "in (" : "in [") + numberText(low) + ", " + numberText(wholeAbove) + "] or " +
             numberText(std::floor(wholeAbove) + 1) + " to " + numberText(high);
    }
    case Kind::Choice: return list();
    case Kind::Switch: return "true or false";
  }
  return "";
}

bool knobAccepts(const Knob& knob, std::string_view text) { return inRangeText(knob, text); }

std::span<const Knob> knobTable() { return knobRows(); }

const Knob& knobNamed(std::string_view key) {
  for (const Knob& k : knobRows())
    if (k.name == key || k.flag == key) return k;
  std::string names;
  for (const Knob& k : knobRows()) names += (names.empty() ? "" : ", ") + std::string(k.name);
  throw Error("unknown knob '" + std::string(key) + "' (knobs: " + names + ")");
}

void setKnob(RenderSettings& settings, const Knob& knob, std::string_view text) {
  if (!knobAccepts(knob, text)) outOfRange(knob, text);
  knob.put(settings, text);
}

void validateKnobs(const RenderSettings& settings) {
  for (const Knob& knob : knobRows()) {
    const std::string text = knob.get(settings);
    if (!knobAccepts(knob, text)) outOfRange(knob, text);
  }
}

std::string describeKnobs(const RenderSettings& settings) {
  std::string out;
  for (const Knob& knob : knobRows()) out += (out.empty() ? "" : ", ") + std::string(knob.name) + " " + knob.get(settings);
  return out;
}

std::string knobsJson(const RenderSettings& settings) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const Knob& knob : knobRows()) {
    const std::string text = knob.get(settings);
    switch (knob.kind) {
      case Kind::Integer: out[std::string(knob.name)] = *parseInteger(text); break;
      case Kind::Real: out[std::string(knob.name)] = *parseNumber(text); break;
      case Kind::Choice: out[std::string(knob.name)] = text; break;
      case Kind::Switch: out[std::string(knob.name)] = text == "true"; break;
    }
  }
  return out.dump();
}

RenderSettings knobsFromJson(std::string_view json) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("knobs: not JSON (") + e.what() + ")");
  }
  if (!doc.is_object()) throw Error("knobs: expected a JSON object of knob names");
  RenderSettings s;
  for (const auto& [key, value] : doc.items()) {
    const Knob& knob = knobNamed(key);
    std::string text;
    const bool fits = (knob.kind == Kind::Integer && value.is_number_integer()) || (knob.kind == Kind::Real && value.is_number()) ||
                      (knob.kind == Kind::Choice && value.is_string()) || (knob.kind == Kind::Switch && value.is_boolean());
    if (!fits) outOfRange(knob, value.dump());
    if (knob.kind == Kind::Choice) text = value.get<std::string>();
    else if (knob.kind == Kind::Switch) text = value.get<bool>() ? "true" : "false";
    else if (knob.kind == Kind::Integer) text = std::to_string(value.get<long long>());
    else text = numberText(value.get<double>());
    setKnob(s, knob, text);
  }
  return s;
}

RenderSettings knobsFromSettingsJson(std::string_view json) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("settings: not JSON (") + e.what() + ")");
  }
  if (!doc.is_object()) throw Error("settings: expected a JSON object");
  const nlohmann::json* knobs = &doc;
  if (doc.contains("cheapest")) knobs = &doc["cheapest"];  // analyze's choice
  if (knobs->is_object() && knobs->contains("knobs")) knobs = &(*knobs)["knobs"];
  if (!knobs->is_object()) throw Error("settings: \"knobs\" is not a JSON object");
  try {
    return knobsFromJson(knobs->dump());
  } catch (const Error& e) {
    throw Error(std::string("settings: ") + e.what());
  }
}

std::string knobsCommandLine(const RenderSettings& settings) {
  const RenderSettings defaults;
  std::string out;
  for (const Knob& knob : knobRows()) {
    const std::string value = knob.get(settings);
    if (value == knob.get(defaults)) continue;
    if (!out.empty()) out.push_back(' ');
    out.append(knob.flag);
    if (knob.kind != Kind::Switch) out.append(" ").append(value);
  }
  return out;
}

RenderSettings knobsFromPairs(std::span<const std::pair<std::string_view, std::string_view>> pairs) {
  RenderSettings s;
  for (const auto& [name, value] : pairs) setKnob(s, knobNamed(name), value);
  return s;
}

}  // namespace sosvr
