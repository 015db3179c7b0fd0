#pragma once
// The outcome of a pure packet parser: a value, or one line saying why the bytes were rejected. Parsers never throw
// and never read outside their span, so that device threads can drop garbage cheaply and fuzzers can call them.
#include <optional>
#include <string>
#include <utility>

namespace sosvr::hmd {

/// A parsed value or the reason there is none.
template <class T>
class ParseResult {
 public:
  static ParseResult ok(T value) { return ParseResult(std::move(value), {}); }
  static ParseResult fail(std::string why) { return ParseResult(std::nullopt, std::move(why)); }

  explicit operator bool() const { return value_.has_value(); }
  const T& value() const { return *value_; }
  const T* operator->() const { return &*value_; }
  /// The value moved out (for a large one, as inflated bytes), from a result that holds one.
  T take() && { return std::move(*value_); }
  const std::string& error() const { return error_; }

 private:
  ParseResult(std::optional<T> value, std::string error) : value_(std::move(value)), error_(std::move(error)) {}
  std::optional<T> value_;
  std::string error_;
};

}  // namespace sosvr::hmd
