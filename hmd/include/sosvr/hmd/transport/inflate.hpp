#pragma once
// zlib's inflate over a byte span, size-bounded: the Vive's configuration (a zlib stream) and gzip-compressed usbmon
// captures. Pure: no file access, never throws.
#include <cstdint>
#include <span>
#include <vector>

#include "sosvr/hmd/drivers/parse_result.hpp"

namespace sosvr::hmd {

/// True when the bytes start with gzip's magic (1f 8b).
bool isGzip(std::span<const uint8_t> bytes);

/// Inflates one zlib or gzip stream (told apart by its header; concatenated gzip members are joined). Fails on a
/// corrupt or truncated stream, trailing bytes after a zlib stream, or output beyond `maxBytes`.
ParseResult<std::vector<uint8_t>> inflateBytes(std::span<const uint8_t> compressed, size_t maxBytes);

struct InflatedStream {
  std::vector<uint8_t> bytes;
  size_t trailing_bytes = 0;  ///< after the stream's end: not part of it
};

/// Inflates one zlib stream as zlib itself reads one (and Monado's and ouvrt's Vive drivers with it): the stream ends
/// where zlib says it does (Z_STREAM_END), and whatever follows in `compressed` (the rest of a device's flash area) is
/// counted, not read. Fails on a corrupt or truncated stream, a gzip one, or output beyond `maxBytes`.
ParseResult<InflatedStream> inflateZlibStream(std::span<const uint8_t> compressed, size_t maxBytes);

}  // namespace sosvr::hmd
