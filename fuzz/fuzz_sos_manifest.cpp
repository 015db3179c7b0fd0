// sos.json: the dataset manifest parser and its validation; of a sequence, its frames' file names, and the manifest
// written back parses again.
#include "fuzz_target.hpp"
#include "sosvr/core/data/sos_manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sosvr::fuzz::expectOnlyErrors([&] {
    const sosvr::SosManifest m = sosvr::parseSosManifest(sosvr::fuzz::asBytes(data, size), "sos.json");
    if (m.sequence)
      for (const std::int64_t frame : {std::int64_t{0}, m.sequence->frames - 1}) (void)m.filesOf(3, frame);
    const std::string again = sosvr::serializeSosManifest(m);
    (void)sosvr::parseSosManifest(std::as_bytes(std::span(again.data(), again.size())), "written");
  });
  return 0;
}
