// The named presets: valid settings, quality is the paper's algorithm, each trades something, names are checked.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/render_presets.hpp"
#include "sosvr/core/render/supersampling.hpp"

namespace sosvr {
namespace {

TEST(RenderPresets, EveryPresetIsValidAndNamedOnce) {
  std::set<std::string> names;
  for (const RenderPreset& p : renderPresets()) {
    EXPECT_NO_THROW(p.settings.validate()) << p.name;
    EXPECT_TRUE(names.insert(std::string(p.name)).second) << p.name;
    EXPECT_FALSE(p.summary.empty()) << p.name;
    EXPECT_EQ(&renderPreset(p.name), &p);
  }
  EXPECT_EQ(names, (std::set<std::string>{"quality", "balanced", "fast"}));
}

TEST(RenderPresets, QualityIsThePapersAlgorithmAndTheOthersTradeResolutionForTime) {
  const RenderSettings paper;
  const RenderSettings& quality = renderPreset("quality").settings;
  // The paper's algorithm, supersampled (an odd factor: a rendered sample at every output pixel's centre), with the
  // lookup's aliasing removed and the hypotheses blended more evenly.
  EXPECT_EQ(quality.footprint, Footprint::Trilinear);
  EXPECT_EQ(supersamplingFactor(quality), 3);
  EXPECT_EQ(quality.depthDownsample, paper.depthDownsample);
  EXPECT_EQ(quality.binning, paper.binning);
  EXPECT_EQ(quality.closingRadius, paper.closingRadius);
  EXPECT_EQ(quality.filter, paper.filter);
  EXPECT_EQ(quality.hypotheses, paper.hypotheses);
  EXPECT_EQ(quality.refineIterations, paper.refineIterations);
  // Its view-dependent blend is softer than the paper default's, but still favours the nearest vantage points.
  EXPECT_LT(quality.beta, paper.beta);
  EXPECT_GT(quality.beta, 10.0);
  // Each faster preset renders fewer internal pixels than the one before it, and keeps all four hypotheses (the
  // nearest two lose 7 dB on the bench's scene: disocclusions then have no second view).
  EXPECT_LT(renderPreset("balanced").settings.eyeScale, quality.eyeScale);
  EXPECT_LT(renderPreset("fast").settings.eyeScale, renderPreset("balanced").settings.eyeScale);
  for (const RenderPreset& p : renderPresets()) EXPECT_EQ(p.settings.hypotheses, 4) << p.name;
}

TEST(RenderPresets, AnUnknownNameSaysWhichExist) {
  try {
    renderPreset("fastest");
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("quality, balanced or fast"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sosvr
