// The plotting module writes readable SVG and PNG figures with the data in them.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/dataset_test_util.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/plot.hpp"

namespace sosvr {
namespace {

Figure sample() {
  Figure f;
  f.panels.push_back({"PSNR <vs> time", "ms", "dB", {{"runs", {10, 100, 1000}, {15, 20, 25}, "#1f77b4", true, true}}, {}, "#ff7f0e", true});
  f.panels.push_back({"stages", "", "ms", {}, {{"splat", 3.0}, {"merge", 5.0}}, "#ff7f0e", false});
  return f;
}

TEST(Plot, WritesSvgWithEscapedText) {
  test::ScratchFolder scratch;
  writeFigure(scratch.path() / "f.svg", sample());
  std::ifstream in(scratch.path() / "f.svg");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_NE(text.find("PSNR &lt;vs&gt; time"), std::string::npos);
  EXPECT_NE(text.find("splat"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_EQ(scratch.entries(), std::vector<std::string>{"f.svg"});  // no temporary left behind
}

TEST(Plot, WritesAPngThatReadsBack) {
  test::ScratchFolder scratch;
  writeFigure(scratch.path() / "f.png", sample());
  const DecodedImage image = decodeImage(readFileBytes(scratch.path() / "f.png"), "f.png");
  EXPECT_EQ(image.width, 2 * 520);
  EXPECT_EQ(image.height, 400);
  // Not blank: some dark pixels (axes, text) on the white background.
  int dark = 0;
  for (size_t i = 0; i < image.samples.size(); i += static_cast<size_t>(image.channels)) dark += image.samples[i] < 0.3f;
  EXPECT_GT(dark, 500);
}

TEST(Plot, RejectsOtherFormats) {
  test::ScratchFolder scratch;
  EXPECT_THROW(writeFigure(scratch.path() / "f.gif", sample()), Error);
}

}  // namespace
}  // namespace sosvr
