#include "sosvr/hmd/drivers/report_json.hpp"

#include <cctype>
#include <vector>

#include <nlohmann/json.hpp>

#include "sosvr/core/error.hpp"
#include "sosvr/hmd/drivers/driver.hpp"
#include "sosvr/hmd/drivers/rift_packet.hpp"
#include "sosvr/hmd/drivers/tracker_packet.hpp"
#include "sosvr/hmd/drivers/watchman_packet.hpp"

namespace sosvr::hmd {

namespace {

nlohmann::json vec(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

// By value: the ParseResult is a temporary of the caller's full expression.
template <class T>
T orThrow(const ParseResult<T>& parsed) {
  if (!parsed) throw Error(parsed.error());
  return parsed.value();
}

}  // namespace

std::string decodeReportJson(std::string_view driver, std::span<const uint8_t> report, const ViveImuScales& vive) {
  nlohmann::json out;
  if (driver == "rift") {
    const RiftSensorReport r = orThrow(parseRiftSensorReport(report));
    out = {{"report_id", kRiftSensorReportId}, {"timestamp_us", r.timestamp_us}, {"last_command_id", r.last_command_id},
           {"samples_since_last", r.samples_since_last}, {"total_sample_count", r.total_sample_count},
           {"temperature_c", r.temperature_c}, {"frame_count", r.frame_count}, {"frame_timestamp_us", r.frame_timestamp_us}};
    out["magnetometer_gauss"] = nlohmann::json::array(
        {r.magnetometer_raw[0] * 1e-4, r.magnetometer_raw[1] * 1e-4, r.magnetometer_raw[2] * 1e-4});
    out["samples"] = nlohmann::json::array();
    for (int i = 0; i < r.sample_count; ++i)
      out["samples"].push_back({{"accel", vec(r.samples[i].accel_m_s2)}, {"gyro", vec(r.samples[i].gyro_rad_s)},
                                {"timestamp_us", r.timestamp_us + 1000u * static_cast<unsigned>(i)}});
  } else if (driver == "vive") {
    const ViveImuReport r = orThrow(parseViveImuReport(report));
    out = {{"report_id", kViveImuReportId}, {"timestamp_us", r.samples[0].time_ticks / 48.0},
           {"ranges", {{"gyro_rad_s", vive.ranges.gyro_rad_s}, {"accel_m_s2", vive.ranges.accel_m_s2}}}, {"scales", vive.describe()}};
    out["samples"] = nlohmann::json::array();
    for (const auto& s : r.samples)
      out["samples"].push_back({{"accel", vec(viveAccelToHead(s.accel_raw, vive.ranges, vive.calibration))},
                                {"gyro", vec(viveGyroToHead(s.gyro_raw, vive.ranges, vive.calibration))},
                                {"time_ticks", s.time_ticks},
                                {"timestamp_us", s.time_ticks / 48.0},
                                {"sequence", s.sequence}});
  } else if (driver == "tracker") {
    const TrackerReport r = orThrow(parseTrackerReport(report));
    const glm::dquat& q = r.pose.orientation;
    out = {{"report_id", kTrackerReportId}, {"timestamp_us", r.timestamp_us}, {"sequence", r.sequence},
           {"position_valid", (r.flags & kTrackerPositionValid) != 0}, {"orientation_valid", (r.flags & kTrackerOrientationValid) != 0},
           {"position", vec(r.pose.position)}, {"orientation", nlohmann::json::array({q.x, q.y, q.z, q.w})},
           {"samples", nlohmann::json::array()}};
  } else if (driver == "watchman") {
    const WatchmanReport r = orThrow(parseWatchmanReport(report, watchmanProtocolFor(vive.config)));
    out = {{"report_id", r.report_id}, {"ranges", {{"gyro_rad_s", vive.ranges.gyro_rad_s}, {"accel_m_s2", vive.ranges.accel_m_s2}}},
           {"scales", vive.describe()}, {"packets", nlohmann::json::array()}, {"samples", nlohmann::json::array()}};
    for (const WatchmanPacket& p : r.packets) {
      nlohmann::json packet = {{"imu", p.imu.has_value()}, {"input", p.input}, {"light", p.light}, {"undecoded", p.undecoded}};
      if (p.battery) packet["battery_percent"] = *p.battery & 0x7f, packet["charging"] = (*p.battery & 0x80) != 0;
      out["packets"].push_back(packet);
      if (!p.imu) continue;
      out["samples"].push_back({{"accel", vec(viveAccelToHead(p.imu->accel_raw, vive.ranges, vive.calibration))},
                                {"gyro", vec(viveGyroToHead(p.imu->gyro_raw, vive.ranges, vive.calibration))},
                                {"time_ticks", p.imu->time_ticks},
                                {"timestamp_us", p.imu->time_ticks / 48.0}});
    }
    if (!out["samples"].empty()) out["timestamp_us"] = out["samples"][0]["timestamp_us"];
  } else {
    throw Error("unknown driver '" + std::string(driver) + "' (choose " + driverChoices() + ")");
  }
  return out.dump();
}

std::vector<uint8_t> parseHexBytes(std::string_view text) {
  std::vector<uint8_t> out;
  int pending = -1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '0' && i + 1 < text.size() && (text[i + 1] == 'x' || text[i + 1] == 'X') && pending < 0) {
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ':') {
      if (pending >= 0) throw Error("hex bytes: odd number of digits before position " + std::to_string(i));
      continue;
    }
    if (!std::isxdigit(static_cast<unsigned char>(c)))
      throw Error(std::string("hex bytes: '") + c + "' at position " + std::to_string(i) + " is not a hex digit");
    const int digit = std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : std::tolower(static_cast<unsigned char>(c)) - 'a' + 10;
    if (pending < 0) pending = digit;
    else {
      out.push_back(static_cast<uint8_t>(pending * 16 + digit));
      pending = -1;
    }
  }
  if (pending >= 0) throw Error("hex bytes: odd number of digits");
  if (out.empty()) throw Error("hex bytes: no bytes given");
  return out;
}

}  // namespace sosvr::hmd
