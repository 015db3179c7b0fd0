// The move-only ownership every GL object type is built on, checked without a GL context.
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/handle.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/query.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {
namespace {

std::vector<GLuint> gDestroyed;
struct RecordingDeleter {
  static void destroy(GLuint id) { gDestroyed.push_back(id); }
};
using TestHandle = Handle<RecordingDeleter>;

TEST(Handle, DestroysItsNameOnceAndSkipsZero) {
  gDestroyed.clear();
  { TestHandle a(5); }
  { TestHandle empty; }
  { TestHandle none(NoCreate); }
  EXPECT_EQ(gDestroyed, std::vector<GLuint>{5});
}

TEST(Handle, MoveTransfersOwnershipAndZeroesTheSource) {
  gDestroyed.clear();
  TestHandle a(7);
  TestHandle b(std::move(a));
  EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the contract under test
  EXPECT_EQ(b.id(), 7u);
  TestHandle c(9);
  c = std::move(b);  // 9 is released, 7 moves in
  EXPECT_EQ(gDestroyed, std::vector<GLuint>{9});
  EXPECT_EQ(c.id(), 7u);
  EXPECT_EQ(c.release(), 7u);
  EXPECT_FALSE(c);
  EXPECT_EQ(gDestroyed, std::vector<GLuint>{9});
}

template <typename T>
constexpr bool kMoveOnly = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                           std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T>;

TEST(GlObjects, AreMoveOnlyWithANoCreateState) {
  static_assert(kMoveOnly<Buffer> && kMoveOnly<Texture2D> && kMoveOnly<Framebuffer> && kMoveOnly<Renderbuffer> &&
                kMoveOnly<VertexArray> && kMoveOnly<Query> && kMoveOnly<Shader> && kMoveOnly<Program>);
  // The empty state exists before any context does: constructing it must not call GL (no context here).
  Buffer buffer{NoCreate};
  Texture2D texture{NoCreate};
  Program program{NoCreate};
  EXPECT_FALSE(buffer);
  EXPECT_FALSE(texture);
  EXPECT_FALSE(program);
}

}  // namespace
}  // namespace sosvr::gles
