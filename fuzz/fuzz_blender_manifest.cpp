// blender_sos.json: what tools/blender/render_sos.py writes and sosvr import-blender reads.
#include "fuzz_target.hpp"
#include "sosvr/core/data/blender_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::parseBlenderRender(sosvr::fuzz::asBytes(data, size), "blender_sos.json"); });
  return 0;
}
