// usbmon capture import on real traffic (tests/data/hid/vive_cal.pcap.gz, a Vive headset at rest for 22 s: see its
// README), the Vive driver's scales from the device's own configuration, and the pcap/pcapng parser's formats and
// failures. Expected counts are the capture's own, counted by hand from its bytes (tests/data/hid/README.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "hmd/hmd_test_util.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/hmd/drivers/vive_config.hpp"
#include "sosvr/hmd/drivers/vive_scales.hpp"
#include "sosvr/hmd/drivers/watchman_packet.hpp"
#include "sosvr/hmd/fusion/imu_fusion.hpp"
#include "sosvr/hmd/fusion/sample_statistics.hpp"
#include "sosvr/hmd/transport/device_session.hpp"
#include "sosvr/hmd/transport/inflate.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"
#include "sosvr/hmd/transport/usbmon_import.hpp"

namespace sosvr::hmd {
namespace {

constexpr size_t kImuReports = 20569;         // 0x20, 52 bytes, device 62 endpoint 0x81
constexpr size_t kLighthouseReports = 16311;  // 0x25, endpoint 0x82

const std::vector<uint8_t>& realPcap() {
  static const std::vector<uint8_t> bytes = [] {
    std::ifstream in(std::string(SOSVR_SOURCE_DIR) + "/tests/data/hid/vive_cal.pcap.gz", std::ios::binary);
    const std::vector<uint8_t> gz{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const auto pcap = inflateBytes(gz, size_t{64} << 20);
    if (!pcap) throw Error("vive_cal.pcap.gz: " + pcap.error());
    return pcap.value();
  }();
  return bytes;
}

const UsbmonCapture& realCapture() {
  static const UsbmonCapture capture = parseUsbmonCapture(realPcap(), "vive_cal.pcap");
  return capture;
}

// The real capture's first records, rewritten in the other formats a usbmon capture comes in.
struct PcapRecord {
  uint32_t seconds, micros;
  std::vector<uint8_t> packet;  // usbmon header (64 bytes, little-endian) + data
};

std::vector<PcapRecord> firstRecords(size_t count) {
  const std::vector<uint8_t>& b = realPcap();
  std::vector<PcapRecord> out;
  auto le32 = [&](size_t at) {
    return static_cast<uint32_t>(b[at] | b[at + 1] << 8 | b[at + 2] << 16 | static_cast<uint32_t>(b[at + 3]) << 24);
  };
  for (size_t at = 24; out.size() < count && at < b.size();) {
    const uint32_t n = le32(at + 8);
    out.push_back({le32(at), le32(at + 4), {b.begin() + static_cast<long>(at + 16), b.begin() + static_cast<long>(at + 16 + n)}});
    at += 16 + n;
  }
  return out;
}

UsbmonSelection selection(std::optional<int> device, std::optional<std::pair<uint16_t, uint16_t>> vidPid, std::string driver) {
  UsbmonSelection s;
  s.device = device;
  s.vid_pid = vidPid;
  s.driver = std::move(driver);
  return s;
}

UsbmonImport importVive() { return importUsbmon(realCapture(), selection({}, {}, "vive"), "vive_cal.pcap"); }

std::string importError(const UsbmonSelection& selection) {
  try {
    importUsbmon(realCapture(), selection, "vive_cal.pcap");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string usbmonParseError(const std::vector<uint8_t>& bytes) {
  try {
    parseUsbmonCapture(bytes, "cap.pcap");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The raw IMU samples of the imported 0x20 reports, decoded here from the wire format (three 17-byte samples: i16
// accel[3], i16 gyro[3], u32 ticks, u8 sequence), each distinct one once, in sequence order.
struct RawSample {
  uint8_t sequence;
  uint32_t ticks;
  glm::dvec3 accel, gyro;  // counts, IMU axes
};
std::vector<RawSample> distinctSamples(const Capture& capture) {
  std::vector<RawSample> out;
  std::set<std::pair<uint8_t, uint32_t>> seen;
  for (const CaptureRecord& r : capture.records) {
    if (r.type != CaptureRecordType::InputReport || r.payload.size() != 52 || r.payload[0] != 0x20) continue;
    std::vector<RawSample> fresh;
    for (int k = 0; k < 3; ++k) {
      const uint8_t* s = r.payload.data() + 1 + 17 * k;
      auto i16 = [s](int at) { return static_cast<double>(static_cast<int16_t>(s[at] | s[at + 1] << 8)); };
      const RawSample raw{s[16],
                          static_cast<uint32_t>(s[12] | s[13] << 8 | s[14] << 16 | static_cast<uint32_t>(s[15]) << 24),
                          {i16(0), i16(2), i16(4)},
                          {i16(6), i16(8), i16(10)}};
      if (seen.insert({raw.sequence, raw.ticks}).second) fresh.push_back(raw);
    }
    std::sort(fresh.begin(), fresh.end(), [](const RawSample& a, const RawSample& b) { return a.ticks < b.ticks; });
    out.insert(out.end(), fresh.begin(), fresh.end());
  }
  return out;
}

// The imported capture replayed through the named driver into `sink`; returns the driver's counts.
DriverStats replayThrough(const std::string& driver, const Capture& capture, SampleSink& sink) {
  ReplayTransport transport(capture);
  DeviceSession session(transport, {capture.device.path}, makeDriver(driver), sink);
  while (stepReplay(session)) {
  }
  EXPECT_EQ(session.stats().opens, 1u) << session.stats().last_error;
  return session.driver().stats();
}

DriverStats replayVive(const Capture& capture, SampleSink& sink) { return replayThrough("vive", capture, sink); }

TEST(UsbmonImport, KeepsEveryImuReportOfTheHeadsetInOrderWithItsCaptureTimes) {
  const UsbmonCapture& capture = realCapture();
  EXPECT_EQ(capture.format, "pcap");
  EXPECT_EQ(capture.link_type, 220);
  EXPECT_EQ(capture.events.size(), 80666u);
  const UsbmonImport imported = importVive();
  EXPECT_EQ(imported.chosen.device, 62);
  EXPECT_EQ(imported.chosen.accepted, kImuReports);
  EXPECT_EQ(imported.capture.device.vendor_id, 0x28de);  // no descriptors in the capture: named by the driver
  EXPECT_EQ(imported.capture.device.product_id, 0x2000);
  size_t imu = 0, lighthouse = 0;
  int64_t last = -1;
  for (const CaptureRecord& r : imported.capture.records) {
    EXPECT_GE(r.time_ns, last);
    last = r.time_ns;
    if (r.type != CaptureRecordType::InputReport) continue;
    imu += r.payload[0] == 0x20 && r.payload.size() == 52;
    lighthouse += r.payload[0] == 0x25 && r.payload.size() == 64;
  }
  EXPECT_EQ(imu, kImuReports);
  EXPECT_EQ(lighthouse, kLighthouseReports);
  // In the capture's order, byte for byte: the 0x20 completions of device 62 read straight from the pcap records.
  std::vector<std::vector<uint8_t>> expected, got;
  for (const PcapRecord& r : firstRecords(SIZE_MAX))
    if (r.packet[8] == 'C' && r.packet[9] == 1 && r.packet[11] == 62 && r.packet.size() == 64 + 52)
      expected.emplace_back(r.packet.begin() + 64, r.packet.end());
  for (const CaptureRecord& r : imported.capture.records)
    if (r.type == CaptureRecordType::InputReport && r.payload.size() == 52) got.push_back(r.payload);
  EXPECT_EQ(got, expected);
  EXPECT_NEAR(last * 1e-9, 22.66, 0.01);  // the capture's span: from its first record (of any device)
  // The configuration read: one 0x10, then 58 chunks of 0x11; and the two SET_REPORTs before and after it, twice.
  EXPECT_EQ(imported.feature_answers.at(0x10), 1u);
  EXPECT_EQ(imported.feature_answers.at(0x11), 58u);
  EXPECT_EQ(imported.feature_sent, 4u);
  EXPECT_EQ(imported.failed_requests, 0u);
}

TEST(UsbmonImport, ChoosesOnlyWhatTheUserOrTheCaptureSettlesAndSaysWhy) {
  EXPECT_NE(importError({}).find("2 devices sent reports: choose with --device N, --vid-pid or --driver (devices: 1:60"), std::string::npos)
      << importError({});
  EXPECT_NE(importError(selection(99, {}, "")).find("no device 99 in the capture"), std::string::npos);
  const std::string noDescriptors = importError(selection({}, std::pair<uint16_t, uint16_t>(0x28de, 0x2000), ""));
  EXPECT_NE(noDescriptors.find("holds no device descriptors"), std::string::npos) << noDescriptors;
  EXPECT_NE(importError(selection(61, {}, "vive")).find("device 61 sent no report the vive driver decodes"), std::string::npos);
  const UsbmonImport byNumber = importUsbmon(realCapture(), selection(62, {}, ""), "vive_cal.pcap");
  EXPECT_EQ(byNumber.capture.records.size(), importVive().capture.records.size());
  EXPECT_EQ(byNumber.capture.device.vendor_id, 0);  // nothing says what it is: replay then needs --driver
}

TEST(ViveRealCapture, SamplesComeOutOnceEachInSequenceOrderAcrossTheWrap) {
  const Capture capture = importVive().capture;
  const std::vector<RawSample> raw = distinctSamples(capture);
  ASSERT_EQ(raw.size(), 22075u);
  // The capture itself misses samples: sequence gaps where reports were never delivered (counted here).
  uint64_t missing = 0, wraps = 0;
  for (size_t i = 1; i < raw.size(); ++i) {
    const auto step = static_cast<uint8_t>(raw[i].sequence - raw[i - 1].sequence);
    ASSERT_GE(step, 1) << i;
    missing += step - 1u;
    wraps += raw[i].sequence < raw[i - 1].sequence;
  }
  EXPECT_EQ(missing, 171u);
  EXPECT_EQ(wraps, 87u);
  test::CollectingSink sink;
  const DriverStats stats = replayVive(capture, sink);
  EXPECT_EQ(stats.reports, kImuReports);
  EXPECT_EQ(stats.samples, raw.size());  // none duplicated, none lost at a wrap
  EXPECT_EQ(stats.dropped_samples, missing);
  ASSERT_EQ(sink.samples.size(), raw.size());
  for (size_t i = 1; i < sink.samples.size(); ++i) ASSERT_GT(sink.samples[i].timestamp_ns, sink.samples[i - 1].timestamp_ns) << i;
  // The same rate as the capture's own timestamps: samples over the span of the reports' host times.
  int64_t first = -1, last = 0;
  for (const CaptureRecord& r : capture.records)
    if (r.type == CaptureRecordType::InputReport && r.payload[0] == 0x20) (first < 0 ? first : last) = r.time_ns, last = r.time_ns;
  const double captureRate = (raw.size() - 1) / ((last - first) * 1e-9);
  const double replayRate = (sink.samples.size() - 1) / ((sink.samples.back().timestamp_ns - sink.samples.front().timestamp_ns) * 1e-9);
  EXPECT_NEAR(replayRate / captureRate, 1.0, 0.01) << replayRate << " vs " << captureRate;
  EXPECT_NEAR(replayRate, 987.5, 5.0);
}

TEST(ViveRealCapture, TheDevicesOwnCalibrationMakesRestGravityAndStillness) {
  const Capture capture = importVive().capture;
  // The scales as the driver reads them from the capture's feature answers.
  ReplayTransport transport(capture);
  const ViveImuScales scales = readViveImuScales(*transport.open(capture.device.path));
  // No feature report 1 in this capture: the default, ±4 g and ±500 °/s.
  EXPECT_EQ(scales.ranges_source, ViveImuScales::Source::Default);
  EXPECT_NEAR(scales.ranges.accel_m_s2, 4 * 9.80665, 1e-9);
  ASSERT_TRUE(scales.config.has_value());
  EXPECT_EQ(scales.config->serial, "LHR-D8EC5307");
  EXPECT_EQ(scales.config->device_class, "hmd");
  EXPECT_EQ(scales.config->vendor_id, 0x28de);
  EXPECT_EQ(scales.calibration.accel_scale, glm::dvec3(1.001, 0.999, 0.9986));
  EXPECT_EQ(scales.calibration.gyro_bias, glm::dvec3(0.006062, -0.02049, -0.009264));

  test::CollectingSink raw;
  ImuSampleStatistics stats(raw);
  const DriverStats driver = replayVive(capture, stats);
  EXPECT_NE(driver.calibration.find("configuration of LHR-D8EC5307"), std::string::npos) << driver.calibration;
  const glm::dvec3 accel = stats.meanAccel();
  EXPECT_NEAR(glm::length(accel), 9.81, 0.01 * 9.81);
  // Its fields are applied: the mean raw counts decoded here, scaled and offset in the IMU's axes by the JSON's
  // values, then turned into the head frame (−x, −z, −y), are the driver's calibrated mean.
  glm::dvec3 counts(0.0), gyroCounts(0.0);
  const std::vector<RawSample> samples = distinctSamples(capture);
  for (const RawSample& r : samples) counts += r.accel, gyroCounts += r.gyro;
  counts /= static_cast<double>(samples.size());
  gyroCounts /= static_cast<double>(samples.size());
  const glm::dvec3 imu = 4 * 9.80665 / 32768 * glm::dvec3(1.001, 0.999, 0.9986) * counts - glm::dvec3(0.04207, 0.03442, -0.08301);
  EXPECT_NEAR(accel.x, -imu.x, 1e-9);
  EXPECT_NEAR(accel.y, -imu.z, 1e-9);
  EXPECT_NEAR(accel.z, -imu.y, 1e-9);
  EXPECT_NEAR(glm::length(counts) / 8192, 1.0, 0.01);  // the evidence for the default range: 8192 counts per g
  const glm::dvec3 gyro = 500 * M_PI / 180 / 32768 * gyroCounts - glm::dvec3(0.006062, -0.02049, -0.009264);  // scale 1
  const glm::dvec3 gyroHead = stats.meanGyro();
  EXPECT_NEAR(gyroHead.x, -gyro.x, 1e-9);
  EXPECT_NEAR(gyroHead.y, -gyro.z, 1e-9);
  EXPECT_NEAR(gyroHead.z, -gyro.y, 1e-9);

  // Gyro: after the device's bias 0.011 rad/s remain (0.016 raw), which the fusion learns at rest to within 1e-3.
  ImuFusion fusion;
  for (const ImuSample& s : raw.samples) fusion.update(s);
  EXPECT_LT(glm::length(gyroHead), 0.02);
  EXPECT_LT(glm::length(gyroHead - fusion.gyroBias()), 1e-3);
}

TEST(ViveRealCapture, FusionHoldsTheGravityDirectionStillOverTheWholeCapture) {
  test::CollectingSink sink;
  replayVive(importVive().capture, sink);
  ImuFusion fusion;
  std::optional<glm::dvec3> firstUp;
  double worstDeg = 0.0;
  int64_t nextNs = 0;
  for (const ImuSample& s : sink.samples) {
    fusion.update(s);
    if (s.timestamp_ns < nextNs) continue;
    nextNs = s.timestamp_ns + 100'000'000;                                             // every 0.1 s
    const glm::dvec3 up = glm::conjugate(fusion.orientation()) * glm::dvec3(0, 1, 0);  // world up, in the head frame
    if (!firstUp) firstUp = up;
    worstDeg = std::max(worstDeg, std::acos(std::clamp(glm::dot(up, *firstUp), -1.0, 1.0)) * 180.0 / M_PI);
  }
  EXPECT_LT(worstDeg, 0.5);
}

struct Writer {
  bool big = false;
  std::vector<uint8_t> out;
  void put(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * (big ? n - 1 - i : i))));
  }
  void bytes(const std::vector<uint8_t>& b) { out.insert(out.end(), b.begin(), b.end()); }
};

// A usbmon header re-encoded in the writer's byte order; `header` 64 (link type 220) or 48 (189).
std::vector<uint8_t> reencode(const std::vector<uint8_t>& p, bool big, size_t header) {
  if (p.size() < 64) return p;  // a broken record stays as broken
  Writer w{big, {}};
  auto le = [&](size_t at, int n) {
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(p[at + static_cast<size_t>(i)]) << (8 * i);
    return v;
  };
  w.put(le(0, 8), 8);
  w.bytes({p.begin() + 8, p.begin() + 12});
  w.put(le(12, 2), 2);
  w.bytes({p.begin() + 14, p.begin() + 16});
  w.put(le(16, 8), 8);
  for (size_t at = 24; at < 40; at += 4) w.put(le(at, 4), 4);
  w.bytes({p.begin() + 40, p.begin() + 48});
  if (header == 64)
    for (size_t at = 48; at < 64; at += 4) w.put(le(at, 4), 4);
  w.bytes({p.begin() + 64, p.end()});
  return w.out;
}

std::vector<uint8_t> pcapOf(const std::vector<PcapRecord>& records, bool big, uint32_t linkType) {
  Writer w{big, {}};
  w.put(0xa1b2c3d4, 4), w.put(2, 2), w.put(4, 2), w.put(0, 4), w.put(0, 4), w.put(262144, 4), w.put(linkType, 4);
  for (const PcapRecord& r : records) {
    const auto packet = reencode(r.packet, big, linkType == 189 ? 48 : 64);
    w.put(r.seconds, 4), w.put(r.micros, 4), w.put(packet.size(), 4), w.put(packet.size(), 4);
    w.bytes(packet);
  }
  return w.out;
}

// pcapng with nanosecond timestamps (if_tsresol 9) and a statistics block that carries no packet.
std::vector<uint8_t> pcapngOf(const std::vector<PcapRecord>& records, bool big) {
  Writer w{big, {}};
  w.put(0x0A0D0D0A, 4), w.put(28, 4), w.put(0x1A2B3C4D, 4), w.put(1, 2), w.put(0, 2), w.put(~0ull, 8), w.put(28, 4);
  w.put(1, 4), w.put(32, 4), w.put(220, 2), w.put(0, 2), w.put(262144, 4);
  w.put(9, 2), w.put(1, 2), w.out.insert(w.out.end(), {9, 0, 0, 0}), w.put(0, 2), w.put(0, 2), w.put(32, 4);
  w.put(5, 4), w.put(16, 4), w.put(0, 4), w.put(16, 4);  // interface statistics, empty
  for (const PcapRecord& r : records) {
    const auto packet = reencode(r.packet, big, 64);
    const size_t padded = (packet.size() + 3) / 4 * 4;
    const uint64_t ns = uint64_t{r.seconds} * 1'000'000'000 + uint64_t{r.micros} * 1000;
    w.put(6, 4), w.put(32 + padded, 4), w.put(0, 4), w.put(ns >> 32, 4), w.put(ns & 0xFFFFFFFF, 4), w.put(packet.size(), 4),
        w.put(packet.size(), 4);
    w.bytes(packet);
    w.out.resize(w.out.size() + padded - packet.size(), 0);
    w.put(32 + padded, 4);
  }
  return w.out;
}

void expectSameEvents(const UsbmonCapture& a, const UsbmonCapture& b) {
  ASSERT_EQ(a.events.size(), b.events.size());
  for (size_t i = 0; i < a.events.size(); ++i) {
    const UsbmonEvent &x = a.events[i], &y = b.events[i];
    ASSERT_EQ(x.urb_id, y.urb_id) << i;
    EXPECT_EQ(x.time_ns, y.time_ns) << i;
    EXPECT_EQ(x.kind, y.kind) << i;
    EXPECT_EQ(x.device, y.device) << i;
    EXPECT_EQ(x.bus, y.bus) << i;
    EXPECT_EQ(x.endpoint, y.endpoint) << i;
    EXPECT_EQ(x.status, y.status) << i;
    EXPECT_EQ(x.setup, y.setup) << i;
    EXPECT_EQ(x.data, y.data) << i;
  }
}

TEST(UsbmonCapture, ReadsBothByteOrdersPcapngAndTheShortHeader) {
  const std::vector<PcapRecord> records = firstRecords(800);  // through the configuration read (records 640-761)
  const UsbmonCapture reference = parseUsbmonCapture(pcapOf(records, false, 220), "le.pcap");
  ASSERT_EQ(reference.events.size(), 800u);
  ASSERT_FALSE(reference.events[643].data.empty());
  EXPECT_EQ(reference.events[643].data[0], 0x10);  // record 644: the answer to GET_REPORT 0x10
  expectSameEvents(reference, parseUsbmonCapture(pcapOf(records, true, 220), "be.pcap"));
  expectSameEvents(reference, parseUsbmonCapture(pcapOf(records, false, 189), "short.pcap"));
  for (const bool big : {false, true}) {
    const UsbmonCapture ng = parseUsbmonCapture(pcapngOf(records, big), "x.pcapng");
    EXPECT_EQ(ng.format, "pcapng");
    EXPECT_EQ(ng.other_blocks, 1u);
    expectSameEvents(reference, ng);
  }
}

TEST(UsbmonCapture, EveryProblemNamesTheRecordAndItsByteOffset) {
  const std::vector<PcapRecord> records = firstRecords(50);
  std::vector<uint8_t> pcap = pcapOf(records, false, 220);
  const std::vector<uint8_t> cut(pcap.begin(), pcap.end() - 10);
  const size_t lastAt = pcap.size() - 16 - records.back().packet.size();
  EXPECT_EQ(usbmonParseError(cut), "cap.pcap: record 50 at byte " + std::to_string(lastAt) + ": record of " +
                                 std::to_string(records.back().packet.size()) + " bytes, " +
                                 std::to_string(records.back().packet.size() - 10) + " left: the capture was cut short");
  EXPECT_EQ(usbmonParseError(pcapOf(records, false, 1)), "cap.pcap: record 1 at byte 0: link type 1 is not a Linux usbmon capture (220 or 189)");
  EXPECT_EQ(usbmonParseError({'G', 'I', 'F', '8', '9'}), "cap.pcap: byte 0: not a pcap or pcapng file (it starts with 0x38464947)");
  // A usbmon header that does not fit its record.
  std::vector<PcapRecord> shortRecord = firstRecords(3);
  shortRecord[2].packet.resize(40);
  const std::string shortHeader = usbmonParseError(pcapOf(shortRecord, false, 220));
  EXPECT_NE(shortHeader.find("record 3 at byte"), std::string::npos) << shortHeader;
  EXPECT_NE(shortHeader.find("usbmon header needs 64 bytes, the record holds 40"), std::string::npos) << shortHeader;
  // A report of the chosen device cut at the snapshot length: the import names it.
  std::vector<PcapRecord> snapped = firstRecords(40);
  size_t victim = 0;
  for (size_t i = 0; i < snapped.size(); ++i)
    if (snapped[i].packet[11] == 62 && snapped[i].packet[9] == 1 && snapped[i].packet.size() == 64 + 52) victim = i;
  ASSERT_GT(victim, 0u);
  snapped[victim].packet.resize(64 + 20);
  const auto capture = parseUsbmonCapture(pcapOf(snapped, false, 220), "snap.pcap");
  try {
    importUsbmon(capture, selection(62, {}, ""), "snap.pcap");
    ADD_FAILURE() << "a cut report was imported";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("snap.pcap: record " + std::to_string(victim + 1) + " at byte "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("holds 20 of its 52 bytes of data"), std::string::npos) << e.what();
  }
}

TEST(Inflate, CorruptAndTruncatedStreamsAreRefused) {
  std::ifstream in(std::string(SOSVR_SOURCE_DIR) + "/tests/data/hid/vive_cal.pcap.gz", std::ios::binary);
  std::vector<uint8_t> gz{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_TRUE(isGzip(gz));
  const auto limited = inflateBytes(gz, 1000);
  ASSERT_FALSE(limited);
  EXPECT_EQ(limited.error(), "inflates to more than 1000 bytes");
  const auto truncated = inflateBytes(std::span(gz).first(gz.size() / 2), size_t{64} << 20);
  ASSERT_FALSE(truncated);
  EXPECT_NE(truncated.error().find("truncated"), std::string::npos) << truncated.error();
  for (size_t i = 100; i < 110; ++i) gz[i] ^= 0x5a;
  EXPECT_FALSE(inflateBytes(gz, size_t{64} << 20));
}

TEST(ViveConfig, MalformedChunksAndFieldsAreRefused) {
  EXPECT_EQ(parseViveConfigChunk(std::vector<uint8_t>{0x11, 63}).error(), "Vive configuration chunk of 63 bytes (at most 62)");
  EXPECT_EQ(parseViveConfigChunk(std::vector<uint8_t>{0x11, 4, 1, 2}).error(), "Vive configuration chunk of 4 bytes in a report of 4");
  EXPECT_FALSE(parseViveConfigChunk(std::vector<uint8_t>{0x10, 0}));
  EXPECT_TRUE(parseViveConfigChunk(std::vector<uint8_t>{0x11, 0})->empty());
  EXPECT_EQ(parseViveConfigJson("{\"acc_scale\": [1, 3, 1]}").error(),
            "Vive configuration: acc_scale[1] = 3.000000 is outside 0.500000 ... 2.000000");
  EXPECT_FALSE(parseViveConfigJson("{\"gyro_bias\": [0, 0]}"));
  EXPECT_FALSE(parseViveConfigJson("[1, 2]"));
  EXPECT_FALSE(parseViveConfigJson("{\"acc_bias\": [0, 0, \"x\"]}"));
  const auto bare = parseViveConfigJson("{\"device_serial_number\": \"X\"}");
  ASSERT_TRUE(bare);
  EXPECT_FALSE(bare->imu.has_value());  // no calibration in it: the samples stay uncalibrated, and describe() says so
  EXPECT_FALSE(parseViveConfig(std::vector<uint8_t>{0x78, 0x9c, 1, 2, 3}));
}

// The controller on device 61 (reports 0x23 and 0x24 through its watchman dongle), counted here from the pcap bytes
// alone: the reports, and the times of the IMU samples its v1 packets carry (libsurvive's layout: a packet
// [time MSB, size, time LSB, payload]; events 111xxxxx, an input's bytes by its bits, a battery byte before another
// event, bit 3 an IMU sample of 13 bytes after the event).
struct WatchmanCount {
  size_t reports23 = 0, reports24 = 0;
  std::vector<uint32_t> imuTicks;
};
WatchmanCount countWatchmanInPcap() {
  WatchmanCount count;
  for (const PcapRecord& r : firstRecords(SIZE_MAX)) {
    if (r.packet[8] != 'C' || r.packet[10] != 0x81 || r.packet[11] != 61 || r.packet.size() <= 64) continue;
    const uint8_t* report = r.packet.data() + 64;
    if (report[0] != 0x23 && report[0] != 0x24) continue;
    (report[0] == 0x23 ? count.reports23 : count.reports24)++;
    for (const size_t at : report[0] == 0x23 ? std::vector<size_t>{1} : std::vector<size_t>{1, 30}) {
      const uint8_t* packet = report + at;
      const uint8_t* p = packet + 3;
      const size_t n = packet[1] == 0 ? 0 : packet[1] - 1u;
      size_t i = 0;
      while (i < n && (p[i] >> 5) == 7 && p[i] != 0xe2) {
        const uint8_t event = p[i++];
        if ((event & 0x10) && (event & 0x07)) i += (event & 1) + ((event >> 2) & 1) + 4 * ((event >> 1) & 1);
        else if (event & 0x10) i += 8;  // 0xa1 (grip and proximity): all this capture has
        else if (event & 0x01) {
          ++i;  // the battery, then another event
          continue;
        }
        if ((event & 0x08) && i + 13 <= n) count.imuTicks.push_back(uint32_t{packet[0]} << 24 | uint32_t{packet[2]} << 16 | uint32_t{p[i]} << 8);
        break;
      }
    }
  }
  return count;
}

DriverStats replayWatchman(const Capture& capture, SampleSink& sink) { return replayThrough("watchman", capture, sink); }

Capture importWatchman() {
  const UsbmonImport imported = importUsbmon(realCapture(), selection({}, {}, "watchman"), "vive_cal.pcap");
  EXPECT_EQ(imported.chosen.device, 61);
  EXPECT_EQ(imported.capture.device.vendor_id, 0x28de);  // named by the driver: the watchman dongle
  EXPECT_EQ(imported.capture.device.product_id, 0x2101);
  return imported.capture;
}

TEST(WatchmanRealCapture, TheControllersSamplesComeOutOnceEachInTimeOrderAt250Hz) {
  const WatchmanCount count = countWatchmanInPcap();
  EXPECT_EQ(count.reports23, 2609u);
  EXPECT_EQ(count.reports24, 362u);
  ASSERT_EQ(count.imuTicks.size(), 1556u);
  // Lost samples: the 4 ms steps the device clock skips (none repeats, none goes back).
  uint64_t missing = 0;
  for (size_t i = 1; i < count.imuTicks.size(); ++i) {
    const uint32_t step = count.imuTicks[i] - count.imuTicks[i - 1];
    ASSERT_GT(step, 0u) << i;
    missing += static_cast<uint64_t>(std::lround(step / 192000.0)) - 1;
  }
  EXPECT_EQ(missing, 56u);
  test::CollectingSink sink;
  const DriverStats stats = replayWatchman(importWatchman(), sink);
  EXPECT_EQ(stats.reports, count.reports23 + count.reports24);
  EXPECT_EQ(stats.malformed, 0u) << stats.last_error;
  EXPECT_EQ(stats.samples, count.imuTicks.size());
  EXPECT_EQ(stats.dropped_samples, missing);
  ASSERT_EQ(sink.samples.size(), count.imuTicks.size());
  std::vector<double> intervalsMs;
  for (size_t i = 1; i < sink.samples.size(); ++i) {
    ASSERT_GT(sink.samples[i].timestamp_ns, sink.samples[i - 1].timestamp_ns) << i;
    intervalsMs.push_back((sink.samples[i].timestamp_ns - sink.samples[i - 1].timestamp_ns) * 1e-6);
  }
  // 250 Hz: the median interval on the host clock is the device's 4 ms, and the samples with the lost ones fill the span.
  std::nth_element(intervalsMs.begin(), intervalsMs.begin() + static_cast<long>(intervalsMs.size() / 2), intervalsMs.end());
  EXPECT_NEAR(intervalsMs[intervalsMs.size() / 2], 4.0, 0.01);
  const double span = (sink.samples.back().timestamp_ns - sink.samples.front().timestamp_ns) * 1e-9;
  EXPECT_NEAR((sink.samples.size() + missing - 1) / span, 250.0, 0.5);
}

TEST(WatchmanRealCapture, ItsOwnCalibrationMakesGravityWhereItsGyroSaysItIsStill) {
  const Capture capture = importWatchman();
  ReplayTransport transport(capture);
  const ViveImuScales scales = readViveImuScales(*transport.open(capture.device.path), watchmanDefaultRanges());
  // The dongle answers feature report 1 with modes 3 and 2: ±2000 °/s, ±8 g.
  EXPECT_EQ(scales.ranges_source, ViveImuScales::Source::Device);
  EXPECT_NEAR(scales.ranges.accel_m_s2, 8 * 9.80665, 1e-9);
  EXPECT_NEAR(scales.ranges.gyro_rad_s, 2000 * M_PI / 180, 1e-9);
  ASSERT_TRUE(scales.config.has_value());
  EXPECT_EQ(scales.config->serial, "LHR-FFEFF945");
  EXPECT_EQ(scales.config->device_class, "controller");
  EXPECT_EQ(scales.config->model_number, "Vive Controller MV");
  EXPECT_EQ(watchmanProtocolFor(scales.config), WatchmanProtocol::V1);
  test::CollectingSink sink;
  replayWatchman(capture, sink);
  // Still: 100 samples (0.4 s) in a row under 0.1 rad/s after the configuration's gyro bias.
  constexpr size_t kWindow = 100;
  std::vector<bool> still(sink.samples.size(), false);
  for (size_t i = 0; i + kWindow <= sink.samples.size(); ++i) {
    bool calm = true;
    for (size_t j = i; j < i + kWindow && calm; ++j) calm = glm::length(sink.samples[j].gyro_rad_s) < 0.1;
    if (calm) std::fill(still.begin() + static_cast<long>(i), still.begin() + static_cast<long>(i + kWindow), true);
  }
  glm::dvec3 sum(0.0);
  size_t n = 0;
  for (size_t i = 0; i < still.size(); ++i)
    if (still[i]) sum += sink.samples[i].accel_m_s2, ++n;
  ASSERT_GT(n, 1000u);  // 1230 samples, 4.9 s
  const double gravity = glm::length(sum / static_cast<double>(n));
  std::printf("watchman: |mean accel| %.4f m/s² over %zu still samples\n", gravity, n);
  EXPECT_NEAR(gravity, 9.81, 0.02 * 9.81);
}

TEST(ReplayTransport, GivesOneIdsAnswersInTheirOrderAndAgainAfterAReconnect) {
  Capture c;
  c.device.path = "/dev/hidraw5";
  for (uint8_t k = 1; k <= 3; ++k) {
    CaptureRecord r;
    r.type = CaptureRecordType::FeatureGet;
    r.payload = {0x11, k};
    c.records.push_back(r);
  }
  ReplayTransport transport(c);
  const auto device = transport.open(c.device.path);
  auto ask = [&] {
    std::array<uint8_t, 8> buffer{0x11};
    device->getFeatureReport(buffer);
    return buffer[1];
  };
  EXPECT_EQ(ask(), 1);
  EXPECT_EQ(ask(), 2);
  EXPECT_EQ(ask(), 3);
  EXPECT_EQ(ask(), 1);  // a device asked again says the same again
  EXPECT_EQ(ask(), 2);
}

}  // namespace
}  // namespace sosvr::hmd
