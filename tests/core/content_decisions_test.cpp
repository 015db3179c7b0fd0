// What analyze says the renderer can skip, decided from the requirements alone: the far field where it covers most
// of a panorama (measured against the default without the skip), fewer hypotheses where the content needs under
// 6-DoF, and nothing for 6-DoF content with little far field.
#include <gtest/gtest.h>

#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/render/content_decisions.hpp"

namespace sosvr {
namespace {

SceneRequirements requirements(std::array<double, 4> farFraction, int dof) {
  SceneRequirements r;
  r.farFraction = farFraction;
  r.degreesOfFreedom = dof;
  return r;
}

TEST(ContentDecisions, AFarFieldOverHalfAPanoramaIsMeasuredAgainstTheDefaultWithoutTheSkip) {
  const std::vector<ContentDecision> d = contentDecisions(requirements({0.2, 0.62, 0.1, 0.0}, 6));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].name, "far field");
  EXPECT_TRUE(d[0].defaultSkips);
  EXPECT_TRUE(RenderSettings{}.skipFarField);  // the paper default skips it
  EXPECT_FALSE(d[0].measured.settings.skipFarField);
  EXPECT_NE(d[0].because.find("62.0% of the " + std::string(panoramaName(kPanoramas[1])) + " panorama"), std::string::npos) << d[0].because;
  EXPECT_TRUE(contentDecisions(requirements({0.5, 0.5, 0.5, 0.5}, 6)).empty());  // half is not most
}

TEST(ContentDecisions, ContentUnder6DofIsMeasuredWithFewerHypotheses) {
  const std::vector<ContentDecision> three = contentDecisions(requirements({}, 3));
  ASSERT_EQ(three.size(), 1u);
  EXPECT_EQ(three[0].name, "3-DoF");
  EXPECT_FALSE(three[0].defaultSkips);
  EXPECT_EQ(three[0].measured.settings.hypotheses, 1);
  const std::vector<ContentDecision> five = contentDecisions(requirements({}, 5));
  ASSERT_EQ(five.size(), 1u);
  EXPECT_EQ(five[0].measured.settings.hypotheses, 2);
  EXPECT_EQ(contentDecisions(requirements({0.9, 0.9, 0.9, 0.9}, 3)).size(), 2u);
  EXPECT_TRUE(contentDecisions(requirements({}, 6)).empty());
  for (const ContentDecision& d : contentDecisions(requirements({0.9, 0, 0, 0}, 5))) EXPECT_NO_THROW(d.measured.settings.validate()) << d.name;
}

}  // namespace
}  // namespace sosvr
