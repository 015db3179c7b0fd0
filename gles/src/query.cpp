#include "sosvr/gles/query.hpp"

#include "sosvr/gles/debug.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/platform/egl_context.hpp"

namespace sosvr::gles {

namespace {

// EXT_disjoint_timer_query returns 64-bit results only through its own entry point; core GLES 3 stops at 32 bits.
using GetQueryObjectui64v = void(GL_APIENTRYP)(GLuint, GLenum, GLuint64*);

std::uint64_t readResult(GLuint id, GLenum target) {
  if (target == GL_TIME_ELAPSED_EXT) {
    static const auto get64 =
        reinterpret_cast<GetQueryObjectui64v>(platform::getProcAddress("glGetQueryObjectui64vEXT"));
    if (get64) {
      GLuint64 value = 0;
      get64(id, GL_QUERY_RESULT, &value);
      return value;
    }
  }
  GLuint value = 0;
  glGetQueryObjectuiv(id, GL_QUERY_RESULT, &value);
  return value;
}

}  // namespace

Query::Query() {
  GLuint id = 0;
  glGenQueries(1, &id);
  handle_ = Handle<QueryDeleter>(id);
}

void Query::begin(GLenum target) {
  target_ = target;
  glBeginQuery(target, id());
}

void Query::end() { glEndQuery(target_); }

std::optional<std::uint64_t> Query::tryResult() const {
  GLuint available = 0;
  glGetQueryObjectuiv(id(), GL_QUERY_RESULT_AVAILABLE, &available);
  if (!available) return std::nullopt;
  return readResult(id(), target_);
}

std::uint64_t Query::waitResult() const {
  glFinish();
  return readResult(id(), target_);
}

Query& Query::setLabel(std::string_view label) {
  setObjectLabel(GL_QUERY_KHR, id(), label);
  return *this;
}

}  // namespace sosvr::gles
