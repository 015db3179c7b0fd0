#pragma once
// The bindings a one-off measurement changes (framebuffer, program, vertex array, viewport, depth test, blending),
// saved on construction and restored on destruction, so that a probe run in the middle of a pass's set-up leaves it
// as it was. A name deleted while bound (a program lives on only while in use) is restored as 0.
#include "sosvr/gles/gl.hpp"

namespace sosvr::gles {

class SavedBindings {
 public:
  SavedBindings();
  ~SavedBindings();
  SavedBindings(const SavedBindings&) = delete;
  SavedBindings& operator=(const SavedBindings&) = delete;

 private:
  GLint framebuffer_ = 0, program_ = 0, vertexArray_ = 0, viewport_[4] = {0, 0, 0, 0};
  bool depthTest_ = false, blend_ = false;
};

}  // namespace sosvr::gles
