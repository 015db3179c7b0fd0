#pragma once
// What the device drivers share: a report of the driver's own kind, decoded and counted.
#include <memory>
#include <optional>
#include <span>
#include <type_traits>

#include "sosvr/hmd/drivers/driver.hpp"

namespace sosvr::hmd {

/// The report if it is this driver's kind and parses; otherwise counted as another kind or as malformed.
template <class Parse>
auto decodeOwnReport(std::span<const uint8_t> report, uint8_t id, Parse parse, DriverStats& stats)
    -> std::optional<std::decay_t<decltype(parse(report).value())>> {
  if (report.empty() || report[0] != id) {
    ++stats.other_reports;
    return std::nullopt;
  }
  const auto parsed = parse(report);
  if (!parsed) {
    ++stats.malformed;
    stats.last_error = parsed.error();
    return std::nullopt;
  }
  ++stats.reports;
  return parsed.value();
}

// One per device, each in its own file.
std::unique_ptr<Driver> makeRiftDriver();
std::unique_ptr<Driver> makeViveDriver();
std::unique_ptr<Driver> makeTrackerDriver();
std::unique_ptr<Driver> makeWatchmanDriver();

}  // namespace sosvr::hmd
