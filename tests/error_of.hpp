#pragma once
// The message of the sosvr::Error a call throws, or "" when it throws none: for tests of one-line errors.
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr::test {

inline std::string errorOf(auto&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace sosvr::test
