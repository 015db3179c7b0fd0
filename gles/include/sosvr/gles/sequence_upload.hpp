#pragma once
// A sequence's decoded frames onto the GPU without stalling the frame being drawn: each frame goes through a pixel
// buffer object into the texture set the renderer is not drawing (double buffering), colour as Y', Cb, Cr planes
// converted to linear RGB by a shader into the sRGB colour texture (no CPU colour conversion), depth as 16-bit codes;
// then the two sets change places. A fence after each displayed frame keeps a set from being written while a frame
// that reads it may still be in flight.
#include <array>
#include <cstdint>
#include <vector>

#include "sosvr/core/playback/sequence_decoder.hpp"
#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/program_variants.hpp"
#include "sosvr/gles/render_target.hpp"

namespace sosvr::gles {

class SequenceUpload {
 public:
  /// `dataset` is a streamed one (GpuSosDataset's streaming constructor), kept by reference.
  explicit SequenceUpload(GpuSosDataset& dataset);
  ~SequenceUpload();
  SequenceUpload(const SequenceUpload&) = delete;
  SequenceUpload& operator=(const SequenceUpload&) = delete;

  /// Writes `frame` into the set not being drawn, then makes it the dataset's (the renderer draws it from the next
  /// draw on). Throws GlError when the driver refuses.
  void upload(const DecodedSosFrame& frame);
  /// Call after the draws of each displayed frame: fences the set they read.
  void frameDrawn();

  /// The colour and depth texture names the last upload wrote (for tests: never the set being drawn).
  const std::array<GLuint, 8>& lastWritten() const { return lastWritten_; }
  std::int64_t uploads() const { return uploads_; }

 private:
  struct Bound {
    explicit Bound(Program p)
        : program(std::move(p)), luma(program, "uLuma"), cb(program, "uCb"), cr(program, "uCr"), yuvToRgb(program, "uYuvToRgb"),
          sitingOffset(program, "uSitingOffset") {}
    Program program;
    Uniform<int> luma, cb, cr;
    Uniform<glm::mat4> yuvToRgb;
    Uniform<glm::vec2> sitingOffset;
  };
  void convert(const VideoFrame& colour, std::size_t pboOffset, const Texture2D& target);

  GpuSosDataset& dataset_;
  std::array<GpuPanorama, 4> back_;
  std::array<Buffer, 2> pbos_{Buffer(NoCreate), Buffer(NoCreate)};
  std::array<Texture2D, 3> planes_{Texture2D(NoCreate), Texture2D(NoCreate), Texture2D(NoCreate)};  // Y', Cb, Cr staging (R8)
  RenderTarget target_;  // its framebuffer attached to the colour texture being converted into (no texture of its own)
  ProgramVariants<Bound> convert_{"fullscreen.vert", "yuv_to_rgb.frag"};
  GLsync frontDrawn_ = nullptr, backDrawn_ = nullptr;  // the last displayed frame that read each set
  std::array<GLuint, 8> lastWritten_{};
  std::int64_t uploads_ = 0;
};

}  // namespace sosvr::gles
