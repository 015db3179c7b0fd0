#pragma once
// The pose source a renderer gets from `--hmd SPEC`:
//   replay:FILE        a capture file played through its driver, deterministically (second 0 = capture start)
//   device             the first connected supported device, live (second 0 = when it was opened)
//   device:PATH        a given HID path (e.g. /dev/hidraw3), live
// IMU drivers (rift, vive) give orientation with the neck model; the tracker driver gives full 6-DoF poses.
#include <memory>
#include <string>

#include "sosvr/core/study/pose_source.hpp"
#include "sosvr/hmd/fusion/imu_fusion.hpp"
#include "sosvr/hmd/fusion/pose_sources.hpp"
#include "sosvr/hmd/transport/device_session.hpp"

namespace sosvr::hmd {

struct HmdSourceOptions {
  std::string driver;       ///< empty: chosen from the device's VID/PID
  std::string record_path;  ///< live only: also record a capture here
  bool neck_model = true;
  bool salvage = false;     ///< replay: read a recording whose last record was cut short (CaptureTail::Salvage)
  ImuFusionSettings fusion;
  PredictionSettings prediction;
};

class HmdPoseSource : public PoseSource {
 public:
  /// Throws sosvr::Error for a malformed spec, an unreadable capture, an unknown device (no driver), or
  /// HidError(PermissionDenied) with the udev hint.
  static std::unique_ptr<HmdPoseSource> open(const std::string& spec, const HmdSourceOptions& options = {});
  ~HmdPoseSource() override;

  PoseEstimate estimate(double seconds) override;
  /// For a live source: seconds since it was opened (its time base).
  double elapsedSeconds() const;
  /// "rift replay of FILE (Oculus Rift DK2 2833:0021)" and the like.
  const std::string& description() const { return description_; }
  DriverStats driverStats() const;
  DeviceSessionStats sessionStats() const;
  /// The capture's length in seconds (replay), 0 for a live device.
  double durationSeconds() const { return durationSeconds_; }

  struct Parts;

 private:
  HmdPoseSource();
  std::unique_ptr<Parts> parts_;
  std::string description_;
  double durationSeconds_ = 0.0;
};

/// The driver for a device: the known-device table, else an error naming the VID/PID and the --driver option.
std::string driverFor(const HidDeviceInfo& device, const std::string& requested);

}  // namespace sosvr::hmd
