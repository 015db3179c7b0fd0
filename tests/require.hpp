#pragma once
// Skips CI turns into failures. SOSVR_REQUIRE_ALL=1 (set by .ci/run) makes a test that would skip for want of
// something CI means to have (Xvfb, Blender, Monado, an extension) fail instead, naming what was missing: ctest
// counts a skip as a pass, and a green CI that ran none of the window tests checked nothing. Skips that are right
// (an extension CI masks on purpose, umockdev's preload under qemu) stay plain GTEST_SKIPs, and .ci/allowed-skips
// names them.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace sosvr::test {

inline bool requireAll() {
  const char* v = std::getenv("SOSVR_REQUIRE_ALL");
  return v && std::string(v) == "1";
}

}  // namespace sosvr::test

/// Skips the test saying `what` is missing, or, under SOSVR_REQUIRE_ALL=1, fails it saying so. Returns from the
/// calling function, as GTEST_SKIP and FAIL do.
#define SOSVR_SKIP_UNLESS_REQUIRED(what)                                     \
  do {                                                                       \
    if (::sosvr::test::requireAll()) {                                       \
      FAIL() << "SOSVR_REQUIRE_ALL=1, but this test's need is missing: " << (what); \
    } else {                                                                 \
      GTEST_SKIP() << (what);                                                \
    }                                                                        \
  } while (0)
