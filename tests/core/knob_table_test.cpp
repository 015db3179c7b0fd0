// The knob table: every row parses its own text, validates, and round-trips through JSON at its default and at every
// other value it allows; out-of-range values are named by knob and flag; presets are rows of it.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "error_of.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/render_presets.hpp"

namespace sosvr {
namespace {

using test::errorOf;

// Values of a row other than its default: every choice, or the ends of its range and a point inside.
std::vector<std::string> otherValues(const Knob& knob) {
  switch (knob.kind) {
    case Knob::Kind::Integer:
    case Knob::Kind::Choice:
      if (!knob.choices.empty()) return {knob.choices.begin(), knob.choices.end()};
      return {std::to_string(static_cast<int>(knob.low)), std::to_string(static_cast<int>(knob.high)),
              std::to_string(static_cast<int>((knob.low + knob.high) / 2))};
    case Knob::Kind::Real: {
      std::vector<std::string> out = {"0.3125", std::to_string(knob.high)};
      if (!knob.lowOpen) out.push_back("0");
      return out;
    }
    case Knob::Kind::Switch: return {"true", "false"};
  }
  return {};
}

TEST(KnobTable, EveryRowParsesValidatesAndRoundTripsThroughJson) {
  std::set<std::string> names, flags;
  const RenderSettings defaults;
  for (const Knob& knob : knobTable()) {
    EXPECT_TRUE(names.insert(std::string(knob.name)).second) << knob.name;
    EXPECT_TRUE(flags.insert(std::string(knob.flag)).second) << knob.flag;
    EXPECT_TRUE(knob.flag.starts_with("--")) << knob.flag;
    EXPECT_FALSE(knob.help.empty()) << knob.name;
    EXPECT_EQ(&knobNamed(knob.name), &knob);
    EXPECT_EQ(&knobNamed(knob.flag), &knob);
    EXPECT_TRUE(knobAccepts(knob, knob.get(defaults))) << knob.name << " default " << knob.get(defaults);
    for (const std::string& value : otherValues(knob)) {
      RenderSettings s;
      ASSERT_NO_THROW(setKnob(s, knob, value)) << knob.name << " = " << value;
      EXPECT_NO_THROW(s.validate()) << knob.name << " = " << value;
      const RenderSettings back = knobsFromJson(knobsJson(s));
      for (const Knob& other : knobTable()) EXPECT_EQ(other.get(back), other.get(s)) << knob.name << " = " << value << ": " << other.name;
    }
  }
  // The JSON has exactly the table's keys, and the default settings come back as they went.
  EXPECT_EQ(describeKnobs(knobsFromJson(knobsJson(defaults))), describeKnobs(defaults));
  const nlohmann::json doc = nlohmann::json::parse(knobsJson(defaults));
  EXPECT_EQ(doc.size(), knobTable().size());
  for (const Knob& knob : knobTable()) EXPECT_TRUE(doc.contains(std::string(knob.name))) << knob.name;
  EXPECT_EQ(doc.at("eye_scale"), 1.0);
  EXPECT_EQ(doc.at("binning"), "half");
  EXPECT_EQ(doc.at("hole_fill"), true);
}

TEST(KnobTable, OutOfRangeValuesAreNamedByKnobAndFlag) {
  RenderSettings s;
  EXPECT_EQ(errorOf([&] { setKnob(s, knobNamed("eye_scale"), "0"); }), "eye_scale (--eye-scale) must be in (0, 1] or 2 to 4, not '0'");
  EXPECT_EQ(errorOf([&] { setKnob(s, knobNamed("--depth-downsample"), "3"); }),
            "depth_downsample (--depth-downsample) must be 1, 2, 4 or 8, not '3'");
  EXPECT_EQ(errorOf([&] { setKnob(s, knobNamed("closing_radius"), "2.5"); }), "closing_radius (--closing-radius) must be 0 to 16, not '2.5'");
  EXPECT_EQ(errorOf([&] { setKnob(s, knobNamed("filter"), "lanczos"); }), "filter (--filter) must be nearest, bilinear or bicubic, not 'lanczos'");
  EXPECT_FALSE(knobAccepts(knobNamed("beta"), "nan"));
  EXPECT_FALSE(knobAccepts(knobNamed("beta"), "inf"));
  EXPECT_FALSE(knobAccepts(knobNamed("beta"), "-1"));
  EXPECT_FALSE(knobAccepts(knobNamed("hole_fill"), "yes"));
  // validate() reads the same table: a field set out of range in code is caught by the same words.
  s.maxPointSize = 0;
  EXPECT_EQ(errorOf([&] { s.validate(); }), "max_point_size (--max-point-size) must be 1 to 64, not '0'");
  s = RenderSettings{};
  s.eyeScale = 1.5;
  EXPECT_EQ(errorOf([&] { s.validate(); }), "eye_scale (--eye-scale) must be in (0, 1] or 2 to 4, not '1.5'");
  EXPECT_NE(errorOf([] { knobNamed("--no-such-knob"); }).find("unknown knob '--no-such-knob'"), std::string::npos);
}

TEST(KnobTable, JsonWithUnknownKeysOrWrongTypesIsRejected) {
  EXPECT_NE(errorOf([] { knobsFromJson(R"({"eyescale": 0.5})"); }).find("unknown knob 'eyescale'"), std::string::npos);
  EXPECT_EQ(errorOf([] { knobsFromJson(R"({"hypotheses": "4"})"); }), "hypotheses (--hypotheses) must be 1, 2 or 4, not '\"4\"'");
  EXPECT_EQ(errorOf([] { knobsFromJson(R"({"hole_fill": 1})"); }), "hole_fill (--no-hole-fill) must be true or false, not '1'");
  EXPECT_EQ(errorOf([] { knobsFromJson("[1]"); }), "knobs: expected a JSON object of knob names");
  EXPECT_NE(errorOf([] { knobsFromJson("{"); }).find("knobs: not JSON"), std::string::npos);
  const RenderSettings s = knobsFromJson(R"({"eye_scale": 0.5, "binning": "integer", "cull_tiles": false})");
  EXPECT_EQ(s.eyeScale, 0.5);
  EXPECT_EQ(s.binning, Binning::Integer);
  EXPECT_FALSE(s.cullTiles);
  EXPECT_EQ(s.hypotheses, RenderSettings{}.hypotheses);
}

TEST(KnobTable, PresetsAreRowsOfTheTable) {
  for (const RenderPreset& p : renderPresets()) {
    EXPECT_NO_THROW(p.settings.validate()) << p.name;
    EXPECT_EQ(describeKnobs(knobsFromJson(knobsJson(p.settings))), describeKnobs(p.settings)) << p.name;
  }
  RenderSettings quality = renderPreset("quality").settings;
  EXPECT_EQ(quality.footprint, Footprint::Trilinear);
  EXPECT_EQ(quality.eyeScale, 3.0);
  EXPECT_EQ(quality.maxPointSize, 3 * RenderSettings{}.maxPointSize);  // splats three times as large, in binned pixels
  quality.footprint = Footprint::Off;
  quality.eyeScale = 1.0;
  EXPECT_EQ(quality.beta, 19.0);  // a softer view-dependent blend
  quality.maxPointSize = RenderSettings{}.maxPointSize;
  quality.beta = RenderSettings{}.beta;
  EXPECT_EQ(quality.holeFillFrom, HoleFillFrom::Background);
  quality.holeFillFrom = HoleFillFrom::All;
  EXPECT_EQ(describeKnobs(quality), describeKnobs(RenderSettings{}));  // otherwise the paper's algorithm
}

// Settings back from a command line as knobsCommandLine writes it, through the table's flags alone (what CLI11 does
// with them: a switch's flag turns it off).
RenderSettings fromCommandLine(const std::string& line) {
  RenderSettings s;
  std::vector<std::string> words;
  for (size_t at = 0; at < line.size();) {
    const size_t end = std::min(line.find(' ', at), line.size());
    words.push_back(line.substr(at, end - at));
    at = end + 1;
  }
  for (size_t i = 0; i < words.size(); ++i) {
    const Knob& knob = knobNamed(words[i]);
    setKnob(s, knob, knob.kind == Knob::Kind::Switch ? "false" : words.at(++i));
  }
  return s;
}

TEST(KnobTable, TheCommandLineOfASettingGivesItBack) {
  EXPECT_EQ(knobsCommandLine(RenderSettings{}), "");
  for (const RenderPreset& p : renderPresets())
    EXPECT_EQ(describeKnobs(fromCommandLine(knobsCommandLine(p.settings))), describeKnobs(p.settings)) << p.name;
  RenderSettings s;
  s.eyeScale = 0.5;
  s.binning = Binning::Integer;
  s.holeFill = false;
  EXPECT_EQ(knobsCommandLine(s), "--binning integer --eye-scale 0.5 --no-hole-fill");  // the table's order
}

TEST(KnobTable, ASettingsFileIsAKnobObjectARunOrAnalyzesChoice) {
  RenderSettings fast = renderPreset("fast").settings;
  const std::string knobs = knobsJson(fast);
  EXPECT_EQ(describeKnobs(knobsFromSettingsJson(knobs)), describeKnobs(fast));
  EXPECT_EQ(describeKnobs(knobsFromSettingsJson(R"({"name": "fast", "frame_ms": 3.1, "knobs": )" + knobs + "}")), describeKnobs(fast));
  const std::string analyzed = R"({"degrees_of_freedom": 6, "points": [], "cheapest": {"name": "x", "knobs": )" + knobs + "}}";
  EXPECT_EQ(describeKnobs(knobsFromSettingsJson(analyzed)), describeKnobs(fast));
  EXPECT_EQ(errorOf([] { knobsFromSettingsJson("[]"); }), "settings: expected a JSON object");
  EXPECT_EQ(errorOf([] { knobsFromSettingsJson(R"({"knobs": 4})"); }), "settings: \"knobs\" is not a JSON object");
  EXPECT_NE(errorOf([] { knobsFromSettingsJson("{"); }).find("settings: not JSON"), std::string::npos);
  EXPECT_NE(errorOf([] { knobsFromSettingsJson(R"({"eyescale": 0.5})"); }).find("settings: unknown knob 'eyescale'"), std::string::npos);
}

}  // namespace
}  // namespace sosvr
