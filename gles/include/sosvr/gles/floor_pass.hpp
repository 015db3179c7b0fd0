#pragma once
// The speed floors `sosvr bench` sets frames against. The floor: one full-screen pass per panorama that samples it
// once by direction and writes the eye buffer once; any renderer that looks at every panorama costs at least this.
// The point floor: a given number of one-pixel points that read nothing; any splat of that many points costs at
// least this, whatever its shaders do.
#include <cstdint>
#include <functional>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/sos_uniforms.hpp"
#include "sosvr/gles/stage_timer.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

class FloorPass {
 public:
  /// Builds the programs; throws GlError with the driver's log on failure.
  explicit FloorPass(const GpuSosDataset& dataset);
  /// The floor's GPU time for `eye`, in milliseconds (the wall time where the timer query disagrees with it).
  double render(const EyeCamera& eye);
  /// The point floor's time for `points` points over a target of `eye`'s size, in milliseconds (likewise).
  double renderPoints(const EyeCamera& eye, std::uint64_t points);

 private:
  double timed(const char* stage, int width, int height, const std::function<void()>& draw);

  const GpuSosDataset& dataset_;
  Program program_;
  EyeRayUniforms eye_;
  Uniform<int> color_;
  Program pointProgram_;
  Uniform<glm::ivec2> pointGrid_;
  Uniform<int> pointBase_;
  VertexArray vao_;
  RenderTarget target_;
  StageTimer timer_;
};

}  // namespace sosvr::gles
