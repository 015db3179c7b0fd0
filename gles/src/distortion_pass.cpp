#include "sosvr/gles/distortion_pass.hpp"

#include <cassert>

namespace sosvr::gles {

DistortionPass::DistortionPass()
    : program_(buildProgram("distortion.vert", "distortion.frag")),
      eye_(program_, "uEye"),
      encodeSrgb_(program_, "uEncodeSrgb"),
      flipY_(program_, "uFlipY") {
  program_.setLabel("distortion");
}

DistortionPass::Mesh DistortionPass::upload(std::span<const float> vertices, std::span<const uint32_t> indices) const {
  assert(vertices.size() % 8 == 0);
  Mesh mesh{VertexArray(), Buffer(), Buffer(), static_cast<GLsizei>(indices.size())};
  mesh.vao.setLabel("distortion mesh");
  mesh.vao.bind();
  mesh.vertices.setData(GL_ARRAY_BUFFER, std::as_bytes(vertices));
  mesh.indices.setData(GL_ELEMENT_ARRAY_BUFFER, std::as_bytes(indices));
  constexpr GLsizei stride = 8 * sizeof(float);
  for (GLuint attribute = 0; attribute < 4; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(attribute * 2 * sizeof(float)));
  }
  glBindVertexArray(0);
  return mesh;
}

DistortionPass::Mesh DistortionPass::uploadPassThrough() const {
  // x, y (viewport NDC, y up) then the same eye coordinate for red, green and blue (v = 0 at the image's top).
  const float vertices[] = {-1, -1, 0, 1, 0, 1, 0, 1,  1, -1, 1, 1, 1, 1, 1, 1,
                            1, 1, 1, 0, 1, 0, 1, 0,    -1, 1, 0, 0, 0, 0, 0, 0};
  const uint32_t indices[] = {0, 1, 2, 0, 2, 3};
  return upload(vertices, indices);
}

void DistortionPass::draw(const Mesh& mesh, const Texture2D& eye, int x, int y, int width, int height, bool rowZeroAtTop,
                          bool encodeSrgb) const {
  glViewport(x, y, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program_.use();
  eye.bind(0);
  eye_.set(0);
  flipY_.set(rowZeroAtTop ? -1.0f : 1.0f);
  encodeSrgb_.set(encodeSrgb ? 1 : 0);
  mesh.vao.bind();
  glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace sosvr::gles
