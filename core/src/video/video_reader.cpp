#include "sosvr/core/video/video_reader.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "sosvr/core/error.hpp"
#include "video/ffmpeg_support.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

namespace sosvr {

namespace fs = std::filesystem;

namespace {

YuvColour colourOf(const AVCodecParameters& p) {
  YuvColour c;
  switch (p.color_space) {
    case AVCOL_SPC_BT709: c.matrix = YuvMatrix::Bt709; break;
    case AVCOL_SPC_BT470BG:
    case AVCOL_SPC_SMPTE170M: c.matrix = YuvMatrix::Bt601; break;
    case AVCOL_SPC_BT2020_NCL: c.matrix = YuvMatrix::Bt2020; break;
    default: c.matrix = p.height < 720 ? YuvMatrix::Bt601 : YuvMatrix::Bt709;  // what players assume untagged
  }
  c.range = p.color_range == AVCOL_RANGE_JPEG || p.format == AV_PIX_FMT_YUVJ420P ? YuvRange::Full : YuvRange::Limited;
  switch (p.chroma_location) {
    case AVCHROMA_LOC_CENTER: c.siting = ChromaSiting::Center; break;
    case AVCHROMA_LOC_TOPLEFT: c.siting = ChromaSiting::TopLeft; break;
    default: c.siting = ChromaSiting::Left;  // MPEG-2's and H.264's default, also when untagged
  }
  return c;
}

// Seconds to the millisecond, as a Matroska timestamp holds them ("0.117").
std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

}  // namespace

struct VideoReader::State {
  fs::path path;
  VideoStreamInfo info;
  ffmpeg::InputPtr format;
  ffmpeg::CodecPtr codec;
  ffmpeg::PacketPtr packet{av_packet_alloc()};
  ffmpeg::FramePtr decoded{av_frame_alloc()};
  int stream = -1;
  AVRational timeBase{1, 1};
  std::int64_t startTime = 0;  // the stream's first timestamp (frame 0)
  std::int64_t next = 0;       // the index the next frame returned must have
  std::int64_t skipUntil = 0;  // after a seek: frames before it are decoded and dropped
  bool flushing = false, ended = false;

  [[noreturn]] void fail(const std::string& what) const { throw Error(path.string() + ": " + what); }
  [[noreturn]] void failAt(std::int64_t frame, const std::string& what) const {
    fail("frame " + std::to_string(frame) + ": " + what);
  }

  // The frame's index on the constant frame-rate grid from its timestamp; off the grid by more than a quarter frame
  // (a variable frame rate, a duplicated or missing frame) is refused.
  std::int64_t indexOf(const AVFrame& f) const {
    if (f.best_effort_timestamp == AV_NOPTS_VALUE) return next;
    const std::int64_t ts = f.best_effort_timestamp - startTime;
    const double frames = static_cast<double>(ts) * timeBase.num / timeBase.den * info.rate.numerator / info.rate.denominator;
    const std::int64_t index = std::llround(frames);
    if (std::fabs(frames - static_cast<double>(index)) > 0.25)
      failAt(next, "timestamp " + secondsText(static_cast<double>(ts) * timeBase.num / timeBase.den) + " s is off the " +
                       frameRateText(info.rate) + " fps grid (a variable frame rate; sosvr needs a constant one)");
    return index;
  }

