#pragma once
// Runtime failures (bad input, a missing file, an unsupported driver) travel as sosvr::Error with one line saying what and where.
// Programmer errors (a broken contract) are asserts, not Errors.
#include <stdexcept>
#include <string>

namespace sosvr {

/// A runtime failure whose message is one complete line for the user ("what: where: why").
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace sosvr
