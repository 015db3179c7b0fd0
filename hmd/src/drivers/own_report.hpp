#pragma once
// What the device drivers share: a report of the driver's own kind, decoded and counted.
#include <algorithm>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <type_traits>

#include "sosvr/hmd/drivers/driver.hpp"

namespace sosvr::hmd {

/// The report if it is this driver's kind (one of `ids`) and parses; otherwise counted as another kind or as malformed.
template <class Parse>
auto decodeOwnReport(std::span<const uint8_t> report, std::initializer_list<uint8_t> ids, Parse parse, DriverStats& stats)
    -> std::optional<std::decay_t<decltype(parse(report).value())>> {
  if (report.empty() || std::find(ids.begin(), ids.end(), report[0]) == ids.end()) {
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

template <class Parse>
auto decodeOwnReport(std::span<const uint8_t> report, uint8_t id, Parse parse, DriverStats& stats) {
  return decodeOwnReport(report, {id}, parse, stats);
}

// One per device, each in its own file.
std::unique_ptr<Driver> makeRiftDriver();
std::unique_ptr<Driver> makeViveDriver();
std::unique_ptr<Driver> makeTrackerDriver();
std::unique_ptr<Driver> makeWatchmanDriver();

}  // namespace sosvr::hmd
