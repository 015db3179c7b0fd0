// A driver probe with no sosvr code: does gl_VertexID count the way GLSL ES 3.00.6 section 7.1 says ("the index of
// the vertex being processed": first + i in glDrawArrays, the index itself in glDrawElements, restarting at 0 for
// every instance of glDrawArraysInstanced, OpenGL ES 3.0.6 sections 2.9.3 and 2.9.4)?
//
// Each point of an attribute-less GL_POINTS draw writes its gl_VertexID (and gl_InstanceID) to its own pixel of an
// R32UI target; the program reads them back and counts the pixels holding the wrong value. One line per draw form,
// exit 0 when all are right, 1 when any is wrong, 2 when no GLES 3 context can be had.
//   vertex_id                       (the driver EGL picks: llvmpipe here)
//   GALLIUM_DRIVER=softpipe vertex_id
// Mesa 22.3.6: llvmpipe gets every form right; softpipe restarts gl_VertexID every 4096 vertices of glDrawArrays
// (docs/portability.md).
#include <cstdio>
#include <cstring>
#include <vector>

#include "probe_gl.hpp"

namespace {

const char* kVertex = R"(#version 300 es
uniform int uWidth;
uniform int uPerInstance;
flat out uint vValue;
void main() {
  // The pixel is where the point ought to go if gl_VertexID is right; the value is what gl_VertexID says.
  int expected = gl_InstanceID * uPerInstance + gl_VertexID;
  vValue = uint(gl_VertexID) + 1u;
  gl_PointSize = 1.0;
  gl_Position = vec4((vec2(expected % uWidth, expected / uWidth) + 0.5) / float(uWidth) * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* kFragment = R"(#version 300 es
precision highp float;
flat in uint vValue;
layout(location = 0) out uint outValue;
void main() { outValue = vValue; }
)";

constexpr int kWidth = 512;  // 262144 pixels, one per vertex

// Draws `count` points (per instance) as `form` says and returns how many of the pixels they ought to light do not
// hold the id the specification gives: the shader places each point by its id, so a wrong id leaves its pixel unlit.
int wrongPixels(GLuint program, const char* form, int first, int count, int instances) {
  glClearBufferuiv(GL_COLOR, 0, std::vector<GLuint>(4, 0).data());
  glUniform1i(glGetUniformLocation(program, "uWidth"), kWidth);
  glUniform1i(glGetUniformLocation(program, "uPerInstance"), count);
  GLuint indices = 0;
  if (std::strcmp(form, "glDrawArrays") == 0) {
    glDrawArrays(GL_POINTS, first, count);
  } else if (std::strcmp(form, "glDrawArraysInstanced") == 0) {
    glDrawArraysInstanced(GL_POINTS, 0, count, instances);
  } else {
    std::vector<GLuint> ids(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) ids[static_cast<size_t>(i)] = static_cast<GLuint>(first + i);
    glGenBuffers(1, &indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(ids.size() * sizeof(GLuint)), ids.data(), GL_STATIC_DRAW);
    glDrawElements(GL_POINTS, count, GL_UNSIGNED_INT, nullptr);
  }
  std::vector<GLuint> pixels(kWidth * kWidth * 4);
  glReadPixels(0, 0, kWidth, kWidth, GL_RGBA_INTEGER, GL_UNSIGNED_INT, pixels.data());
  if (indices) glDeleteBuffers(1, &indices);
  const int total = instances > 0 ? count * instances : count;
  const int base = std::strcmp(form, "glDrawArraysInstanced") == 0 ? 0 : first;
  int wrong = 0;
  for (int v = 0; v < total; ++v) {
    const int want = instances > 0 ? v % count : base + v;
    const int pixel = instances > 0 ? v : want;
    if (pixel >= kWidth * kWidth) continue;
    if (pixels[static_cast<size_t>(pixel) * 4] != static_cast<GLuint>(want) + 1u) ++wrong;
  }
  return wrong;
}

}  // namespace

int main() {
  probe::Gl gl("vertex_id");
  if (!gl.ok()) return 2;
  const GLuint program = gl.bindTargetAndProgram(kWidth, kVertex, kFragment);

  struct Case {
    const char* form;
    int first, count, instances;
  };
  const Case cases[] = {
      {"glDrawArrays", 0, 4096, 0},          {"glDrawArrays", 0, 4097, 0},         {"glDrawArrays", 0, 262144, 0},
      {"glDrawArrays", 5000, 100, 0},        {"glDrawArrays", 100000, 20000, 0},   {"glDrawElements", 0, 70000, 0},
      {"glDrawElements", 100000, 20000, 0},  {"glDrawArraysInstanced", 0, 1024, 256}, {"glDrawArraysInstanced", 0, 4096, 64},
  };
  int failed = 0;
  for (const Case& c : cases) {
    const int wrong = wrongPixels(program, c.form, c.first, c.count, c.instances);
    std::printf("%-22s first %6d count %6d instances %3d: %s (%d wrong ids)\n", c.form, c.first, c.count, c.instances,
                wrong == 0 ? "right" : "WRONG", wrong);
    if (glGetError() != GL_NO_ERROR) std::printf("  GL error\n");
    failed += wrong != 0;
  }
  return failed == 0 ? 0 : 1;
}
