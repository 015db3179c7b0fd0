#pragma once
// What turns a Vive's raw IMU counts into SI units, read from the device at open (live or from a capture's feature
// answers): the full-scale ranges (feature report 0x01) and the calibration in its configuration (0x10, 0x11 …). Each
// part the device does not answer keeps its default, and describe() says which came from where.
#include <optional>
#include <string>

#include "sosvr/hmd/drivers/vive_config.hpp"
#include "sosvr/hmd/drivers/vive_packet.hpp"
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
};

/// Reads both from an open device. A request the device refuses (HidError other than Disconnected) leaves its part at
/// the default; an answer that is malformed throws HidError(Io) naming the device and the problem, as does a
/// configuration longer than 16 KiB. Disconnected propagates.
ViveImuScales readViveImuScales(HidDevice& device);

}  // namespace sosvr::hmd
