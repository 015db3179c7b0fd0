// sos.json: the dataset manifest parser and its validation; of a sequence, its frames' file names. What it accepts
// round-trips: the manifest written back parses again and writes the same text (checked outside the catch: a broken
// invariant aborts).
#include "fuzz_target.hpp"
#include "sosvr/core/data/sos_manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto manifest =
      sosvr::fuzz::parsedOrNothing([&] { return sosvr::parseSosManifest(sosvr::fuzz::asBytes(data, size), "sos.json"); });
  if (!manifest) return 0;
  if (manifest->sequence)
    sosvr::fuzz::mustNotThrow([&] {
      for (const std::int64_t frame : {std::int64_t{0}, manifest->sequence->frames - 1}) (void)manifest->filesOf(3, frame);
    }, "an accepted sequence has no file names for its first or last frame");
  const std::string written = sosvr::serializeSosManifest(*manifest);
  std::optional<sosvr::SosManifest> again;
  sosvr::fuzz::mustNotThrow([&] { again = sosvr::parseSosManifest(std::as_bytes(std::span(written.data(), written.size())), "written"); },
                            "an accepted manifest, written back, does not parse");
  sosvr::fuzz::invariant(sosvr::serializeSosManifest(*again) == written, "an accepted manifest, written back and read again, writes other text");
  return 0;
}
