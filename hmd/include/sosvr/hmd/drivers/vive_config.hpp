#pragma once
// The configuration a Vive-family device keeps in flash, as Monado's and libsurvive's drivers read it: feature report
// 0x10 starts the read, then each 0x11 report carries [0x11, n ≤ 62, n bytes] of a zlib stream until n is 0; the
// stream inflates to JSON whose acc_scale, acc_bias, gyro_scale and gyro_bias calibrate the IMU (in its own axes;
// biases in m/s² and rad/s), beside the serial numbers, the model, the device class and the USB ids. The first
// devices (Vive, Vive Pro, the Vive wand, the first tracker) keep the four at the top level; the later ones (Index,
// its controllers, the 2018 tracker) in an "imu" object, where the Index controllers leave out gyro_scale (1). The
// flash area can hold bytes after the stream's end, which zlib, and the devices' own drivers, never read.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sosvr/hmd/drivers/parse_result.hpp"
#include "sosvr/hmd/drivers/vive_packet.hpp"

namespace sosvr::hmd {

inline constexpr uint8_t kViveConfigStartReportId = 0x10;
inline constexpr uint8_t kViveConfigReadReportId = 0x11;
inline constexpr size_t kViveConfigChunkMax = 62;
inline constexpr size_t kViveConfigCompressedMax = 16 * 1024;  ///< as Monado: the device's flash area
inline constexpr size_t kViveConfigJsonMax = 64 * 1024;

struct ViveConfig {
  std::optional<ViveImuCalibration> imu;  ///< absent when the JSON holds none of the four fields
  std::string serial;                     ///< device_serial_number
  std::string mainboard_serial;           ///< mb_serial_number
  std::string device_class;               ///< "hmd", "controller", …
  std::string model_number;               ///< "Utah MP", "Knuckles Right", "VIVE Tracker Pro MV", …
  std::optional<uint16_t> vendor_id, product_id;
  size_t trailing_bytes = 0;              ///< in the compressed read, after the stream's end (not read)
};

/// The payload of one 0x11 report (empty: the last one). Fails on another id, a length over 62 or past the report.
ParseResult<std::vector<uint8_t>> parseViveConfigChunk(std::span<const uint8_t> report);

/// The configuration from its JSON text. Fails on malformed JSON or a calibration field that is not three finite
/// numbers, with a scale outside 0.5 … 2 or a bias beyond 5 m/s² (accelerometer) or 1 rad/s (gyro).
ParseResult<ViveConfig> parseViveConfigJson(std::string_view json);

/// The configuration from the chunks' concatenated zlib stream, and the bytes after its end counted (as zlib reads
/// it: inflateZlibStream). Fails on a corrupt or truncated stream, a read over 16 KiB, or JSON parseViveConfigJson
/// refuses.
ParseResult<ViveConfig> parseViveConfig(std::span<const uint8_t> compressed);

}  // namespace sosvr::hmd
