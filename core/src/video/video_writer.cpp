#include "sosvr/core/video/video_writer.hpp"

#include <cstring>

#include "sosvr/core/error.hpp"
#include "video/ffmpeg_support.hpp"

extern "C" {
#include <libavutil/opt.h>
}

namespace sosvr {

namespace fs = std::filesystem;

VideoCodec parseVideoCodec(const std::string& name) {
  if (name == "h264") return VideoCodec::H264;
  if (name == "hevc") return VideoCodec::Hevc;
  if (name == "av1") return VideoCodec::Av1;
  if (name == "ffv1") return VideoCodec::Ffv1;
  throw Error("unknown codec \"" + name + "\" (h264, hevc, av1 or ffv1)");
}

std::string videoCodecName(VideoCodec codec) {
  switch (codec) {
    case VideoCodec::H264: return "h264";
    case VideoCodec::Hevc: return "hevc";
    case VideoCodec::Av1: return "av1";
    case VideoCodec::Ffv1: return "ffv1";
  }
  return "h264";
}

std::string videoEncoderName(VideoCodec codec) {
  switch (codec) {
    case VideoCodec::H264: return "libx264";
    case VideoCodec::Hevc: return "libx265";
    case VideoCodec::Av1: return "libaom-av1";
    case VideoCodec::Ffv1: return "ffv1";
  }
  return "libx264";
}

VideoEncoding colourEncoding(VideoCodec codec, int crf, int keyFrameInterval) {
  VideoEncoding e;
  e.codec = codec;
  e.crf = crf;
  e.keyFrameInterval = keyFrameInterval;
  return e;
}

VideoEncoding depthEncoding(int bits, int crf, int keyFrameInterval) {
  VideoEncoding e;
  e.codec = bits == 16 ? VideoCodec::Ffv1 : VideoCodec::Hevc;
  e.crf = crf;
  e.pixels = VideoPixels::Gray16;
  e.bits = bits;
  e.keyFrameInterval = keyFrameInterval;
  return e;
}

void validateVideoEncoding(const VideoEncoding& e) {
  const int maxCrf = e.codec == VideoCodec::Av1 ? 63 : 51;
  if (e.codec != VideoCodec::Ffv1 && (e.crf < 0 || e.crf > maxCrf))
    throw Error("CRF " + std::to_string(e.crf) + " is outside " + videoCodecName(e.codec) + "'s 0 to " + std::to_string(maxCrf));
  if (e.keyFrameInterval < 1) throw Error("the key-frame interval must be at least 1 frame");
  if (e.pixels == VideoPixels::Yuv420p8) {
    if (e.codec == VideoCodec::Ffv1) throw Error("colour goes to h264, hevc or av1 (ffv1 is for lossless depth)");
    if (e.bits != 8) throw Error("colour streams are 8-bit");
    return;
  }
  if (e.bits == 16 && e.codec != VideoCodec::Ffv1) throw Error("16-bit depth is lossless FFV1 only");
  if ((e.bits == 10 || e.bits == 12) && e.codec != VideoCodec::Hevc) throw Error("lossy depth is HEVC (10 or 12 bits)");
  if (e.bits != 10 && e.bits != 12 && e.bits != 16) throw Error("depth streams are 16-bit (lossless) or 10 or 12-bit (lossy)");
}

namespace {

AVPixelFormat pixelFormatOf(const VideoEncoding& e) {
  if (e.pixels == VideoPixels::Yuv420p8) return AV_PIX_FMT_YUV420P;
  return e.bits == 16 ? AV_PIX_FMT_GRAY16LE : e.bits == 12 ? AV_PIX_FMT_GRAY12LE : AV_PIX_FMT_GRAY10LE;
}

AVColorSpace colorSpaceOf(YuvMatrix m) {
  return m == YuvMatrix::Bt601 ? AVCOL_SPC_SMPTE170M : m == YuvMatrix::Bt709 ? AVCOL_SPC_BT709 : AVCOL_SPC_BT2020_NCL;
}

AVChromaLocation chromaLocationOf(ChromaSiting s) {
  return s == ChromaSiting::Center ? AVCHROMA_LOC_CENTER : s == ChromaSiting::Left ? AVCHROMA_LOC_LEFT : AVCHROMA_LOC_TOPLEFT;
}

struct OutputDeleter {
  void operator()(AVFormatContext* c) const {
    if (c->pb) avio_closep(&c->pb);
    avformat_free_context(c);
  }
};

}  // namespace

struct VideoWriter::State {
  fs::path path;
  VideoEncoding encoding;
  int width = 0, height = 0;
  std::unique_ptr<AVFormatContext, OutputDeleter> format;
  ffmpeg::CodecPtr codec;
  ffmpeg::FramePtr frame{av_frame_alloc()};
  ffmpeg::PacketPtr packet{av_packet_alloc()};
  AVStream* stream = nullptr;
  std::int64_t written = 0;
  bool finished = false;

