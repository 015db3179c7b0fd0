#include "sosvr/gles/sequence_upload.hpp"

#include <cstring>

#include <glm/mat4x4.hpp>

#include "sosvr/core/video/yuv_conversion.hpp"
#include "sosvr/gles/gl_error.hpp"

namespace sosvr::gles {

namespace {

void waitAndDelete(GLsync& fence) {
  if (!fence) return;
  glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
  glDeleteSync(fence);
  fence = nullptr;
}

// A region's start in the pixel buffer: GL needs an offset that is a multiple of the texel type's size (2 for the
// 16-bit depth), and odd-sized 8-bit planes would break that.
std::size_t aligned(std::size_t offset) { return (offset + 3) & ~std::size_t{3}; }

std::size_t frameBytes(const DecodedSosFrame& frame) {
  std::size_t bytes = 0;
  for (const DecodedPanorama& p : frame.panoramas) {
    for (const auto& plane : p.color.planes) bytes = aligned(bytes + plane.size());
    bytes = aligned(bytes + p.depth.size() * 2);
  }
  return bytes;
}

const void* offsetPointer(std::size_t offset) { return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset)); }

}  // namespace

SequenceUpload::SequenceUpload(GpuSosDataset& dataset) : dataset_(dataset) {
  takeGlErrors();
  back_ = dataset.makeStreamedPanoramas();
  for (Buffer& b : pbos_) b = Buffer();
  target_.framebuffer = Framebuffer();
  const GpuPanorama& p = dataset.panorama(0);
  const int w = p.color.width(), h = p.color.height();
  const int cw = (w + 1) / 2, ch = (h + 1) / 2;
  planes_[0] = Texture2D();
  planes_[0].allocate(GL_R8, w, h).setFilter(GL_NEAREST, GL_NEAREST).setLabel("sequence luma");
  for (size_t c = 1; c < 3; ++c) {
    planes_[c] = Texture2D();
    planes_[c].allocate(GL_R8, cw, ch).setFilter(GL_NEAREST, GL_NEAREST).setLabel("sequence chroma");
  }
  const std::string errors = takeGlErrors();
  if (!errors.empty()) throw GlError("allocating the sequence upload failed: " + errors);
}

SequenceUpload::~SequenceUpload() {
  if (frontDrawn_) glDeleteSync(frontDrawn_);
  if (backDrawn_) glDeleteSync(backDrawn_);
}

void SequenceUpload::frameDrawn() {
  if (frontDrawn_) glDeleteSync(frontDrawn_);
  frontDrawn_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

void SequenceUpload::convert(const VideoFrame& colour, std::size_t offset, const Texture2D& target) {
  const int widths[3] = {colour.width, colour.chromaWidth(), colour.chromaWidth()};
  const int heights[3] = {colour.height, colour.chromaHeight(), colour.chromaHeight()};
  for (size_t c = 0; c < 3; ++c) {
    planes_[c].bind(static_cast<int>(c));
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, widths[c], heights[c], GL_RED, GL_UNSIGNED_BYTE, offsetPointer(offset));
    offset = aligned(offset + colour.planes[c].size());
  }
  const Bound& b = convert_.get();
  b.program.use();
  b.luma.set(0);
  b.cb.set(1);
  b.cr.set(2);
  b.yuvToRgb.set(glm::mat4(yuvToRgb(colour.colour)));
  b.sitingOffset.set(glm::vec2(horizontalSitingOffset(colour.colour.siting), verticalSitingOffset(colour.colour.siting)));
  target_.framebuffer.attach(GL_COLOR_ATTACHMENT0, target, 0);
  target_.width = colour.width;
  target_.height = colour.height;
  drawFullscreenInto(target_);
}

void SequenceUpload::upload(const DecodedSosFrame& frame) {
  takeGlErrors();
  // The back set was last read by the displayed frame before the current one: wait until that frame is done.
  waitAndDelete(backDrawn_);
  Buffer& pbo = pbos_[static_cast<size_t>(uploads_ % 2)];
  const std::size_t bytes = frameBytes(frame);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo.id());
  glBufferData(GL_PIXEL_UNPACK_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);  // orphaned: no wait on the last use
  auto* mapped = static_cast<std::uint8_t*>(glMapBufferRange(GL_PIXEL_UNPACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes),
                                                              GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT));
  if (!mapped) {
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    throw GlError("mapping the sequence's pixel buffer failed: " + takeGlErrors());
  }
  std::size_t at = 0;
  std::array<std::size_t, 4> colourAt{}, depthAt{};
  for (size_t k = 0; k < 4; ++k) {
    const DecodedPanorama& p = frame.panoramas[k];
    colourAt[k] = at;
    for (const auto& plane : p.color.planes) {
      if (!plane.empty()) std::memcpy(mapped + at, plane.data(), plane.size());
      at = aligned(at + plane.size());
    }
    depthAt[k] = at;
    std::memcpy(mapped + at, p.depth.data(), p.depth.size() * 2);
    at = aligned(at + p.depth.size() * 2);
  }
  glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
  GLint alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of odd-width planes are packed
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  for (size_t k = 0; k < 4; ++k) {
    const DecodedPanorama& p = frame.panoramas[k];
    GpuPanorama& set = back_[k];
    if (p.color.pixels == VideoPixels::Rgba8) {
      set.color.bind(0);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, p.color.width, p.color.height, GL_RGBA, GL_UNSIGNED_BYTE, offsetPointer(colourAt[k]));
    } else {
      convert(p.color, colourAt[k], set.color);
    }
    set.depth.bind(0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, p.depthWidth, p.depthHeight, GL_RED_INTEGER, GL_UNSIGNED_SHORT, offsetPointer(depthAt[k]));
    if (set.color.levels() > 1) {
      set.color.bind(0);
      glGenerateMipmap(GL_TEXTURE_2D);
    }
    set.tiles = p.tiles;
    lastWritten_[2 * k] = set.color.id();
    lastWritten_[2 * k + 1] = set.depth.id();
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  dataset_.swapPanoramas(back_);
  std::swap(frontDrawn_, backDrawn_);  // the old front, now the back, was read by the last displayed frame
  ++uploads_;
  const std::string errors = takeGlErrors();
  if (!errors.empty()) throw GlError("uploading sequence frame " + std::to_string(frame.frame) + " failed: " + errors);
}

}  // namespace sosvr::gles
