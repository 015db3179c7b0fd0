#pragma once
// Move-only ownership of one GL object name (Magnum's model): copy deleted, a noexcept move that zeroes the source,
// a destructor that skips name 0, release(), and an explicit empty state that exists before any context does.
#include <utility>

#include "sosvr/gles/gl.hpp"

namespace sosvr::gles {

/// Tag for constructing the empty state without touching GL.
struct NoCreateT {
  explicit constexpr NoCreateT() = default;
};
inline constexpr NoCreateT NoCreate{};

/// Owns one GL name; Deleter::destroy(GLuint) frees it.
template <typename Deleter>
class Handle {
 public:
  constexpr Handle() noexcept = default;
  constexpr explicit Handle(NoCreateT) noexcept {}
  /// Adopts an existing name.
  explicit Handle(GLuint id) noexcept : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  ~Handle() { reset(); }

  GLuint id() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ != 0; }
  /// Gives up ownership without deleting; the object becomes empty.
  GLuint release() noexcept { return std::exchange(id_, 0); }
  void reset() noexcept {
    if (id_ != 0) Deleter::destroy(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

}  // namespace sosvr::gles