  [[noreturn]] void fail(const std::string& what) const { throw Error(path.string() + ": " + what); }

  void drain() {
    for (;;) {
      const int r = avcodec_receive_packet(codec.get(), packet.get());
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) fail("encoding failed at frame " + std::to_string(written) + ": " + ffmpeg::errorText(r));
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int w = av_interleaved_write_frame(format.get(), packet.get()); w < 0) fail("write failed: " + ffmpeg::errorText(w));
    }
  }
};

VideoWriter::VideoWriter(const fs::path& path, int width, int height, FrameRate rate, const VideoEncoding& encoding)
    : state_(std::make_unique<State>()) {
  ffmpeg::quietLog();
  State& s = *state_;
  s.path = path;
  s.encoding = encoding;
  s.width = width;
  s.height = height;
  try {
    validateVideoEncoding(encoding);
  } catch (const Error& e) {
    s.fail(e.what());
  }
  AVFormatContext* out = nullptr;
  if (const int r = avformat_alloc_output_context2(&out, nullptr, "matroska", path.c_str()); r < 0 || !out)
    s.fail("cannot create a Matroska file: " + ffmpeg::errorText(r));
  s.format.reset(out);
  const std::string encoderName = videoEncoderName(encoding.codec);
  const AVCodec* encoder = avcodec_find_encoder_by_name(encoderName.c_str());
  if (!encoder) s.fail("this FFmpeg build has no " + encoderName + " encoder");
  s.codec.reset(avcodec_alloc_context3(encoder));
  AVCodecContext& c = *s.codec;
  c.width = width;
  c.height = height;
  c.pix_fmt = pixelFormatOf(encoding);
  c.time_base = AVRational{static_cast<int>(rate.denominator), static_cast<int>(rate.numerator)};
  c.framerate = AVRational{static_cast<int>(rate.numerator), static_cast<int>(rate.denominator)};
  c.gop_size = encoding.codec == VideoCodec::Ffv1 ? 1 : encoding.keyFrameInterval;
  c.max_b_frames = 0;  // decode order is display order: a frame is out as soon as its packet is in
  c.thread_count = 0;
  if (encoding.pixels == VideoPixels::Yuv420p8) {
    c.colorspace = colorSpaceOf(encoding.colour.matrix);
    c.color_range = encoding.colour.range == YuvRange::Full ? AVCOL_RANGE_JPEG : AVCOL_RANGE_MPEG;
    c.color_primaries = encoding.colour.matrix == YuvMatrix::Bt2020 ? AVCOL_PRI_BT2020 : AVCOL_PRI_BT709;
    c.color_trc = AVCOL_TRC_IEC61966_2_1;  // sRGB: what sosvr's 8-bit colour is
    c.chroma_sample_location = chromaLocationOf(encoding.colour.siting);
  } else {
    c.color_range = AVCOL_RANGE_JPEG;  // depth codes use every value
  }
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  const std::string crf = std::to_string(encoding.crf);
  switch (encoding.codec) {
    case VideoCodec::H264: av_opt_set(c.priv_data, "crf", crf.c_str(), 0); break;
    case VideoCodec::Hevc:
      av_opt_set(c.priv_data, "crf", crf.c_str(), 0);
      av_opt_set(c.priv_data, "x265-params", "log-level=error", 0);
      break;
    case VideoCodec::Av1:
      c.bit_rate = 0;  // constant quality
      av_opt_set(c.priv_data, "crf", crf.c_str(), 0);
      av_opt_set(c.priv_data, "cpu-used", "6", 0);
      av_opt_set(c.priv_data, "row-mt", "1", 0);
      break;
    case VideoCodec::Ffv1:
      c.level = 3;
      av_opt_set(c.priv_data, "slicecrc", "1", 0);  // damage is detected, not decoded as depth
      break;
  }
  if (const int r = avcodec_open2(&c, encoder, nullptr); r < 0) s.fail(encoderName + " refused the stream: " + ffmpeg::errorText(r));
  s.stream = avformat_new_stream(out, nullptr);
  if (!s.stream) s.fail("out of memory");
  s.stream->time_base = c.time_base;
  s.stream->avg_frame_rate = c.framerate;
  if (const int r = avcodec_parameters_from_context(s.stream->codecpar, &c); r < 0) s.fail("stream setup failed: " + ffmpeg::errorText(r));
  if (const int r = avio_open(&out->pb, path.c_str(), AVIO_FLAG_WRITE); r < 0) s.fail("cannot write: " + ffmpeg::errorText(r));
  if (const int r = avformat_write_header(out, nullptr); r < 0) s.fail("cannot write the header: " + ffmpeg::errorText(r));
  AVFrame& f = *s.frame;
  f.format = c.pix_fmt;
  f.width = width;
  f.height = height;
  if (const int r = av_frame_get_buffer(&f, 0); r < 0) s.fail("out of memory: " + ffmpeg::errorText(r));
}

