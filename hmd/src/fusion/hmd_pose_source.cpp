#include "sosvr/hmd/fusion/hmd_pose_source.hpp"

#include "sosvr/hmd/transport/capture_file.hpp"
#include "sosvr/hmd/transport/hidapi_transport.hpp"
#include "sosvr/hmd/transport/recording_transport.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"

namespace sosvr::hmd {

struct HmdPoseSource::Parts {
  std::unique_ptr<HidTransport> transport;   // hidapi or replay
  std::unique_ptr<HidTransport> recorder;    // wraps `transport` when recording
  std::unique_ptr<ImuPoseSource> imu;
  std::unique_ptr<TrackerPoseSource> tracker;
  std::unique_ptr<DeviceSession> session;    // replay: stepped by the feeder
  std::unique_ptr<DeviceThread> thread;      // live
  int64_t originNs = 0;
  PoseSource& source() { return imu ? static_cast<PoseSource&>(*imu) : static_cast<PoseSource&>(*tracker); }
  SampleSink& sink() { return imu ? static_cast<SampleSink&>(*imu) : static_cast<SampleSink&>(*tracker); }
};

std::string driverFor(const HidDeviceInfo& device, const std::string& requested) {
  if (!requested.empty()) {
    makeDriver(requested);  // validates the name
    return requested;
  }
  if (const KnownDevice* known = findKnownDevice(device.vendor_id, device.product_id)) return known->driver;
  throw Error("no driver knows device " + vidPidText(device.vendor_id, device.product_id) +
              " (give --driver " + driverChoices() + ")");
}

HmdPoseSource::HmdPoseSource() : parts_(std::make_unique<Parts>()) {}

HmdPoseSource::~HmdPoseSource() {
  if (parts_ && parts_->thread) parts_->thread->stop();  // before the sink it feeds goes away
}

std::unique_ptr<HmdPoseSource> HmdPoseSource::open(const std::string& spec, const HmdSourceOptions& options) {
  std::unique_ptr<HmdPoseSource> self(new HmdPoseSource());
  Parts& p = *self->parts_;
  const bool replay = spec.starts_with("replay:");
  const bool live = spec == "device" || spec.starts_with("device:");
  if (!replay && !live) throw Error("--hmd '" + spec + "': expected replay:FILE, device or device:PATH");

  HidDeviceInfo device;
  DeviceMatch match;
  if (replay) {
    const std::string path = spec.substr(7);
    Capture capture = readCaptureFile(path, options.salvage ? CaptureTail::Salvage : CaptureTail::Strict);
    if (!capture.records.empty()) self->durationSeconds_ = capture.records.back().time_ns * 1e-9;
    device = capture.device;
    p.transport = std::make_unique<ReplayTransport>(std::move(capture));
    match.path = device.path;
    self->description_ = " replay of " + path;
  } else {
    p.transport = std::make_unique<HidapiTransport>();
    if (spec == "device") {
      for (const HidDeviceInfo& d : p.transport->enumerate())
        if (!options.driver.empty() || findKnownDevice(d.vendor_id, d.product_id)) {
          device = d;
          break;
        }
      if (device.path.empty()) throw Error("--hmd device: no supported headset or tracker is connected (see sosvr hmd list)");
    } else {
      match.path = spec.substr(7);
      for (const HidDeviceInfo& d : p.transport->enumerate())
        if (d.path == match.path) device = d;
      if (device.path.empty()) throw Error("--hmd " + spec + ": no HID device at " + match.path);
    }
    match.path = device.path;
    self->description_ = " at " + device.path;
  }
  const std::string driver = driverFor(device, options.driver);
  const KnownDevice* known = findKnownDevice(device.vendor_id, device.product_id);
  self->description_ = driver + self->description_ + " (" + (known ? std::string(known->model) + " " : std::string()) +
                       vidPidText(device.vendor_id, device.product_id) + ")";

  p.originNs = replay ? 0 : steadyNowNs();
  if (driver == "tracker") p.tracker = std::make_unique<TrackerPoseSource>(p.originNs, options.prediction);
  else
    p.imu = std::make_unique<ImuPoseSource>(p.originNs, options.fusion, options.prediction,
                                           options.neck_model ? std::optional<NeckModel>(NeckModel{}) : std::nullopt);
  HidTransport* transport = p.transport.get();
  if (live && !options.record_path.empty()) {
    p.recorder = std::make_unique<RecordingTransport>(*p.transport, options.record_path);
    transport = p.recorder.get();
  }
  auto session = std::make_unique<DeviceSession>(*transport, match, makeDriver(driver), p.sink());
  if (replay) {
    p.session = std::move(session);
    DeviceSession* stepper = p.session.get();
    auto feeder = [stepper](int64_t) { return stepReplay(*stepper); };
    if (p.imu) p.imu->setFeeder(feeder);
    else p.tracker->setFeeder(feeder);
    // Open now so that a capture whose device cannot be configured (say, no range report) fails here, clearly.
    if (stepper->step(0) == DeviceSession::Step::Absent && stepper->stats().opens == 0)
      throw Error(spec + ": " + (stepper->stats().last_error.empty() ? "the capture's device never appears" : stepper->stats().last_error));
  } else {
    // Fail early and clearly on a permission problem, then hand the session to its thread.
    session->step(0);
    p.thread = std::make_unique<DeviceThread>(std::move(session));
  }
  return self;
}

PoseEstimate HmdPoseSource::estimate(double seconds) { return parts_->source().estimate(seconds); }

double HmdPoseSource::elapsedSeconds() const { return (steadyNowNs() - parts_->originNs) * 1e-9; }

DriverStats HmdPoseSource::driverStats() const {
  return parts_->thread ? parts_->thread->driverStats() : parts_->session->driver().stats();
}

DeviceSessionStats HmdPoseSource::sessionStats() const {
  return parts_->thread ? parts_->thread->stats() : parts_->session->stats();
}

}  // namespace sosvr::hmd
