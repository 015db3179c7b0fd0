// The drivers by name and the devices each serves.
#include "sosvr/hmd/drivers/rift_packet.hpp"
#include "sosvr/hmd/drivers/tracker_packet.hpp"
#include "sosvr/hmd/drivers/vive_packet.hpp"
#include "sosvr/hmd/drivers/watchman_packet.hpp"

#include "drivers/own_report.hpp"

namespace sosvr::hmd {

namespace {

constexpr KnownDevice kKnownDevices[] = {
    {0x2833, 0x0021, "Oculus Rift DK2", "rift"},
    {0x2833, 0x0031, "Oculus Rift CV1", "rift"},
    {0x28de, 0x2000, "HTC Vive headset IMU", "vive"},
    {0x28de, 0x2101, "Vive-family watchman dongle (a Vive controller or tracker over its radio)", "watchman"},
    {0x28de, 0x2102, "Valve Index controller (watchman radio)", "watchman"},
    {0x1209, 0x0001, "generic sosvr 6-DoF tracker (pid.codes test id)", "tracker"},
};

}  // namespace

std::vector<std::string> driverNames() { return {"rift", "vive", "tracker", "watchman"}; }

std::string driverChoices() { return "rift, vive, tracker or watchman"; }

std::unique_ptr<Driver> makeDriver(std::string_view name) {
  if (name == "rift") return makeRiftDriver();
  if (name == "vive") return makeViveDriver();
  if (name == "tracker") return makeTrackerDriver();
  if (name == "watchman") return makeWatchmanDriver();
  throw Error("unknown driver '" + std::string(name) + "' (choose " + driverChoices() + ")");
}

bool driverAcceptsReport(std::string_view driver, std::span<const uint8_t> report) {
  if (driver == "rift") return static_cast<bool>(parseRiftSensorReport(report));
  if (driver == "vive") return static_cast<bool>(parseViveImuReport(report));
  if (driver == "tracker") return static_cast<bool>(parseTrackerReport(report));
  if (driver == "watchman") return static_cast<bool>(parseWatchmanReport(report, WatchmanProtocol::V1));
  throw Error("unknown driver '" + std::string(driver) + "' (choose " + driverChoices() + ")");
}

std::span<const KnownDevice> knownDevices() { return kKnownDevices; }

const KnownDevice* findKnownDevice(uint16_t vendorId, uint16_t productId) {
  for (const KnownDevice& d : kKnownDevices)
    if (d.vendor_id == vendorId && d.product_id == productId) return &d;
  return nullptr;
}

}  // namespace sosvr::hmd