#include "sosvr/hmd/drivers/tracker_packet.hpp"

#include <cmath>
#include <string>

#include "byte_order.hpp"

namespace sosvr::hmd {

ParseResult<TrackerReport> parseTrackerReport(std::span<const uint8_t> b) {
  using R = ParseResult<TrackerReport>;
  if (b.empty()) return R::fail("empty report");
  if (b[0] != kTrackerReportId) return R::fail("report id " + std::to_string(b[0]) + " is not the tracker report 84");
  if (b.size() != kTrackerReportSize) return R::fail("tracker report is " + std::to_string(b.size()) + " bytes, expected 44");
  if (b[1] != kTrackerReportVersion) return R::fail("tracker report version " + std::to_string(b[1]) + " is not 1");
  TrackerReport r;
  r.flags = b[2];
  if (r.flags & ~(kTrackerPositionValid | kTrackerOrientationValid))
    return R::fail("tracker report flags " + std::to_string(r.flags) + " set unknown bits");
  if (b[3] != 0 || bytes::le16(b, 6) != 0) return R::fail("tracker report reserved bytes are not zero");
  r.sequence = bytes::le16(b, 4);
  r.timestamp_us = bytes::le64(b, 8);
  float v[7];
  for (size_t k = 0; k < 7; ++k) {
    v[k] = bytes::leFloat(b, 16 + 4 * k);
    if (!std::isfinite(v[k])) return R::fail("tracker report value " + std::to_string(k) + " is not finite");
  }
  if (r.flags & kTrackerPositionValid) {
    r.pose.position = glm::dvec3(v[0], v[1], v[2]);
    if (glm::length(r.pose.position) > 1000.0) return R::fail("tracker position is more than 1 km from the origin");
  }
  if (r.flags & kTrackerOrientationValid) {
    const glm::dquat q = quatFromXyzw(v[3], v[4], v[5], v[6]);
    const double norm = glm::length(q);
    if (std::abs(norm - 1.0) > 1e-2) return R::fail("tracker quaternion norm " + std::to_string(norm) + " is not 1");
    r.pose.orientation = q / norm;
  }
  return R::ok(r);
}

std::array<uint8_t, kTrackerReportSize> encodeTrackerReport(const TrackerReport& r) {
  std::array<uint8_t, kTrackerReportSize> out{};
  out[0] = kTrackerReportId;
  out[1] = kTrackerReportVersion;
  out[2] = r.flags;
  bytes::putLe16(&out[4], r.sequence);
  bytes::putLe64(&out[8], r.timestamp_us);
  const glm::dquat& q = r.pose.orientation;
  const double values[7] = {r.pose.position.x, r.pose.position.y, r.pose.position.z, q.x, q.y, q.z, q.w};
  for (size_t k = 0; k < 7; ++k) bytes::putLeFloat(&out[16 + 4 * k], static_cast<float>(values[k]));
  return out;
}

}  // namespace sosvr::hmd
