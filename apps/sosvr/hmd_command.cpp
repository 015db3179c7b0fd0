// `sosvr hmd list | record | import-usbmon | replay | pose | decode`: HID headsets and trackers — what is connected,
// capturing a session (or importing a usbmon capture of one), replaying it through its driver and the fusion, the
// pose stream as a trajectory, one report decoded.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "command.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/interruption.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/hmd/drivers/report_json.hpp"
#include "sosvr/hmd/drivers/vive_scales.hpp"
#include "sosvr/hmd/fusion/hmd_pose_source.hpp"
#include "sosvr/hmd/fusion/sample_statistics.hpp"
#include "sosvr/hmd/transport/capture_file.hpp"
#include "sosvr/hmd/transport/device_session.hpp"
#include "sosvr/hmd/transport/hidapi_transport.hpp"
#include "sosvr/hmd/transport/inflate.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"
#include "sosvr/hmd/transport/usbmon_import.hpp"

namespace sosvr::app {

namespace {

using namespace sosvr::hmd;

struct HmdOptions {
  bool all = false;
  bool json = false;
  std::string out;
  std::string device = "device";
  std::string driver;
  double seconds = 10.0;
  std::string capture;
  std::string jsonPath;
  std::string hmd;
  double rate = 90.0;
  std::string hex;
  std::string viveRanges;
  std::string scalesCapture;
  int usbDevice = -1;
  std::string vidPid;
  bool noNeck = false;
  bool salvage = false;
};

// Ctrl-C ends a recording or a pose stream early and keeps what was captured (main installed the handler).
bool interrupted() { return interruptSignal() != 0; }

int list(const HmdOptions& o) {
  HidapiTransport transport;
  nlohmann::json devices = nlohmann::json::array();
  int shown = 0;
  for (const HidDeviceInfo& d : transport.enumerate()) {
    const KnownDevice* known = findKnownDevice(d.vendor_id, d.product_id);
    if (!known && !o.all) continue;
    ++shown;
    if (o.json) {
      devices.push_back({{"path", d.path}, {"vendor_id", d.vendor_id}, {"product_id", d.product_id}, {"product", d.product},
                         {"manufacturer", d.manufacturer}, {"serial", d.serial}, {"interface", d.interface_number},
                         {"usage_page", d.usage_page}, {"usage", d.usage}, {"driver", known ? known->driver : ""}});
      continue;
    }
    std::printf("%-16s %s  %-28s %s%s%s\n", d.path.c_str(), vidPidText(d.vendor_id, d.product_id).c_str(),
                known ? known->model : (d.product.empty() ? "(unnamed)" : d.product.c_str()),
                known ? "driver " : "not supported", known ? known->driver : "",
                d.serial.empty() ? "" : ("  serial " + d.serial).c_str());
  }
  if (o.json) std::printf("%s\n", devices.dump(2).c_str());
  else if (shown == 0)
    std::printf("no %sHID devices found through %s%s\n", o.all ? "" : "supported ", HidapiTransport::backendName(),
                o.all ? "" : " (--all lists every HID device)");
  return 0;
}

void printStats(const HmdPoseSource& source) {
  const DriverStats d = source.driverStats();
  const DeviceSessionStats s = source.sessionStats();
  std::printf("  %llu reports, %llu samples, %llu dropped, %llu malformed; %llu opens, %llu disconnects%s\n",
              static_cast<unsigned long long>(d.reports), static_cast<unsigned long long>(d.samples),
              static_cast<unsigned long long>(d.dropped_samples), static_cast<unsigned long long>(d.malformed),
              static_cast<unsigned long long>(s.opens), static_cast<unsigned long long>(s.disconnects), s.connected ? "" : " (not connected)");
}

int record(const HmdOptions& o) {
  if (o.out.empty()) throw Error("--out FILE is required");
  requireWritableOutput(o.out);
  HmdSourceOptions options;
  options.driver = o.driver;
  options.record_path = o.out;
  auto source = HmdPoseSource::open(o.device, options);
  std::printf("recording %s to %s for %.1f s (Ctrl-C stops early)\n", source->description().c_str(), o.out.c_str(), o.seconds);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
  while (!interrupted() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  printStats(*source);
  source.reset();  // stops the device thread; every record is already flushed
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

glm::dvec3 yawPitchRollDegrees(const glm::dquat& q) {
  const glm::dvec3 forward = q * glm::dvec3(0, 0, -1), up = q * glm::dvec3(0, 1, 0);
  const double yaw = std::atan2(-forward.x, -forward.z), pitch = std::asin(std::clamp(forward.y, -1.0, 1.0));
  const glm::dvec3 flatRight = glm::dvec3(std::cos(yaw), 0.0, -std::sin(yaw));
  const double roll = -std::asin(std::clamp(glm::dot(up, flatRight), -1.0, 1.0));
  return glm::dvec3(yaw, pitch, roll) * (180.0 / M_PI);
}

int replay(const HmdOptions& o) {
  Capture capture = readCaptureFile(o.capture, o.salvage ? CaptureTail::Salvage : CaptureTail::Strict);
  const size_t droppedTail = capture.dropped_tail_bytes;
  const HidDeviceInfo device = capture.device;
  const double duration = capture.records.empty() ? 0.0 : capture.records.back().time_ns * 1e-9;
  const std::string driverName = driverFor(device, o.driver);
  ReplayTransport transport(std::move(capture));
  ImuPoseSource imu(0);
  TrackerPoseSource tracker(0);
  ImuSampleStatistics imuStats(imu);
  SampleSink& sink = driverName == "tracker" ? static_cast<SampleSink&>(tracker) : static_cast<SampleSink&>(imuStats);
  DeviceSession session(transport, {device.path}, makeDriver(driverName), sink);
  while (stepReplay(session)) {
    if (session.stats().opens == 0 && !session.stats().last_error.empty()) throw Error(o.capture + ": " + session.stats().last_error);
  }
  if (session.stats().opens == 0) throw Error(o.capture + ": the recorded device never appears");
  const DriverStats& d = session.driver().stats();
  const DeviceSessionStats& s = session.stats();
  const PoseEstimate last = driverName == "tracker" ? tracker.estimate(duration) : imu.estimate(duration);
  const glm::dvec3 ypr = yawPitchRollDegrees(last.pose.orientation);
  std::printf("%s: %s driver, %s %s, %.2f s\n", o.capture.c_str(), driverName.c_str(), vidPidText(device.vendor_id, device.product_id).c_str(),
              device.product.c_str(), duration);
  std::printf("  %llu reports (%.0f Hz), %llu samples, %llu dropped, %llu malformed, %llu other; %llu opens, %llu disconnects\n",
              static_cast<unsigned long long>(d.reports), duration > 0 ? d.reports / duration : 0.0,
              static_cast<unsigned long long>(d.samples), static_cast<unsigned long long>(d.dropped_samples),
              static_cast<unsigned long long>(d.malformed), static_cast<unsigned long long>(d.other_reports),
              static_cast<unsigned long long>(s.opens), static_cast<unsigned long long>(s.disconnects));
  if (!d.calibration.empty()) std::printf("  %s\n", d.calibration.c_str());
  if (!d.last_error.empty()) std::printf("  last malformed report: %s\n", d.last_error.c_str());
  if (droppedTail > 0) std::printf("  salvaged: dropped the last %zu bytes: a cut record\n", droppedTail);
  std::printf("  final orientation: yaw %.2f°, pitch %.2f°, roll %.2f°", ypr.x, ypr.y, ypr.z);
  nlohmann::json doc = {{"capture", o.capture}, {"driver", driverName}, {"duration_s", duration}, {"reports", d.reports},
                        {"samples", d.samples}, {"dropped_samples", d.dropped_samples}, {"malformed", d.malformed},
                        {"opens", s.opens}, {"disconnects", s.disconnects}, {"final_yaw_pitch_roll_deg", {ypr.x, ypr.y, ypr.z}}};
  if (!d.calibration.empty()) doc["calibration"] = d.calibration;
  if (driverName != "tracker") {
    const ImuFusion fusion = imu.fusion();
    const glm::dvec3 b = fusion.gyroBias(), a = imuStats.meanAccel(), g = imuStats.meanGyro();
    std::printf(", gyro bias learnt at rest (%.4f, %.4f, %.4f) rad/s", b.x, b.y, b.z);
    std::printf("\n  %.1f samples/s; mean accel (%.4f, %.4f, %.4f) m/s² (|a| %.4f), mean gyro (%.4f, %.4f, %.4f) rad/s", imuStats.rateHz(),
                a.x, a.y, a.z, glm::length(a), g.x, g.y, g.z);
    doc["gyro_bias_rad_s"] = {b.x, b.y, b.z};
    doc["sample_rate_hz"] = imuStats.rateHz();
    doc["mean_accel_m_s2"] = {a.x, a.y, a.z};
    doc["mean_gyro_rad_s"] = {g.x, g.y, g.z};
  }
  std::printf("\n");
  if (!o.jsonPath.empty()) writeJsonFile(o.jsonPath, doc);
  return 0;
}

int pose(const HmdOptions& o) {
  HmdSourceOptions options;
  options.driver = o.driver;
  options.neck_model = !o.noNeck;
  options.salvage = o.salvage;
  auto source = HmdPoseSource::open(o.hmd, options);
  const bool replay = o.hmd.starts_with("replay:");
  const double seconds = replay ? source->durationSeconds() : o.seconds;
  const int frames = static_cast<int>(std::floor(seconds * o.rate)) + 1;
  std::vector<TrajectorySample> samples;
  int stale = 0;
  for (int k = 0; k < frames && !interrupted(); ++k) {
    const double t = k / o.rate;
    if (!replay) {  // live: wait for the frame's time, then ask for the pose now
      const double wait = t - source->elapsedSeconds();
      if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    }
    const PoseEstimate e = source->estimate(t);
    stale += e.stale;
    samples.push_back({"", t, e.pose});
  }
  const std::string csv = formatTrajectoryCsv(samples, false);
  if (o.out.empty()) std::fputs(csv.c_str(), stdout);
  else writeTextFile(o.out, csv);
  std::fprintf(o.out.empty() ? stderr : stdout, "%s: %zu poses at %.0f Hz, %d stale%s%s\n", source->description().c_str(),
               samples.size(), o.rate, stale, o.out.empty() ? "" : ", wrote ", o.out.c_str());
  return 0;
}

// The Vive scales decode uses: a capture's feature answers (what the device said), else --vive-ranges, else the
// default ranges (uncalibrated).
ViveImuScales decodeScales(const HmdOptions& o) {
  const ViveImuRanges defaults = o.driver == "watchman" ? watchmanDefaultRanges() : viveDefaultRanges();
  ViveImuScales scales;
  scales.ranges = defaults;
  if (!o.scalesCapture.empty()) {
    ReplayTransport transport(readCaptureFile(o.scalesCapture));
    const auto device = transport.open(transport.recordedDevice().path);
    try {
      scales = readViveImuScales(*device, defaults);
      if (o.driver == "watchman") scales.calibration = watchmanCalibration(scales.calibration);
    } catch (const HidError& e) {
      throw Error(o.scalesCapture + ": " + e.what());
    }
  }
  if (!o.viveRanges.empty()) {
    int gyro = 0, accel = 0;
    char tail = 0;
    if (std::sscanf(o.viveRanges.c_str(), "%d,%d%c", &gyro, &accel, &tail) != 2) throw Error("--vive-ranges: expected G,A");
    const auto parsed = parseViveRangeModes(std::vector<uint8_t>{kViveRangeModesReportId, static_cast<uint8_t>(gyro), static_cast<uint8_t>(accel)});
    if (!parsed || gyro < 0 || accel < 0) throw Error("--vive-ranges: " + (parsed ? std::string("modes are 0 ... 4") : parsed.error()));
    scales.ranges = parsed.value();
    scales.ranges_source = ViveImuScales::Source::Given;
  }
  return scales;
}

int decode(const HmdOptions& o) {
  const std::vector<uint8_t> bytes = parseHexBytes(o.hex);
  std::printf("%s\n", decodeReportJson(o.driver, bytes, decodeScales(o)).c_str());
  return 0;
}

std::pair<uint16_t, uint16_t> parseVidPid(const std::string& text) {
  unsigned vid = 0, pid = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%x:%x%c", &vid, &pid, &tail) != 2 || vid > 0xFFFF || pid > 0xFFFF)
    throw Error("--vid-pid '" + text + "': expected VID:PID in hex, e.g. 28de:2000");
  return {static_cast<uint16_t>(vid), static_cast<uint16_t>(pid)};
}

int importUsbmonCommand(const HmdOptions& o) {
  if (o.out.empty()) throw Error("--out FILE is required");
  requireWritableOutput(o.out);
  const std::vector<std::byte> file = readFileBytes(o.capture);
  std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(file.data()), file.size());
  std::vector<uint8_t> inflated;
  if (isGzip(bytes)) {
    auto unpacked = inflateBytes(bytes, size_t{1} << 31);
    if (!unpacked) throw Error(o.capture + ": " + unpacked.error());
    inflated = unpacked.value();
    bytes = inflated;
  }
  const UsbmonCapture capture = parseUsbmonCapture(bytes, o.capture);
  UsbmonSelection selection;
  if (o.usbDevice >= 0) selection.device = o.usbDevice;
  if (!o.vidPid.empty()) selection.vid_pid = parseVidPid(o.vidPid);
  selection.driver = o.driver;
  const UsbmonImport imported = importUsbmon(capture, selection, o.capture);
  writeFileAtomically(o.out, [&](const std::filesystem::path& staging) {
    CaptureWriter writer(staging.string(), imported.capture.device);
    for (const CaptureRecord& r : imported.capture.records) writer.append(r.type, r.time_ns, r.payload);
  });
  const auto& records = imported.capture.records;
  const HidDeviceInfo& device = imported.capture.device;
  const double span = capture.events.size() < 2 ? 0.0 : (capture.events.back().time_ns - capture.events.front().time_ns) * 1e-9;
  std::printf("%s: %s, link type %d, %zu records over %.2f s, %zu devices\n", o.capture.c_str(), capture.format.c_str(),
              capture.link_type, capture.events.size(), span, imported.devices.size());
  std::printf("  device %s%s%s: %s\n", imported.chosen.label().c_str(), device.product.empty() ? "" : ", ", device.product.c_str(),
              imported.reason.c_str());
  size_t inputs = 0;
  for (const auto& [endpoint, count] : imported.input_by_endpoint) inputs += count;
  size_t answers = 0;
  for (const auto& [id, count] : imported.feature_answers) answers += count;
  std::printf("  %zu input reports (endpoint %s), %zu feature answers (id %s), %zu feature reports sent\n", inputs,
              byteCountsText(imported.input_by_endpoint).c_str(), answers, byteCountsText(imported.feature_answers).c_str(),
              imported.feature_sent);
  std::printf("  skipped: %zu events of other devices, %zu refused and %zu unanswered feature requests, %zu cancelled reads, %zu other transfers\n",
              imported.other_devices, imported.failed_requests, imported.unanswered_requests, imported.cancelled_reads,
              imported.other_transfers);
  std::printf("wrote %s: %zu records, %s %s, %.2f s\n", o.out.c_str(), records.size(), device.path.c_str(),
              vidPidText(device.vendor_id, device.product_id).c_str(), records.empty() ? 0.0 : records.back().time_ns * 1e-9);
  return 0;
}

}  // namespace

Command addHmdCommand(CLI::App& parent) {
  auto o = std::make_shared<HmdOptions>();
  CLI::App* sub = parent.add_subcommand("hmd", "HID headsets and trackers: list, record, import-usbmon, replay, pose, decode");
  sub->require_subcommand(1);
  const auto drivers = CLI::IsMember(driverNames());

  CLI::App* listCmd = sub->add_subcommand("list", "List connected headsets and trackers (hidapi)");
  listCmd->add_flag("--all", o->all, "Every HID device, supported or not");
  listCmd->add_flag("--json", o->json, "Print JSON");

  CLI::App* recordCmd = sub->add_subcommand("record", "Capture a live device's reports (and what was sent to it) to a file");
  recordCmd->add_option("--out", o->out, "Capture file to write (flushed per report)")->required();
  recordCmd->add_option("--device", o->device, "device (the first supported one) or device:PATH")->capture_default_str();
  recordCmd->add_option("--driver", o->driver, "Driver, when the VID/PID is not a known one")->check(drivers);
  recordCmd->add_option("--seconds", o->seconds, "How long")->capture_default_str()->check(CLI::Range(0.1, 86400.0));

  CLI::App* importCmd = sub->add_subcommand("import-usbmon", "Turn a Linux usbmon capture (pcap or pcapng, .gz too) of a device into a capture file");
  importCmd->add_option("pcap", o->capture, "usbmon capture (tcpdump -i usbmonN -w FILE, or Wireshark)")->required()->check(CLI::ExistingFile);
  importCmd->add_option("--out", o->out, "Capture file to write (.soshid)")->required();
  importCmd->add_option("--device", o->usbDevice, "usbmon device number (tcpdump and Wireshark show it as bus.device.endpoint)")->check(CLI::Range(0, 127));
  importCmd->add_option("--vid-pid", o->vidPid, "VID:PID in hex (needs the device descriptor in the capture)");
  importCmd->add_option("--driver", o->driver, "Take the device whose reports this driver decodes (and name its VID/PID)")->check(drivers);

  CLI::App* replayCmd = sub->add_subcommand("replay", "Run a capture through its driver and the fusion; print what it held");
  replayCmd->add_option("capture", o->capture, "Capture file")->required()->check(CLI::ExistingFile);
  replayCmd->add_option("--driver", o->driver, "Driver, when the VID/PID is not a known one")->check(drivers);
  replayCmd->add_option("--json", o->jsonPath, "Also write the summary as JSON");
  replayCmd->add_flag("--salvage", o->salvage, "Read a recording cut short by a crash or kill: keep its complete records");

  CLI::App* poseCmd = sub->add_subcommand("pose", "The head pose stream as a trajectory CSV (t,px,py,pz,qx,qy,qz,qw)");
  poseCmd->add_option("--hmd", o->hmd, "replay:FILE, device or device:PATH")->required();
  poseCmd->add_option("--driver", o->driver, "Driver, when the VID/PID is not a known one")->check(drivers);
  poseCmd->add_option("--rate", o->rate, "Poses per second")->capture_default_str()->check(CLI::Range(1.0, 2000.0));
  poseCmd->add_option("--seconds", o->seconds, "Live devices: how long (a replay runs to its end)")->capture_default_str()->check(CLI::Range(0.1, 86400.0));
  poseCmd->add_option("--out", o->out, "CSV file (default: standard output)");
  poseCmd->add_flag("--no-neck-model", o->noNeck, "IMU sources: rotation only, no eye translation from the neck model");
  poseCmd->add_flag("--salvage", o->salvage, "replay: read a recording cut short, keeping its complete records");

  CLI::App* decodeCmd = sub->add_subcommand("decode", "Decode one input report given as hex into JSON in SI units");
  decodeCmd->add_option("--driver", o->driver, "rift, vive, tracker or watchman")->required()->check(drivers);
  decodeCmd->add_option("report", o->hex, "The report's bytes in hex, report id first (spaces, commas and 0x allowed)")->required();
  decodeCmd->add_option("--capture", o->scalesCapture, "Vive and watchman: take the ranges and the calibration from what the device answered in this capture (.soshid)")->check(CLI::ExistingFile);
  decodeCmd->add_option("--vive-ranges", o->viveRanges, "Vive gyro,accel range modes 0-4 (default 1,1: ±500 °/s, ±4 g, which a real headset at rest shows: 8192 counts per g)");

  return {sub, [o, listCmd, recordCmd, importCmd, replayCmd, poseCmd] {  // decode is what remains (require_subcommand)
            if (listCmd->parsed()) return list(*o);
            if (recordCmd->parsed()) return record(*o);
            if (importCmd->parsed()) return importUsbmonCommand(*o);
            if (replayCmd->parsed()) return replay(*o);
            if (poseCmd->parsed()) return pose(*o);
            return decode(*o);
          }};
}

}  // namespace sosvr::app
