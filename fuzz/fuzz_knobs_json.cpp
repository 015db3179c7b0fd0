// The knob table's JSON reader (bench and analyze results, knobsFromJson): any text, only sosvr::Error.
#include <string_view>

#include "fuzz_target.hpp"
#include "sosvr/core/render/knob_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sosvr::fuzz::expectOnlyErrors([&] {
    const sosvr::RenderSettings s = sosvr::knobsFromJson(std::string_view(reinterpret_cast<const char*>(data), size));
    s.validate();  // what it returns is always valid
  });
  return 0;
}
