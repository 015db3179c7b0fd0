#include "sosvr/hmd/drivers/vive_config.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "sosvr/hmd/transport/inflate.hpp"

namespace sosvr::hmd {

namespace {

// One calibration vector: absent leaves `out` as it is; present, it must be three finite numbers in [low, high].
std::optional<std::string> readVector(const nlohmann::json& doc, const char* key, double low, double high, glm::dvec3& out) {
  if (!doc.contains(key)) return std::nullopt;
  const nlohmann::json& v = doc[key];
  if (!v.is_array() || v.size() != 3) return std::string(key) + " is not a list of three numbers";
  for (int i = 0; i < 3; ++i) {
    if (!v[static_cast<size_t>(i)].is_number()) return std::string(key) + "[" + std::to_string(i) + "] is not a number";
    const double x = v[static_cast<size_t>(i)].get<double>();
    if (!std::isfinite(x) || x < low || x > high)
      return std::string(key) + "[" + std::to_string(i) + "] = " + std::to_string(x) + " is outside " + std::to_string(low) + " ... " +
             std::to_string(high);
    out[i] = x;
  }
  return std::nullopt;
}

std::string stringField(const nlohmann::json& doc, const char* key) {
  return doc.contains(key) && doc[key].is_string() ? doc[key].get<std::string>() : std::string();
}

std::optional<uint16_t> idField(const nlohmann::json& doc, const char* key) {
  if (!doc.contains(key) || !doc[key].is_number_integer()) return std::nullopt;
  const auto v = doc[key].get<int64_t>();
  if (v < 0 || v > 0xFFFF) return std::nullopt;
  return static_cast<uint16_t>(v);
}

}  // namespace

ParseResult<std::vector<uint8_t>> parseViveConfigChunk(std::span<const uint8_t> b) {
  using R = ParseResult<std::vector<uint8_t>>;
  if (b.size() < 2) return R::fail("Vive configuration report is " + std::to_string(b.size()) + " bytes, expected at least 2");
  if (b[0] != kViveConfigReadReportId)
    return R::fail("feature report id " + std::to_string(b[0]) + " is not the Vive configuration report 17");
  const size_t n = b[1];
  if (n > kViveConfigChunkMax) return R::fail("Vive configuration chunk of " + std::to_string(n) + " bytes (at most 62)");
  if (2 + n > b.size())
    return R::fail("Vive configuration chunk of " + std::to_string(n) + " bytes in a report of " + std::to_string(b.size()));
  return R::ok({b.begin() + 2, b.begin() + 2 + static_cast<std::ptrdiff_t>(n)});
}

ParseResult<ViveConfig> parseViveConfigJson(std::string_view json) {
  using R = ParseResult<ViveConfig>;
  const nlohmann::json doc = nlohmann::json::parse(json, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return R::fail("Vive configuration is not a JSON object");
  ViveConfig config;
  // The later devices' calibration is in "imu" (its keys named imu.KEY in errors), the first ones' at the top.
  const bool nested = doc.contains("imu");
  if (nested && !doc["imu"].is_object()) return R::fail("Vive configuration: imu is not an object");
  const nlohmann::json& block = nested ? doc["imu"] : doc;
  ViveImuCalibration imu;
  const char* keys[] = {"acc_scale", "acc_bias", "gyro_scale", "gyro_bias"};
  glm::dvec3* fields[] = {&imu.accel_scale, &imu.accel_bias, &imu.gyro_scale, &imu.gyro_bias};
  const double lows[] = {0.5, -5.0, 0.5, -1.0}, highs[] = {2.0, 5.0, 2.0, 1.0};
  bool any = false;
  for (int k = 0; k < 4; ++k) {
    if (const auto why = readVector(block, keys[k], lows[k], highs[k], *fields[k]))
      return R::fail("Vive configuration: " + std::string(nested ? "imu." : "") + *why);
    any = any || block.contains(keys[k]);
  }
  if (any) config.imu = imu;
  config.model_number = stringField(doc, "model_number");
  config.serial = stringField(doc, "device_serial_number");
  config.mainboard_serial = stringField(doc, "mb_serial_number");
  config.device_class = stringField(doc, "device_class");
  config.vendor_id = idField(doc, "device_vid");
  config.product_id = idField(doc, "device_pid");
  return R::ok(std::move(config));
}

ParseResult<ViveConfig> parseViveConfig(std::span<const uint8_t> compressed) {
  if (compressed.size() > kViveConfigCompressedMax)
    return ParseResult<ViveConfig>::fail("Vive configuration of " + std::to_string(compressed.size()) + " bytes (at most 16 KiB)");
  const auto json = inflateZlibStream(compressed, kViveConfigJsonMax);
  if (!json) return ParseResult<ViveConfig>::fail("Vive configuration: " + json.error());
  auto config = parseViveConfigJson(std::string_view(reinterpret_cast<const char*>(json->bytes.data()), json->bytes.size()));
  if (!config) return config;
  ViveConfig read = std::move(config).take();
  read.trailing_bytes = json->trailing_bytes;
  return ParseResult<ViveConfig>::ok(std::move(read));
}

}  // namespace sosvr::hmd
