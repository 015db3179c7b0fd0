#include "core/odd_video.hpp"

#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

namespace sosvr::test {

namespace {

void check(int result, const char* what) {
  if (result < 0) throw std::runtime_error(std::string("writeOddVideo: ") + what + " failed (" + std::to_string(result) + ")");
}

void drain(AVCodecContext* codec, AVFormatContext* out, AVStream* stream, AVPacket* packet) {
  while (avcodec_receive_packet(codec, packet) == 0) {
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    check(av_interleaved_write_frame(out, packet), "writing a packet");
  }
}

}  // namespace

void writeOddVideo(const std::filesystem::path& path, const OddVideo& video) {
  const AVPixelFormat format = av_get_pix_fmt(video.pixelFormat.c_str());
  if (format == AV_PIX_FMT_NONE) throw std::runtime_error("writeOddVideo: unknown pixel format " + video.pixelFormat);
  AVFormatContext* out = nullptr;
  check(avformat_alloc_output_context2(&out, nullptr, "matroska", path.c_str()), "opening the file");
  const AVCodec* encoder = avcodec_find_encoder(AV_CODEC_ID_FFV1);
  AVCodecContext* codec = avcodec_alloc_context3(encoder);
  codec->width = video.width;
  codec->height = video.height;
  codec->pix_fmt = format;
  codec->time_base = AVRational{1, 1000};
  codec->framerate = AVRational{video.fps, 1};
  codec->gop_size = 1;
  if (out->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check(avcodec_open2(codec, encoder, nullptr), "opening FFV1");
  AVStream* stream = avformat_new_stream(out, nullptr);
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = codec->framerate;
  check(avcodec_parameters_from_context(stream->codecpar, codec), "stream parameters");
  check(avio_open(&out->pb, path.c_str(), AVIO_FLAG_WRITE), "creating the file");
  check(avformat_write_header(out, nullptr), "the header");
  AVFrame* frame = av_frame_alloc();
  frame->format = format;
  frame->width = video.width;
  frame->height = video.height;
  check(av_frame_get_buffer(frame, 0), "a frame");
  AVPacket* packet = av_packet_alloc();
  for (size_t k = 0; k < video.timestampsMs.size(); ++k) {
    check(av_frame_make_writable(frame), "a writable frame");
    for (int p = 0; p < AV_NUM_DATA_POINTERS && frame->data[p]; ++p) {  // a ramp: any content decodes
      const int rows = p == 1 || p == 2 ? AV_CEIL_RSHIFT(video.height, av_pix_fmt_desc_get(format)->log2_chroma_h) : video.height;
      for (int y = 0; y < rows; ++y)
        for (int x = 0; x < frame->linesize[p]; ++x)
          frame->data[p][y * frame->linesize[p] + x] = static_cast<std::uint8_t>(64 + x + static_cast<int>(k));
    }
    frame->pts = video.timestampsMs[k];
    check(avcodec_send_frame(codec, frame), "encoding a frame");
    drain(codec, out, stream, packet);
  }
  check(avcodec_send_frame(codec, nullptr), "flushing");
  drain(codec, out, stream, packet);
  check(av_write_trailer(out), "the trailer");
  av_packet_free(&packet);
  av_frame_free(&frame);
  avcodec_free_context(&codec);
  avio_closep(&out->pb);
  avformat_free_context(out);
}

}  // namespace sosvr::test
