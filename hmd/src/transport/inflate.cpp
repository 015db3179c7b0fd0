#include "sosvr/hmd/transport/inflate.hpp"

#include <algorithm>
#include <string>

#include <zlib.h>

namespace sosvr::hmd {

bool isGzip(std::span<const uint8_t> bytes) { return bytes.size() >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b; }

namespace {

enum class AfterTheEnd { Refuse, Count };

// The inflate loop both readers share: gzip members joined; after a zlib stream's end, the bytes left are refused or
// counted.
ParseResult<InflatedStream> inflateStream(std::span<const uint8_t> compressed, size_t maxBytes, AfterTheEnd after) {
  using R = ParseResult<InflatedStream>;
  if (compressed.empty()) return R::fail("compressed data is empty");
  const bool gzip = isGzip(compressed);
  z_stream z{};
  if (inflateInit2(&z, gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK) return R::fail("zlib could not start");
  InflatedStream out;
  std::vector<uint8_t> block(64 * 1024);
  size_t consumed = 0;
  int status = Z_OK;
  while (true) {
    // zlib counts in uInt: feed the input in pieces it can hold.
    const size_t left = compressed.size() - consumed;
    z.next_in = const_cast<Bytef*>(compressed.data() + consumed);
    z.avail_in = static_cast<uInt>(std::min<size_t>(left, 1u << 30));
    const uInt offered = z.avail_in;
    z.next_out = block.data();
    z.avail_out = static_cast<uInt>(block.size());
    status = inflate(&z, Z_NO_FLUSH);
    consumed += offered - z.avail_in;
    const size_t produced = block.size() - z.avail_out;
    if (out.bytes.size() + produced > maxBytes) {
      inflateEnd(&z);
      return R::fail("inflates to more than " + std::to_string(maxBytes) + " bytes");
    }
    out.bytes.insert(out.bytes.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(produced));
    if (status == Z_STREAM_END) {
      if (consumed == compressed.size()) break;
      if (!gzip && after == AfterTheEnd::Count) {
        out.trailing_bytes = compressed.size() - consumed;
        break;
      }
      // Another gzip member follows (gzip allows concatenation); a zlib stream must end the data.
      if (!gzip || !isGzip(compressed.subspan(consumed))) {
        inflateEnd(&z);
        return R::fail(std::to_string(compressed.size() - consumed) + " bytes follow the end of the compressed stream");
      }
      inflateReset(&z);
      continue;
    }
    if (status != Z_OK && status != Z_BUF_ERROR) {
      const std::string why = z.msg ? z.msg : "corrupt data";
      inflateEnd(&z);
      return R::fail("corrupt compressed data at byte " + std::to_string(consumed) + ": " + why);
    }
    if (produced == 0 && consumed == compressed.size()) {
      inflateEnd(&z);
      return R::fail("compressed data ends early (truncated after " + std::to_string(consumed) + " bytes)");
    }
  }
  inflateEnd(&z);
  return R::ok(std::move(out));
}

}  // namespace

ParseResult<std::vector<uint8_t>> inflateBytes(std::span<const uint8_t> compressed, size_t maxBytes) {
  auto inflated = inflateStream(compressed, maxBytes, AfterTheEnd::Refuse);
  if (!inflated) return ParseResult<std::vector<uint8_t>>::fail(inflated.error());
  return ParseResult<std::vector<uint8_t>>::ok(std::move(inflated).take().bytes);
}

ParseResult<InflatedStream> inflateZlibStream(std::span<const uint8_t> compressed, size_t maxBytes) {
  if (isGzip(compressed)) return ParseResult<InflatedStream>::fail("a gzip stream where a zlib stream was expected");
  return inflateStream(compressed, maxBytes, AfterTheEnd::Count);
}

}  // namespace sosvr::hmd
