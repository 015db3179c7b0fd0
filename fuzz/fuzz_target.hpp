#pragma once
// What every fuzz target shares: the input as the byte span the parsers take, and the rule that a parser may only
// reject bad input with sosvr::Error (anything else — a crash, another exception, a sanitizer report — is a bug).
#include <cstddef>
#include <cstdint>
#include <span>

#include "sosvr/core/error.hpp"

namespace sosvr::fuzz {

inline std::span<const std::byte> asBytes(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const std::byte*>(data), size};
}

/// Runs `parse`, swallowing the one failure a parser may report.
template <class Parse>
void expectOnlyErrors(Parse parse) {
  try {
    parse();
  } catch (const Error&) {
  }
}

}  // namespace sosvr::fuzz
