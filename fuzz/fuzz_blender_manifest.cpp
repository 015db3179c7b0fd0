// blender_sos.json and blender_sequence.json: what tools/blender/render_sos.py writes and sosvr import-blender reads
// (one target: both are small JSON manifests, and a corpus entry of one is a near miss of the other).
#include "fuzz_target.hpp"
#include "sosvr/core/data/blender_import.hpp"
#include "sosvr/core/data/blender_sequence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto bytes = sosvr::fuzz::asBytes(data, size);
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::parseBlenderRender(bytes, "blender_sos.json"); });
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::parseBlenderSequence(bytes, "blender_sequence.json"); });
  return 0;
}
