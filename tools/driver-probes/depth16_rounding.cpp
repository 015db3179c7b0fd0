// A driver probe with no sosvr code: how does this driver round a fragment's depth into a DEPTH_COMPONENT16 buffer?
// OpenGL ES 3.0.6 section 2.1.6.2 converts a float f in [0, 1] to a b-bit normalized value as "one of the two
// unsigned binary integer values with exactly b bits which are closest to" f * (2^b - 1), round to nearest preferred.
//
// Points at 256 depths spread over [0, 1] write DEPTH_COMPONENT16 (glDepthFunc ALWAYS); a second pass reads each stored
// depth with texelFetch into an R32UI target as the integer code. The program counts the codes that are the nearest
// one, the other neighbour (allowed) and neither (wrong). One line; exit 0 when no code is wrong, 1 when one is (the
// specification broken), 2 when no GLES 3 context can be had.
#include <cmath>
#include <cstdio>
#include <vector>

#include "probe_gl.hpp"

namespace {

const char* kPointVertex = R"(#version 300 es
uniform float uDepth;  // window depth in [0, 1]
uniform int uIndex;
void main() {
  gl_PointSize = 1.0;
  gl_Position = vec4((float(uIndex % 16) + 0.5) / 8.0 - 1.0, (float(uIndex / 16) + 0.5) / 8.0 - 1.0, uDepth * 2.0 - 1.0, 1.0);
}
)";

const char* kPointFragment = R"(#version 300 es
precision highp float;
layout(location = 0) out uint outValue;
void main() { outValue = 1u; }
)";

const char* kReadVertex = R"(#version 300 es
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* kReadFragment = R"(#version 300 es
precision highp float;
uniform highp sampler2D uDepth;
layout(location = 0) out uint outValue;
void main() { outValue = uint(round(texelFetch(uDepth, ivec2(gl_FragCoord.xy), 0).r * 65535.0)); }
)";

constexpr int kSize = 16;  // 256 depths, one pixel each

}  // namespace

int main() {
  probe::Gl gl("depth16_rounding");
  if (!gl.ok()) return 2;
  const GLuint readProgram = gl.bindTargetAndProgram(kSize, kReadVertex, kReadFragment);
  const GLuint pointProgram = probe::Gl::link(kPointVertex, kPointFragment);

  // The depth buffer: its own framebuffer with an R32UI colour target the point pass writes nothing useful to.
  GLuint depth, colour, framebuffer, target;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, reinterpret_cast<GLint*>(&target));
  glGenTextures(1, &depth);
  glBindTexture(GL_TEXTURE_2D, depth);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT16, kSize, kSize);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glGenTextures(1, &colour);
  glBindTexture(GL_TEXTURE_2D, colour);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_R32UI, kSize, kSize);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glClearDepthf(0.0f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(pointProgram);
  // Depths a third and two thirds of the way between two codes, and near the middle, so rounding shows.
  std::vector<double> depths(kSize * kSize);
  for (int i = 0; i < kSize * kSize; ++i) {
    const double code = 37.0 + 255.0 * i + (i % 3 == 0 ? 0.33 : i % 3 == 1 ? 0.67 : 0.45);
    depths[static_cast<size_t>(i)] = code / 65535.0;
    glUniform1f(glGetUniformLocation(pointProgram, "uDepth"), static_cast<float>(depths[static_cast<size_t>(i)]));
    glUniform1i(glGetUniformLocation(pointProgram, "uIndex"), i);
    glDrawArrays(GL_POINTS, 0, 1);
  }
  glDisable(GL_DEPTH_TEST);

  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glUseProgram(readProgram);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, depth);
  glUniform1i(glGetUniformLocation(readProgram, "uDepth"), 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<GLuint> codes(kSize * kSize * 4);
  glReadPixels(0, 0, kSize, kSize, GL_RGBA_INTEGER, GL_UNSIGNED_INT, codes.data());

  // Where f * 65535 has a fraction of 0.67, the nearest code is the one above and rounding toward zero gives the one
  // below; at 0.33 and 0.45 both give the one below.
  int nearest = 0, other = 0, wrong = 0, up = 0, down = 0;
  for (int i = 0; i < kSize * kSize; ++i) {
    const double scaled = static_cast<double>(static_cast<float>(depths[static_cast<size_t>(i)])) * 65535.0;  // as the driver gets it
    const auto code = static_cast<double>(codes[static_cast<size_t>(i) * 4]);
    if (code == std::round(scaled)) ++nearest;
    else if (code == std::floor(scaled) || code == std::ceil(scaled)) ++other;
    else ++wrong;
    if (i % 3 == 1) (code == std::ceil(scaled) ? up : down) += 1;
  }
  std::printf("DEPTH_COMPONENT16: %d of %d codes the nearest, %d the other neighbour, %d neither; at a fraction of 0.67, "
              "%d rounded to nearest and %d toward zero\n", nearest, kSize * kSize, other, wrong, up, down);
  glDeleteProgram(pointProgram);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &colour);
  glDeleteTextures(1, &depth);
  return wrong == 0 ? 0 : 1;
}
