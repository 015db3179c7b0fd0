// sos.json: the dataset manifest parser and its validation.
#include "fuzz_target.hpp"
#include "sosvr/core/data/sos_manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::parseSosManifest(sosvr::fuzz::asBytes(data, size), "sos.json"); });
  return 0;
}
