// A driver probe with no sosvr code: which pixels does a GL_POINTS point of integer size cover? OpenGL ES 3.0.6
// section 3.4.1: a point of size s at window position (xw, yw) is the square [xw - s/2, xw + s/2] x [yw - s/2,
// yw + s/2], and it produces a fragment for every pixel whose centre (i + 1/2, j + 1/2) lies inside it.
//
// Points of sizes 1 to 23 at pseudo-random sub-pixel positions (none within 1/64 px of a tie, where the rule leaves
// the edge open) each write their id into an R32UI target, one point at a time; the program reads the target back
// and counts the points whose covered pixels are not the ones the rule gives. One line per size, exit 0 when every
// point is right, 1 when any is wrong, 2 when no GLES 3 context can be had.
//   point_coverage                       (the driver EGL picks: llvmpipe here)
//   GALLIUM_DRIVER=softpipe point_coverage
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "probe_gl.hpp"

namespace {

const char* kVertex = R"(#version 300 es
uniform vec2 uPosition;  // window coordinates
uniform float uSize;
uniform vec2 uViewport;
void main() {
  gl_PointSize = uSize;
  gl_Position = vec4(uPosition / uViewport * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* kFragment = R"(#version 300 es
precision highp float;
layout(location = 0) out uint outValue;
void main() { outValue = 1u; }
)";

constexpr int kSize = 64;

// Deterministic positions in [24, 40): a small linear congruential generator, the same on every machine.
double next(unsigned& state) {
  state = state * 1664525u + 1013904223u;
  return 24.0 + 16.0 * (state >> 8) / double(1u << 24);
}

bool nearTie(double centre, int size) {
  const double edge = centre - size / 2.0 - 0.5;  // pixel i is covered when i >= edge (and i <= edge + size)
  return std::abs(edge - std::round(edge)) < 1.0 / 64.0;
}

// The first lit column and row of one point of `size` at (x, y).
void firstPixel(GLuint program, double x, double y, int size, std::vector<GLuint>& pixels, int& column, int& row) {
  const GLuint zero[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, zero);
  glUniform2f(glGetUniformLocation(program, "uPosition"), static_cast<float>(x), static_cast<float>(y));
  glUniform1f(glGetUniformLocation(program, "uSize"), static_cast<float>(size));
  glDrawArrays(GL_POINTS, 0, 1);
  glReadPixels(0, 0, kSize, kSize, GL_RGBA_INTEGER, GL_UNSIGNED_INT, pixels.data());
  column = row = kSize;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i)
      if (pixels[static_cast<size_t>(j * kSize + i) * 4] != 0) {
        column = std::min(column, i);
        row = std::min(row, j);
      }
}

// Where, as x (or y) rises from 7.5 to 8.5 + size/2 - 1/2, the first lit column (row) steps past the rule's: the
// rule steps where x - size/2 + 1/2 is an integer; the result is the driver's step minus the rule's, found by
// bisection to 1/1024 px.
double stepOffset(GLuint program, int size, bool alongY, std::vector<GLuint>& pixels) {
  const double rule = 8.0 + size / 2.0 - 0.5;  // the first pixel becomes 8 here
  double lo = rule - 0.5, hi = rule + 0.5;
  for (int k = 0; k < 10; ++k) {
    const double mid = 0.5 * (lo + hi);
    int column = 0, row = 0;
    firstPixel(program, alongY ? 8.3 : mid, alongY ? mid : 8.3, size, pixels, column, row);
    ((alongY ? row : column) >= 8 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi) - rule;
}

}  // namespace

int main() {
  probe::Gl gl("point_coverage");
  if (!gl.ok()) return 2;
  const GLuint program = gl.bindTargetAndProgram(kSize, kVertex, kFragment);
  glUniform2f(glGetUniformLocation(program, "uViewport"), kSize, kSize);

  int failed = 0;
  std::vector<GLuint> pixels(kSize * kSize * 4);
  // Where the driver steps, per size, then how many points cover other pixels than the rule's as drawn, and as drawn
  // moved by the measured offset of one-pixel points (what sosvr's splat does: point_raster.hpp).
  const double offsetX = stepOffset(program, 1, false, pixels), offsetY = stepOffset(program, 1, true, pixels);
  for (int size = 1; size <= 23; size += size < 5 ? 1 : 3)
    std::printf("size %d: the first pixel steps %+.3f px in x and %+.3f px in y from where the rule steps\n", size,
                stepOffset(program, size, false, pixels), stepOffset(program, size, true, pixels));
  for (const bool moved : {false, true}) {
    for (int size = 1; size <= 23; size += size < 5 ? 1 : 3) {
      unsigned state = 12345u + static_cast<unsigned>(size);
      int points = 0, wrong = 0;
      char example[160] = "";
      while (points < 2000) {
        const double x = next(state), y = next(state);
        if (nearTie(x, size) || nearTie(y, size)) continue;
        ++points;
        int column = 0, row = 0;
        firstPixel(program, moved ? x + offsetX : x, moved ? y + offsetY : y, size, pixels, column, row);
        // The rule: columns i with x - s/2 <= i + 1/2 <= x + s/2, the first one ceil(x - s/2 - 1/2).
        const int i0 = static_cast<int>(std::ceil(x - size / 2.0 - 0.5)), j0 = static_cast<int>(std::ceil(y - size / 2.0 - 0.5));
        int lit = 0;
        for (size_t p = 0; p < pixels.size(); p += 4) lit += pixels[p] != 0;
        if (column != i0 || row != j0 || lit != size * size) {
          ++wrong;
          if (!example[0])
            std::snprintf(example, sizeof example, "; e.g. at (%.4f, %.4f) first pixel (%d, %d), the rule's (%d, %d)", x, y, column, row, i0, j0);
        }
      }
      std::printf("size %d%s: %4d of %d points cover other pixels than the rule's%s\n", size,
                  moved ? ", moved by the one-pixel offset" : "", wrong, points, example);
      failed += !moved && wrong != 0;
    }
  }
  return failed == 0 ? 0 : 1;
}