  void copyOut(const AVFrame& f, VideoFrame& out) const {
    out.width = info.width;
    out.height = info.height;
    out.pixels = info.pixels;
    out.colour = info.colour;
    if (f.width != info.width || f.height != info.height)
      failAt(next, "frame is " + std::to_string(f.width) + "x" + std::to_string(f.height) + ", the stream " +
                       std::to_string(info.width) + "x" + std::to_string(info.height));
    if (info.pixels == VideoPixels::Yuv420p8) {
      out.gray.clear();
      const int widths[3] = {info.width, out.chromaWidth(), out.chromaWidth()};
      const int heights[3] = {info.height, out.chromaHeight(), out.chromaHeight()};
      for (size_t p = 0; p < 3; ++p) {
        out.planes[p].resize(static_cast<size_t>(widths[p]) * heights[p]);
        for (int y = 0; y < heights[p]; ++y)
          std::memcpy(out.planes[p].data() + static_cast<size_t>(y) * widths[p], f.data[p] + static_cast<std::ptrdiff_t>(y) * f.linesize[p],
                      static_cast<size_t>(widths[p]));
      }
      return;
    }
    for (auto& plane : out.planes) plane.clear();
    out.gray.resize(static_cast<size_t>(info.width) * info.height);
    for (int y = 0; y < info.height; ++y) {
      const auto* row = reinterpret_cast<const std::uint16_t*>(f.data[0] + static_cast<std::ptrdiff_t>(y) * f.linesize[0]);
      std::uint16_t* dst = out.gray.data() + static_cast<size_t>(y) * info.width;
      if (info.bits == 16) std::memcpy(dst, row, static_cast<size_t>(info.width) * 2);
      else
        for (int x = 0; x < info.width; ++x) dst[x] = depthCodeFromBits(row[x], info.bits);
    }
  }

