#pragma once
// Runs Debian's Blender on the project's scripts (tools/blender/) for the tests that check sosvr against Cycles.
// SOSVR_BLENDER is the blender found at configure time ("" when none: those tests skip, saying how to enable them).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "require.hpp"

namespace sosvr::test {

/// The blender to run: SOSVR_BLENDER_PROGRAM from the environment when set (empty: none, for checking what a machine
/// without Blender does), else the one found at configure time.
inline std::string blenderProgram() {
  const char* v = std::getenv("SOSVR_BLENDER_PROGRAM");
  return v ? std::string(v) : std::string(SOSVR_BLENDER);
}

/// A blender configured but since removed (apt swaps packages) counts as none, so that the tests say so.
inline bool haveBlender() { return !blenderProgram().empty() && std::filesystem::exists(blenderProgram()); }

inline const char* kNoBlender = "blender is not installed (apt-get install blender, then re-run cmake): the Cycles comparison is skipped";

/// Renders `sceneScript` (tools/blender/<name>) with render_sos.py into `out` with `arguments`. Returns "" on
/// success, else the end of Blender's output for the assertion message.
inline std::string renderWithBlender(const std::string& sceneScript, const std::filesystem::path& out, const std::string& arguments) {
  const std::string tools = std::string(SOSVR_SOURCE_DIR) + "/tools/blender/";
  const std::string log = out.string() + ".log";
  const std::string command = blenderProgram() + " -b --factory-startup --python " + tools + sceneScript +
                              " --python " + tools + "render_sos.py -- --out " + out.string() + " " + arguments + " > " + log + " 2>&1";
  if (std::system(command.c_str()) == 0) return {};
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "blender failed: ..." + text.substr(text.size() > 2000 ? text.size() - 2000 : 0);
}

}  // namespace sosvr::test
