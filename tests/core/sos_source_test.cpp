// openSosSource: the one way commands open what they render, traced or read, with its ground truth scene.
#include <gtest/gtest.h>

#include "scratch_folder.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/sos_source.hpp"

namespace sosvr {
namespace {

SosSourceRequest roomRequest() {
  SosSourceRequest request;
  request.scene = "room";
  request.width = 32;
  request.height = 16;
  request.trace.samplesPerAxis = 1;
  return request;
}

// The same SOS in memory, to be written as a dataset folder.
SosDataset roomDataset() {
  const SosSourceRequest request = roomRequest();
  SosDataset dataset = traceSos(makeBuiltinScene("room"), SosParams{}, request.width, request.height, request.trace);
  return dataset;
}

TEST(SosSource, ATracedSceneIsItsOwnTruthAndADatasetFindsItsSceneAgain) {
  const SosSource traced = openSosSource(roomRequest());
  EXPECT_TRUE(traced.traced);
  ASSERT_TRUE(traced.scene.has_value());
  EXPECT_EQ(traced.texels.colorWidth(), 32);
  EXPECT_EQ(traced.texels.manifest.scene, "room");

  const test::ScratchFolder scratch;
  const SosDataset room = roomDataset();
  writeSosDataset(scratch.path() / "room", room);
  SosSourceRequest request;
  request.folder = scratch.path() / "room";
  request.needTruthFor = "--gt";
  SosReadTimes times;
  request.times = &times;
  const SosSource read = openSosSource(request);
  EXPECT_FALSE(read.traced);
  ASSERT_TRUE(read.scene.has_value());
  EXPECT_EQ(read.texels.colorWidth(), 32);
  EXPECT_GT(times.decodeMs, 0.0);  // read through the timed path
  // Traced or read back from its 8-bit files, the textures get the same codes.
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(read.texels.panoramas[k].color.codes, traced.texels.panoramas[k].color.codes);
}

TEST(SosSource, ADatasetWithoutASceneIsRefusedOnlyWhereTruthIsNeeded) {
  SosDataset dataset = roomDataset();
  dataset.manifest.scene.clear();
  const test::ScratchFolder scratch;
  const auto folder = scratch.path() / "anonymous";
  writeSosDataset(folder, dataset);
  SosSourceRequest request;
  request.folder = folder;
  EXPECT_FALSE(openSosSource(request).scene.has_value());
  request.needTruthFor = "bench";
  try {
    openSosSource(request);
    ADD_FAILURE() << "opened without its ground truth";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), folder.string() + ": bench needs a dataset made from a built-in scene (sos.json has no \"scene\")");
  }
  SosSourceRequest unknown;
  unknown.scene = "atlantis";
  EXPECT_THROW(openSosSource(unknown), Error);
}

}  // namespace
}  // namespace sosvr
