#pragma once
// One input report decoded as JSON in SI units (`sosvr hmd decode`): {"report_id", "timestamp_us", "samples":
// [{"accel": [x,y,z], "gyro": [x,y,z]}], …} plus each driver's own fields. A debugging tool and an easy check.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sosvr/hmd/drivers/vive_scales.hpp"

namespace sosvr::hmd {

/// Throws sosvr::Error with the parser's reason for a report the driver rejects, or for an unknown driver. Vive
/// reports are scaled and calibrated with `vive` (its JSON says where those came from, under "scales").
std::string decodeReportJson(std::string_view driver, std::span<const uint8_t> report, const ViveImuScales& vive = {});

/// Hex text ("0b 00 01…", "0x0b,0x00", "0b0001…") to bytes; throws sosvr::Error naming the offending character.
std::vector<uint8_t> parseHexBytes(std::string_view text);

}  // namespace sosvr::hmd
