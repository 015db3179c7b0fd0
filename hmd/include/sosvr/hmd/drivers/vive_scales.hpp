#pragma once
// What turns a Vive's raw IMU counts into SI units, read from the device at open (live or from a capture's feature
// answers): the full-scale ranges (feature report 0x01) and the calibration in its configuration (0x10, 0x11 …). Each
// part the device does not answer keeps its default, and describe() says which came from where.
#include <array>
#include <optional>
#include <string>

#include "sosvr/hmd/drivers/samples.hpp"
#include "sosvr/hmd/drivers/vive_config.hpp"
#include "sosvr/hmd/drivers/vive_packet.hpp"
#include "sosvr/hmd/drivers/watchman_packet.hpp"
#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

struct ViveImuScales {
  enum class Source { Default, Device, Given };
  ViveImuRanges ranges = viveDefaultRanges();
  Source ranges_source = Source::Default;
  bool asked = false;                ///< read from a device (or a capture of one), not just defaults
  ViveImuCalibration calibration;    ///< identity unless the configuration holds one
  std::optional<ViveConfig> config;  ///< absent when the device did not answer the configuration read

  /// One line: the ranges and the calibration, and where each came from.
  std::string describe() const;
  /// A raw sample in SI units in the head frame (viveAccelToHead, viveGyroToHead), stamped `timestampNs`.
  ImuSample sample(int64_t timestampNs, const std::array<int16_t, 3>& accelRaw, const std::array<int16_t, 3>& gyroRaw) const {
    return {timestampNs, viveAccelToHead(accelRaw, ranges, calibration), viveGyroToHead(gyroRaw, ranges, calibration)};
  }
};

/// Reads both from an open device. A request the device refuses (HidError other than Disconnected) leaves its part at
/// the default (the ranges: `defaultRanges`); an answer that is malformed throws HidError(Io) naming the device and
/// the problem, as does a configuration longer than 16 KiB. Disconnected propagates.
ViveImuScales readViveImuScales(HidDevice& device, const ViveImuRanges& defaultRanges = viveDefaultRanges());

/// The ranges of a watchman device's IMU when its dongle does not answer feature report 0x01: ±2000 °/s and ±8 g
/// (modes 3 and 2, what the real controller's dongle answers; libsurvive's watchman scales).
ViveImuRanges watchmanDefaultRanges();

/// A watchman device's calibration as applied: its accelerometer bias is in thousandths of g, as libsurvive reads it
/// ("verified on WW, Tracker, both RF and wired"), not in m/s² as the headset's. Evidence: the real controller's
/// still mean is 9.764 m/s² so (−0.5%), 9.564 (−2.5%) with the bias read as m/s² (docs/hmd.md).
ViveImuCalibration watchmanCalibration(const ViveImuCalibration& configured);

/// The watchman protocol a device speaks, from its configuration's model: v2 for the Index controllers ("Knuckles"),
/// v1 otherwise (the Vive wand and trackers; under SteamVR 2.0 base stations they too switch to v2, which sosvr does
/// not detect).
WatchmanProtocol watchmanProtocolFor(const std::optional<ViveConfig>& config);

}  // namespace sosvr::hmd
