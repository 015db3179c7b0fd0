#pragma once
// HID capture files (docs/hid-capture.md): everything a device said and was told, with host timestamps, so that a
// session can be replayed through the same drivers. Little-endian, append-only, flushed per record, so that a
// recording cut by a crash loses at most the record being written.
//   header: "SOSVRHID" | u16 version 1 | u32 n | n bytes of JSON describing the device (HidDeviceInfo)
//   record: u8 type | u8 0 | u16 payload length (≤ 4096) | i64 host time (ns since the capture started) | payload
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

enum class CaptureRecordType : uint8_t {
  InputReport = 1,    ///< an input report, id first
  FeatureGet = 2,     ///< the answer to a feature-report request, id first
  FeatureSent = 3,    ///< a feature report the host sent
  Disconnect = 4,     ///< the device went away (empty payload)
  Reconnect = 5,      ///< the device came back; payload: JSON of its (possibly new) HidDeviceInfo
};

inline constexpr size_t kCaptureMaxPayload = 4096;

struct CaptureRecord {
  CaptureRecordType type = CaptureRecordType::InputReport;
  int64_t time_ns = 0;
  std::vector<uint8_t> payload;
  HidDeviceInfo device;  ///< Reconnect only
  size_t offset = 0;     ///< where the record starts in the file (for messages)
};

struct Capture {
  HidDeviceInfo device;
  std::vector<CaptureRecord> records;
  size_t dropped_tail_bytes = 0;  ///< with salvage: the bytes of a cut last record that were dropped
};

/// What to do with a last record cut short (a recording stopped by a crash, a kill or a full disk).
enum class CaptureTail {
  Strict,   ///< an error naming its offset
  Salvage,  ///< drop it (counted in dropped_tail_bytes) and keep every complete record before it
};

/// Parses a whole capture. Throws sosvr::Error("<source>: byte N: …") naming the offset of the first problem: bad
/// magic or version, a truncated header or record, malformed device JSON, an unknown record type, a payload over
/// 4096 bytes, time going backwards.
Capture parseCapture(std::span<const uint8_t> bytes, const std::string& source, CaptureTail tail = CaptureTail::Strict);

/// Reads and parses a capture file (Error naming the file when it cannot be read).
Capture readCaptureFile(const std::string& path, CaptureTail tail = CaptureTail::Strict);

/// Appends records to a new capture file. Every record is flushed as written.
class CaptureWriter {
 public:
  /// Creates (truncates) `path` and writes the header; throws sosvr::Error when it cannot.
  CaptureWriter(const std::string& path, const HidDeviceInfo& device);
  ~CaptureWriter();
  CaptureWriter(const CaptureWriter&) = delete;
  CaptureWriter& operator=(const CaptureWriter&) = delete;

  void append(CaptureRecordType type, int64_t timeNs, std::span<const uint8_t> payload);
  void appendReconnect(int64_t timeNs, const HidDeviceInfo& device);
  const std::string& path() const { return path_; }
  size_t records() const { return records_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  size_t records_ = 0;
  int64_t lastTimeNs_ = 0;
};

std::string deviceInfoToJson(const HidDeviceInfo& device);

}  // namespace sosvr::hmd
