// The knob table's JSON reader (bench and analyze results, knobsFromJson): any text, only sosvr::Error; and what it
// accepts is valid settings (checked outside the catch: a broken invariant aborts).
#include <string_view>

#include "fuzz_target.hpp"
#include "sosvr/core/render/knob_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto settings = sosvr::fuzz::parsedOrNothing(
      [&] { return sosvr::knobsFromJson(std::string_view(reinterpret_cast<const char*>(data), size)); });
  if (settings) sosvr::fuzz::mustNotThrow([&] { settings->validate(); }, "knobsFromJson returned settings validate() rejects");
  return 0;
}
