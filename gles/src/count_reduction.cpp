#include "sosvr/gles/count_reduction.hpp"

namespace sosvr::gles {

namespace {

const char* defineOf(CountReduction::Source source) {
  switch (source) {
    case CountReduction::Source::Holes: return "COUNT_HOLES";
    case CountReduction::Source::Values: return nullptr;
  }
  return nullptr;
}

}  // namespace

CountReduction::CountReduction() {
  programs_.get({"COUNT_HOLES"});
  programs_.get();
}

const std::vector<RenderTarget>& CountReduction::levelsFor(int width, int height) {
  auto it = levels_.find({width, height});
  if (it != levels_.end()) return it->second;
  std::vector<RenderTarget> levels;
  for (int w = width, h = height; w > 1 || h > 1 || levels.empty();) {
    w = (w + 3) / 4, h = (h + 3) / 4;
    levels.push_back(makeRenderTarget(GL_R32F, w, h, "count level"));
  }
  return levels_.emplace(std::make_pair(width, height), std::move(levels)).first->second;
}

double CountReduction::count(const Texture2D& input, Source source) {
  const std::vector<RenderTarget>& levels = levelsFor(input.width(), input.height());
  const char* define = defineOf(source);
  const Bound& first = define ? programs_.get({define}) : programs_.get();
  const Bound& rest = programs_.get();
  const Texture2D* from = &input;
  for (size_t i = 0; i < levels.size(); ++i) {
    const Bound& bound = i == 0 ? first : rest;
    bound.program.use();
    bound.input.set(0);
    from->bind(0);
    drawFullscreenInto(levels[i]);
    from = &levels[i].texture;
  }
  float value[4] = {0, 0, 0, 0};
  levels.back().framebuffer.bind();
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, value);
  return value[0];
}

std::size_t CountReduction::bytes() const {
  std::size_t total = 0;
  for (const auto& [size, levels] : levels_)
    for (const auto& level : levels) total += level.bytes();
  return total;
}

}  // namespace sosvr::gles
