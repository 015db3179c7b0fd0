#pragma once
// What the video reader and writer share about FFmpeg: owning pointers for its objects, its error codes as text,
// and its log, which sosvr keeps off stderr (one error line is the rule) and appends to the error it throws.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/frame.h>
}

#include <memory>
#include <string>

namespace sosvr::ffmpeg {

struct InputDeleter {
  void operator()(AVFormatContext* c) const { avformat_close_input(&c); }
};
struct CodecDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
using InputPtr = std::unique_ptr<AVFormatContext, InputDeleter>;
using CodecPtr = std::unique_ptr<AVCodecContext, CodecDeleter>;
using FramePtr = std::unique_ptr<AVFrame, FrameDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;

/// Routes FFmpeg's log into a per-thread record instead of stderr (once per process).
void quietLog();
/// av_strerror's text for `code`, with the last error FFmpeg logged on this thread (if any) after it; clears it.
std::string errorText(int code);
/// The last error FFmpeg logged on this thread, or "" ; clears it.
std::string takeLoggedError();

}  // namespace sosvr::ffmpeg
