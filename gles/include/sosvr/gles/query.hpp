#pragma once
// A query object (occlusion or, with EXT_disjoint_timer_query, GPU time elapsed), move-only.
#include <cstdint>
#include <optional>
#include <string_view>

#include "sosvr/gles/handle.hpp"

namespace sosvr::gles {

struct QueryDeleter {
  static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

/// A query object; `Query{NoCreate}` is empty.
class Query {
 public:
  Query();
  explicit Query(NoCreateT) noexcept {}
  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }

  void begin(GLenum target);
  void end();
  /// The result once available (never blocks); nothing while the GPU is still working.
  std::optional<std::uint64_t> tryResult() const;
  /// Waits for the result (glFinish first, so it cannot spin forever on a lost context).
  std::uint64_t waitResult() const;
  Query& setLabel(std::string_view label);

 private:
  Handle<QueryDeleter> handle_;
  GLenum target_ = 0;
};

}  // namespace sosvr::gles
