#include "sosvr/hmd/drivers/vive_scales.hpp"

#include <array>
#include <cstdio>
#include <numbers>

#include "sosvr/hmd/drivers/samples.hpp"

namespace sosvr::hmd {

namespace {

// The answer to feature request `id`, or nothing when the device refuses it (a disconnect still throws).
std::optional<std::vector<uint8_t>> requestFeature(HidDevice& device, uint8_t id) {
  std::array<uint8_t, 65> buffer{id};
  try {
    const size_t n = device.getFeatureReport(buffer);
    return std::vector<uint8_t>(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(std::min(n, buffer.size())));
  } catch (const HidError& e) {
    if (e.kind() == HidError::Kind::Disconnected) throw;
    return std::nullopt;
  }
}

[[noreturn]] void malformed(const HidDevice& device, const std::string& why) {
  throw HidError(HidError::Kind::Io, device.info().path + ": " + why);
}

std::optional<ViveConfig> readConfig(HidDevice& device) {
  if (!requestFeature(device, kViveConfigStartReportId)) return std::nullopt;
  std::vector<uint8_t> compressed;
  // Each chunk adds at least one byte until the empty one, so the loop is bounded by the size limit.
  while (true) {
    const auto report = requestFeature(device, kViveConfigReadReportId);
    if (!report) malformed(device, "the configuration read stopped after " + std::to_string(compressed.size()) + " bytes");
    const auto chunk = parseViveConfigChunk(*report);
    if (!chunk) malformed(device, chunk.error());
    if (chunk->empty()) break;
    compressed.insert(compressed.end(), chunk->begin(), chunk->end());
    if (compressed.size() > kViveConfigCompressedMax) malformed(device, "Vive configuration longer than 16 KiB");
  }
  const auto config = parseViveConfig(compressed);
  if (!config) malformed(device, config.error());
  return config.value();
}

std::string vectorText(const glm::dvec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.5g, %.5g, %.5g)", v.x, v.y, v.z);
  return text;
}

}  // namespace

ViveImuRanges watchmanDefaultRanges() { return parseViveRangeModes(std::array<uint8_t, 3>{kViveRangeModesReportId, 3, 2}).value(); }

ViveImuCalibration watchmanCalibration(const ViveImuCalibration& configured) {
  ViveImuCalibration c = configured;
  c.accel_bias *= kGravity / 1000.0;
  return c;
}

WatchmanProtocol watchmanProtocolFor(const std::optional<ViveConfig>& config) {
  return config && config->model_number.find("Knuckles") != std::string::npos ? WatchmanProtocol::V2 : WatchmanProtocol::V1;
}

ViveImuScales readViveImuScales(HidDevice& device, const ViveImuRanges& defaultRanges) {
  ViveImuScales scales;
  scales.asked = true;
  scales.ranges = defaultRanges;
  if (const auto report = requestFeature(device, kViveRangeModesReportId)) {
    const auto ranges = parseViveRangeModes(*report);
    if (!ranges) malformed(device, ranges.error());
    scales.ranges = ranges.value();
    scales.ranges_source = ViveImuScales::Source::Device;
  }
  scales.config = readConfig(device);
  if (scales.config && scales.config->imu) scales.calibration = *scales.config->imu;
  return scales;
}

std::string ViveImuScales::describe() const {
  char text[192], fallback[64];
  std::snprintf(fallback, sizeof fallback, "the default, %.0f counts per g at rest", 32768.0 * kGravity / ranges.accel_m_s2);
  const std::string rangesFrom = ranges_source == Source::Device  ? std::string("feature report 1")
                                 : ranges_source == Source::Given ? std::string("given")
                                 : asked                          ? "feature report 1 not answered: " + std::string(fallback)
                                                                  : std::string(fallback);
  std::snprintf(text, sizeof text, "ranges ±%.0f °/s, ±%.0f g (%s)", ranges.gyro_rad_s * 180.0 / std::numbers::pi,
                ranges.accel_m_s2 / kGravity, rangesFrom.c_str());
  std::string out = text;
  if (!asked) return out + "; uncalibrated (the device's calibration comes with --capture)";
  if (!config) return out + "; no configuration read (feature report 16 not answered): uncalibrated";
  out += "; configuration of " + (config->serial.empty() ? std::string("an unnamed device") : config->serial);
  if (!config->model_number.empty()) out += " (" + config->model_number + ")";
  if (config->trailing_bytes > 0)
    out += ", " + std::to_string(config->trailing_bytes) + " bytes after its compressed stream's end ignored (as zlib reads it)";
  if (!config->imu) return out + " holds no IMU calibration: uncalibrated";
  const ViveImuCalibration& c = calibration;
  return out + ": accel scale " + vectorText(c.accel_scale) + ", bias " + vectorText(c.accel_bias) + " m/s²; gyro scale " +
         vectorText(c.gyro_scale) + ", bias " + vectorText(c.gyro_bias) + " rad/s";
}

}  // namespace sosvr::hmd
