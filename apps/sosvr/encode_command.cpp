// `sosvr encode`: an image-pattern sequence → a video sequence (eight Matroska streams), with the sizes and bitrates.
#include <cstdio>
#include <memory>
#include <optional>

#include "command.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/video/sequence_encoder.hpp"

namespace sosvr::app {

namespace {

struct EncodeOptions {
  std::string source;
  std::string out;
  std::string codec = "h264";
  int crf = 18;
  std::string depth = "lossless";
  int depthCrf = 0;
  int keyint = 30;
  double near = 0.0;
};

int runEncode(const EncodeOptions& o) {
  SequenceEncodeOptions options;
  options.colorCodec = parseVideoCodec(o.codec);
  options.colorCrf = o.crf;
  options.depthBits = parseDepthStorage(o.depth);
  options.depthCrf = o.depthCrf;
  options.keyFrameInterval = o.keyint;
  if (o.near > 0.0) options.near = o.near;
  SequenceEncodeReport report;
  {
    ProgressBar bar("encoding " + o.source);
    options.progress = [&](double f) { bar.update(f); };
    report = encodeSequence(o.source, o.out, options);
  }
  std::printf("wrote %s: %lld frames (%.2f s of content)\n", o.out.c_str(), static_cast<long long>(report.frames), report.seconds);
  std::printf("%-24s %-11s %12s %10s\n", "stream", "encoder", "bytes", "Mbit/s");
  std::uint64_t total = 0;
  for (const EncodedStream& s : report.streams) {
    std::printf("%-24s %-11s %12llu %10.3f\n", s.file.c_str(), s.encoder.c_str(), static_cast<unsigned long long>(s.bytes), s.megabitsPerSecond);
    total += s.bytes;
  }
  std::printf("%-24s %-11s %12llu %10.3f\n", "all", "", static_cast<unsigned long long>(total), static_cast<double>(total) * 8.0 / report.seconds / 1e6);
  return 0;
}

}  // namespace

Command addEncodeCommand(CLI::App& parent) {
  auto o = std::make_shared<EncodeOptions>();
  CLI::App* sub = parent.add_subcommand("encode", "Encode an image-pattern SOS sequence into video streams (FFmpeg)");
  sub->add_option("SEQ", o->source, "Sequence dataset folder (sos.json with \"sequence\")")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--out", o->out, "Folder to write (replaced only when complete)")->required();
  sub->add_option("--codec", o->codec, "Colour codec: h264 (libx264), hevc (libx265), av1 (libaom-av1)")->capture_default_str()
      ->check(CLI::IsMember({"h264", "hevc", "av1"}));
  sub->add_option("--crf", o->crf, "Colour constant rate factor (h264/hevc 0-51, av1 0-63; lower is better)")->capture_default_str()
      ->check(CLI::Range(0, 63));
  sub->add_option("--depth", o->depth, "Depth: lossless (16-bit FFV1) or lossy:10|lossy:12 (HEVC luma of the inverse depth)")
      ->capture_default_str()->check(CLI::IsMember({"lossless", "lossy:10", "lossy:12"}));
  sub->add_option("--depth-crf", o->depthCrf, "Lossy depth's constant rate factor (0-51)")->capture_default_str()->check(CLI::Range(0, 51));
  sub->add_option("--keyint", o->keyint, "Frames between key frames (seeking and looping decode from the one before)")
      ->capture_default_str()->check(CLI::Range(1, 10000));
  sub->add_option("--near", o->near, "A distance-depth source's inverse_u16 near plane in m (default: 0.9 x frame 0's nearest)")
      ->check(CLI::PositiveNumber);
  return {sub, [o] { return runEncode(*o); }};
}

}  // namespace sosvr::app