  // Feeds packets until the decoder hands over a frame: true with `decoded` filled, false at the end.
  bool decodeOne() {
    for (;;) {
      const int got = avcodec_receive_frame(codec.get(), decoded.get());
      if (got == 0) return true;
      if (got == AVERROR_EOF) return false;
      if (got != AVERROR(EAGAIN)) failAt(next, "decoding failed: " + ffmpeg::errorText(got));
      if (flushing) return false;
      const int read = av_read_frame(format.get(), packet.get());
      if (read == AVERROR_EOF) {
        flushing = true;
        avcodec_send_packet(codec.get(), nullptr);
        continue;
      }
      if (read < 0) failAt(next, "reading failed: " + ffmpeg::errorText(read));
      if (packet->stream_index == stream) {
        const int sent = avcodec_send_packet(codec.get(), packet.get());
        av_packet_unref(packet.get());
        if (sent < 0 && sent != AVERROR(EAGAIN)) failAt(next, "decoding failed: " + ffmpeg::errorText(sent));
      } else {
        av_packet_unref(packet.get());
      }
    }
  }
};

VideoReader::VideoReader(const fs::path& path, int threads) : state_(std::make_unique<State>()) {
  ffmpeg::quietLog();
  State& s = *state_;
  s.path = path;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) s.fail("file not found");
  AVFormatContext* opened = nullptr;
  if (const int r = avformat_open_input(&opened, path.c_str(), nullptr, nullptr); r < 0)
    s.fail("not a video file FFmpeg reads: " + ffmpeg::errorText(r));
  s.format.reset(opened);
  if (const int r = avformat_find_stream_info(opened, nullptr); r < 0) s.fail("unreadable stream: " + ffmpeg::errorText(r));
  const AVCodec* decoder = nullptr;
  s.stream = av_find_best_stream(opened, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (s.stream == AVERROR_DECODER_NOT_FOUND) s.fail("its video codec has no decoder in this FFmpeg build");
  if (s.stream < 0) s.fail("no video stream");
  const AVStream& st = *opened->streams[s.stream];
  const AVCodecParameters& p = *st.codecpar;
  s.timeBase = st.time_base;
  s.startTime = st.start_time == AV_NOPTS_VALUE ? 0 : st.start_time;
  VideoStreamInfo& info = s.info;
  info.width = p.width;
  info.height = p.height;
  info.codec = decoder->name;
  const char* formatName = av_get_pix_fmt_name(static_cast<AVPixelFormat>(p.format));
  info.pixelFormat = formatName ? formatName : "unknown";
  switch (p.format) {
    case AV_PIX_FMT_YUV420P:
    case AV_PIX_FMT_YUVJ420P: info.pixels = VideoPixels::Yuv420p8, info.bits = 8; break;
    case AV_PIX_FMT_GRAY16LE: info.pixels = VideoPixels::Gray16, info.bits = 16; break;
    case AV_PIX_FMT_GRAY12LE: info.pixels = VideoPixels::Gray16, info.bits = 12; break;
    case AV_PIX_FMT_GRAY10LE: info.pixels = VideoPixels::Gray16, info.bits = 10; break;
    default:
      s.fail("pixel format " + info.pixelFormat + " is not read (colour: yuv420p or yuvj420p; depth: gray16le, gray12le, gray10le)");
  }
  info.colour = colourOf(p);
  const AVRational rate = st.avg_frame_rate.num > 0 ? st.avg_frame_rate : st.r_frame_rate;
  if (rate.num <= 0 || rate.den <= 0) s.fail("the stream states no frame rate");
  info.rate = {rate.num, rate.den};
  if (st.nb_frames > 0) info.frames = st.nb_frames;
  else if (opened->duration != AV_NOPTS_VALUE && opened->duration > 0)
    info.frames = std::llround(static_cast<double>(opened->duration) / AV_TIME_BASE * rate.num / rate.den);
  s.codec.reset(avcodec_alloc_context3(decoder));
  if (!s.codec) s.fail("out of memory");
  if (const int r = avcodec_parameters_to_context(s.codec.get(), &p); r < 0) s.fail("decoder setup failed: " + ffmpeg::errorText(r));
  s.codec->thread_count = threads;
  if (const int r = avcodec_open2(s.codec.get(), decoder, nullptr); r < 0)
    s.fail("the " + info.codec + " decoder refused the stream: " + ffmpeg::errorText(r));
}

VideoReader::~VideoReader() = default;
VideoReader::VideoReader(VideoReader&&) noexcept = default;
VideoReader& VideoReader::operator=(VideoReader&&) noexcept = default;

const VideoStreamInfo& VideoReader::info() const { return state_->info; }
const fs::path& VideoReader::path() const { return state_->path; }

bool VideoReader::read(VideoFrame& frame) {
  State& s = *state_;
  for (;;) {
    if (s.ended || !s.decodeOne()) {
      s.ended = true;
      return false;
    }
    const std::int64_t index = s.indexOf(*s.decoded);
    if (index < s.skipUntil) {
      av_frame_unref(s.decoded.get());
      continue;
    }
    if (index != s.next)
      s.failAt(s.next, "the stream's next frame is " + std::to_string(index) + " (a missing or repeated frame, or a variable frame rate)");
    s.copyOut(*s.decoded, frame);
    av_frame_unref(s.decoded.get());
    frame.index = s.next++;
    return true;
  }
}

void VideoReader::seek(std::int64_t index) {
  State& s = *state_;
  const std::int64_t ts = av_rescale_q(index, AVRational{static_cast<int>(s.info.rate.denominator), static_cast<int>(s.info.rate.numerator)},
                                       s.timeBase);
  if (const int r = av_seek_frame(s.format.get(), s.stream, s.startTime + ts, AVSEEK_FLAG_BACKWARD); r < 0)
    s.failAt(index, "seeking failed: " + ffmpeg::errorText(r));
  avcodec_flush_buffers(s.codec.get());
  s.flushing = s.ended = false;
  s.skipUntil = s.next = index;
}

void requireSequenceStream(const VideoReader& reader, VideoPixels pixels, std::int64_t frames) {
  const VideoStreamInfo& info = reader.info();
  const bool colour = pixels != VideoPixels::Gray16;
  if (info.pixels != pixels)
    throw Error(reader.path().string() + ": a " + info.pixelFormat + " stream where " +
                (colour ? "colour (yuv420p)" : "depth (gray16le, gray12le or gray10le)") + " belongs");
  if (info.frames >= 0 && info.frames != frames)
    throw Error(reader.path().string() + ": the stream holds " + std::to_string(info.frames) + " frames, the sequence " + std::to_string(frames));
}

}  // namespace sosvr
