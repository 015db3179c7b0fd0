#pragma once
// What one eye's render cost and produced: GPU time per stage, the work each stage did (counted, when asked), holes
// and tiles.
#include <array>
#include <cstdint>
#include <map>

namespace sosvr::gles {

/// The renderer's stages, in frame order (DESIGN.md "The rendering pipeline").
enum class Stage { Splat, Closing, Merge, HoleFill, Resolve };
inline constexpr std::array<Stage, 5> kStages = {Stage::Splat, Stage::Closing, Stage::Merge, Stage::HoleFill, Stage::Resolve};

/// "splat", "closing", "merge", "holefill", "resolve": the names the CLI prints and bench's JSON keys.
const char* stageName(Stage stage);

/// Work of a stage, counted from the renderer's own draws: fragments rasterized (a stencil-rejected fragment is not
/// one), draws issued, and the bytes those fragments write to and read from targets and textures, from the formats
/// allocated and the texel reads each shader makes per fragment (at most: where a branch skips reads, the larger
/// side is counted). The splat's vertex reads of depth texels count in bytesRead.
struct StageWork {
  std::uint64_t fragments = 0, draws = 0, bytesWritten = 0, bytesRead = 0;
  std::uint64_t vertices = 0;  ///< submitted: the splat's point ids (its shader drops those it culls), 3 per full-screen pass
  std::uint64_t points = 0;    ///< the splat's points that reach the rasterizer (centre in the target; counted as fragments)
  StageWork& operator+=(const StageWork& other);
};

/// One draw of `fragments` fragments, each writing `bytesOut` and reading `bytesIn`.
StageWork drawWork(std::uint64_t fragments, std::uint64_t bytesOut, std::uint64_t bytesIn);

struct EyeStats {
  std::map<Stage, double> stageMs;  ///< GPU time per stage (resolve only for a scaled eye)
  bool stagesAttributed = true;     ///< false: the timer's values were absurd, stageMs is empty, use wallMs
  std::map<Stage, StageWork> work;  ///< only when the renderer counts work (SosRenderer::setCountWork)
  double holeFraction = 0.0;        ///< of eye pixels, before filling
  double wallMs = 0.0;              ///< CPU wall time from the first command to the GPU finishing
  int tilesDrawn = 0, tilesCulled = 0, tilesFarField = 0;

  /// The eye's frame time, as render, bench, soak and the study report it: the stages' GPU times summed, or the wall
  /// time where the timer could not attribute them.
  double frameMs() const;
  double stageMsOf(Stage stage) const;
};

}  // namespace sosvr::gles
