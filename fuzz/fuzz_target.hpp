#pragma once
// What every fuzz target shares: the input as the byte span the parsers take, and the rule that a parser may only
// reject bad input with sosvr::Error (anything else — a crash, another exception, a sanitizer report — is a bug).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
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

/// What `parse` returns, or nothing where it rejected the input with sosvr::Error. Invariants of what it accepted are
/// checked outside the catch (with `invariant`), where a broken one cannot be mistaken for a rejected input.
template <class Parse>
auto parsedOrNothing(Parse parse) -> std::optional<decltype(parse())> {
  try {
    return parse();
  } catch (const Error&) {
    return std::nullopt;
  }
}

/// An invariant of accepted input: when it does not hold, says which and aborts, so that libFuzzer reports the input.
inline void invariant(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

/// Runs `check`, which must not throw for accepted input: a sosvr::Error there is a broken invariant, not a rejection.
template <class Check>
void mustNotThrow(Check check, const char* what) {
  try {
    check();
  } catch (const Error& e) {
    std::fprintf(stderr, "fuzz invariant broken: %s: %s\n", what, e.what());
    std::abort();
  }
}

}  // namespace sosvr::fuzz
