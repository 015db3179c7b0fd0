#pragma once
// Counts over an eye-sized texture on the GPU, summed by 4 x 4 reduction to one texel that is read back: the holes
// after the merge (every frame), and for SosRenderer::setCountWork the fragments a FragmentCounter gathered. Exact
// integers while a level's texel stays below 2^24, float32's 7 digits beyond.
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

#include "sosvr/gles/program_variants.hpp"
#include "sosvr/gles/render_target.hpp"

namespace sosvr::gles {

class CountReduction {
 public:
  enum class Source {
    Holes,     ///< texels of an RGBA colour target with a = 0
    Values,    ///< the sum of r
  };

  /// Builds the hole count's programs; throws GlError with the driver's log on failure.
  CountReduction();

  /// The count over `input` (its whole size). Binds its own framebuffers and program; the caller's vertex array is used.
  double count(const Texture2D& input, Source source);

  /// Bytes of the reduction levels held.
  std::size_t bytes() const;

 private:
  struct Bound {
    explicit Bound(Program p) : program(std::move(p)), input(program, "uInput") {}
    Program program;
    Uniform<int> input;
  };
  const std::vector<RenderTarget>& levelsFor(int width, int height);
  ProgramVariants<Bound> programs_{"fullscreen.vert", "count_reduce.frag"};
  std::map<std::pair<int, int>, std::vector<RenderTarget>> levels_;
};

}  // namespace sosvr::gles