VideoWriter::~VideoWriter() = default;
VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&&) noexcept = default;

void VideoWriter::write(const VideoFrame& in) {
  State& s = *state_;
  if (in.width != s.width || in.height != s.height || in.pixels != s.encoding.pixels)
    s.fail("frame " + std::to_string(s.written) + " is " + std::to_string(in.width) + "x" + std::to_string(in.height) +
           (in.pixels == s.encoding.pixels ? "" : " of other pixels") + ", the stream " + std::to_string(s.width) + "x" +
           std::to_string(s.height));
  AVFrame& f = *s.frame;
  if (const int r = av_frame_make_writable(&f); r < 0) s.fail("out of memory: " + ffmpeg::errorText(r));
  if (in.pixels == VideoPixels::Yuv420p8) {
    const int widths[3] = {in.width, in.chromaWidth(), in.chromaWidth()};
    const int heights[3] = {in.height, in.chromaHeight(), in.chromaHeight()};
    for (size_t p = 0; p < 3; ++p)
      for (int y = 0; y < heights[p]; ++y)
        std::memcpy(f.data[p] + static_cast<std::ptrdiff_t>(y) * f.linesize[p], in.planes[p].data() + static_cast<size_t>(y) * widths[p],
                    static_cast<size_t>(widths[p]));
  } else {
    for (int y = 0; y < in.height; ++y) {
      auto* row = reinterpret_cast<std::uint16_t*>(f.data[0] + static_cast<std::ptrdiff_t>(y) * f.linesize[0]);
      const std::uint16_t* src = in.gray.data() + static_cast<size_t>(y) * in.width;
      if (s.encoding.bits == 16) std::memcpy(row, src, static_cast<size_t>(in.width) * 2);
      else
        for (int x = 0; x < in.width; ++x) row[x] = depthCodeToBits(src[x], s.encoding.bits);
    }
  }
  f.pts = s.written++;
  if (const int r = avcodec_send_frame(s.codec.get(), &f); r < 0)
    s.fail("encoding failed at frame " + std::to_string(f.pts) + ": " + ffmpeg::errorText(r));
  s.drain();
}

std::uint64_t VideoWriter::finish() {
  State& s = *state_;
  if (!s.finished) {
    s.finished = true;
    if (const int r = avcodec_send_frame(s.codec.get(), nullptr); r < 0) s.fail("flushing the encoder failed: " + ffmpeg::errorText(r));
    s.drain();
    if (const int r = av_write_trailer(s.format.get()); r < 0) s.fail("cannot finish the file: " + ffmpeg::errorText(r));
    if (const int r = avio_closep(&s.format->pb); r < 0) s.fail("close failed: " + ffmpeg::errorText(r));
  }
  std::error_code ec;
  const auto size = fs::file_size(s.path, ec);
  return ec ? 0 : static_cast<std::uint64_t>(size);
}

}  // namespace sosvr
