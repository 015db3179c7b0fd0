#include "sosvr/gles/depth_submit_pass.hpp"

#include <cmath>

#include "sosvr/gles/pass_state.hpp"

namespace sosvr::gles {

void DepthSubmitPass::draw(const Texture2D& distance, const RenderTarget& target, const Fov& fov, float nearZ, RowOrder order) {
  const Bound& b = depth_.get(order == RowOrder::BottomUp ? std::vector<std::string>{"BOTTOM_UP"} : std::vector<std::string>{});
  b.program.use();
  distance.bind(0);
  b.distance.set(0);
  b.tangents.set(glm::vec4(std::tan(fov.angleLeft), std::tan(fov.angleRight), std::tan(fov.angleUp), std::tan(fov.angleDown)));
  b.size.set(glm::vec2(target.width, target.height));
  b.nearZ.set(nearZ);
  const ScopedPassState state(PassState::Depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  drawFullscreenInto(target);
}

}  // namespace sosvr::gles
