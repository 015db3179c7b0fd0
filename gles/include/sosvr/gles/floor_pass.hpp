#pragma once
// The speed floor `sosvr bench` sets every frame against: one full-screen pass per panorama that samples it once by
// direction and writes the eye buffer once. Any renderer that looks at every panorama costs at least this.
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
  /// Builds the program; throws GlError with the driver's log on failure.
  explicit FloorPass(const GpuSosDataset& dataset);
  /// The floor's GPU time for `eye`, in milliseconds (the wall time where the timer query disagrees with it).
  double render(const EyeCamera& eye);

 private:
  const GpuSosDataset& dataset_;
  Program program_;
  EyeRayUniforms eye_;
  Uniform<int> color_;
  VertexArray vao_;
  RenderTarget target_;
  StageTimer timer_;
};

}  // namespace sosvr::gles
