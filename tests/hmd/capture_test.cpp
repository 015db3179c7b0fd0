// Capture files, the replay transport and the recorder: formats round-trip, every corruption names its byte offset.
#include <chrono>
#include <csignal>
#include <fstream>
#include <limits>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "hmd/hmd_test_util.hpp"
#include "sosvr/hmd/drivers/device_clock.hpp"
#include "sosvr/hmd/transport/device_session.hpp"
#include "sosvr/hmd/transport/recording_transport.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"

namespace sosvr::hmd {
namespace {

std::vector<uint8_t> fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Capture smallCapture() {
  Capture c;
  c.device = test::riftDevice();
  test::addRecord(c, CaptureRecordType::FeatureSent, 0, {0x11, 0, 0, 0x0B, 0x10, 0x27});
  test::addRecord(c, CaptureRecordType::InputReport, 1'000'000, test::riftReport(1, 0, {{}}));
  test::addRecord(c, CaptureRecordType::InputReport, 2'000'000, test::riftReport(2, 1000, {{}}));
  test::addRecord(c, CaptureRecordType::Disconnect, 3'000'000);
  CaptureRecord back;
  back.type = CaptureRecordType::Reconnect;
  back.time_ns = 4'000'000;
  back.device = test::riftDevice("/dev/hidraw9");
  c.records.push_back(back);
  test::addRecord(c, CaptureRecordType::InputReport, 5'000'000, test::riftReport(0, 0, {{}}));
  return c;
}

TEST(CaptureFile, RoundTripsThroughTheWriter) {
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "roundtrip.soshid";
  test::writeCapture(smallCapture(), path);
  const Capture back = readCaptureFile(path.string());
  EXPECT_EQ(back.device.path, "/dev/hidraw3");
  EXPECT_EQ(back.device.vendor_id, 0x2833);
  EXPECT_EQ(back.device.serial, "TEST0001");
  ASSERT_EQ(back.records.size(), 6u);
  EXPECT_EQ(back.records[1].payload, test::riftReport(1, 0, {{}}));
  EXPECT_EQ(back.records[3].type, CaptureRecordType::Disconnect);
  EXPECT_EQ(back.records[4].device.path, "/dev/hidraw9");
  EXPECT_EQ(back.records[5].time_ns, 5'000'000);
}

std::string captureParseError(const std::vector<uint8_t>& bytes) {
  try {
    parseCapture(bytes, "cap.soshid");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CaptureFile, EveryCorruptionNamesItsByteOffset) {
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "corrupt.soshid";
  test::writeCapture(smallCapture(), path);
  const std::vector<uint8_t> good = fileBytes(path);
  const size_t header = 14 + (good[10] | (good[11] << 8));
  const size_t firstRecord = header, secondRecord = header + 12 + 6;

  EXPECT_EQ(captureParseError({}), "cap.soshid: byte 0: truncated header (0 of 14 bytes)");
  auto bad = good;
  bad[0] = 'X';
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte 0: not a sosvr HID capture (bad magic)");
  bad = good;
  bad[8] = 2;
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte 8: unsupported capture version 2");
  bad = good;
  bad[14] = '[';
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte 14: device description is not a JSON object");
  bad = good;
  bad[firstRecord] = 9;
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte " + std::to_string(firstRecord) + ": unknown record type 9");
  bad = good;
  bad[secondRecord + 2] = 0xFF, bad[secondRecord + 3] = 0xFF;
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte " + std::to_string(secondRecord + 2) + ": record payload of 65535 bytes is over 4096");
  bad = good;
  for (int k = 0; k < 8; ++k) bad[secondRecord + 4 + k] = 0;
  bad[firstRecord + 4] = 1;  // first record at 1 ns, second at 0
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte " + std::to_string(secondRecord + 4) + ": record time goes backwards");
  // Cut inside the last record: the offset is where that record starts.
  const size_t lastRecord = good.size() - 12 - 64;
  bad.assign(good.begin(), good.end() - 10);
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte " + std::to_string(lastRecord) + ": truncated record (payload of 64 bytes, 54 left); the recording was cut short (--salvage keeps the records before it)");
  bad.assign(good.begin(), good.begin() + static_cast<long>(lastRecord) + 5);
  EXPECT_EQ(captureParseError(bad), "cap.soshid: byte " + std::to_string(lastRecord) + ": truncated record header (5 of 12 bytes); the recording was cut short (--salvage keeps the records before it)");
  // Salvage keeps every complete record before a cut tail, and says how much it dropped.
  const Capture salvaged = parseCapture(bad, "cap.soshid", CaptureTail::Salvage);
  EXPECT_EQ(salvaged.records.size(), 5u);
  EXPECT_EQ(salvaged.dropped_tail_bytes, 5u);
  bad = good;
  bad[firstRecord] = 9;
  EXPECT_THROW(parseCapture(bad, "cap.soshid", CaptureTail::Salvage), Error);  // salvage forgives a cut, not corruption
  // Every prefix and every single-byte flip either parses or fails with a located message; none crashes.
  for (size_t n = 0; n < good.size(); ++n) {
    const std::string e = captureParseError(std::vector<uint8_t>(good.begin(), good.begin() + static_cast<long>(n)));
    if (!e.empty()) {
      EXPECT_EQ(e.rfind("cap.soshid: byte ", 0), 0u) << e;
    }
    if (n > 0 && n < header) {
      EXPECT_FALSE(e.empty()) << n;
    }
  }
  for (size_t i = 0; i < good.size(); ++i) {
    bad = good;
    bad[i] ^= 0xA5;
    const std::string e = captureParseError(bad);
    if (!e.empty()) {
      EXPECT_EQ(e.rfind("cap.soshid: byte ", 0), 0u) << e;
    }
  }
}

// A device description's numbers must be integers in range: nlohmann's conversion would wrap 70000 into a
// uint16 and convert 6.7e45 with undefined behaviour (what fuzz_capture found).
TEST(CaptureFile, DeviceIdsOutOfRangeAreRefused) {
  auto capture = [](const std::string& json) {
    std::vector<uint8_t> bytes = {'S', 'O', 'S', 'V', 'R', 'H', 'I', 'D', 1, 0};
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<uint8_t>(json.size() >> (8 * k)));
    bytes.insert(bytes.end(), json.begin(), json.end());
    return bytes;
  };
  EXPECT_EQ(captureParseError(capture(R"({"path": "/dev/hidraw0", "vendor_id": 10291, "product_id": 6.7e45})")),
            "cap.soshid: byte 14: device description: product_id must be an integer 0 to 65535");
  EXPECT_EQ(captureParseError(capture(R"({"vendor_id": 70000})")), "cap.soshid: byte 14: device description: vendor_id must be an integer 0 to 65535");
  EXPECT_EQ(captureParseError(capture(R"({"interface": -2})")), "cap.soshid: byte 14: device description: interface must be an integer -1 to 255");
  EXPECT_EQ(captureParseError(capture(R"({"vendor_id": 10291, "product_id": 1, "usage_page": 65280, "interface": 0})")), "");
}

TEST(DeviceClock, ReportTimestampsAtTheEndsOfInt64SaturateInsteadOfOverflowing) {
  // What fuzz_hid_reports found: a device time near −2^63 against a host time of 3 ms. The arithmetic saturates
  // (UBSan checks it in the sanitizer suite), and a jump of more than 10 s starts the mapping over, so the next
  // sane report maps to its host time again.
  DeviceClockMapper mapper;
  EXPECT_EQ(mapper.toHostNs(1'000, 2'000'000), 2'000'000);
  EXPECT_EQ(mapper.toHostNs(std::numeric_limits<int64_t>::min() + 1000, 3'000'000), 999);  // its offset saturates at 2^63
  EXPECT_EQ(mapper.toHostNs(std::numeric_limits<int64_t>::max(), 3'500'000), 3'500'000);
  EXPECT_EQ(mapper.toHostNs(2'000'000, 4'000'000), 4'000'000);
  EXPECT_EQ(mapper.toHostNs(2'000'100, 4'000'500), 4'000'100);  // the ordinary minimum filter again (latency 400 ns)
  TickUnwrapper unwrapper(64, 1e6);  // a 64-bit counter at a garbage rate: clamped, not undefined
  EXPECT_EQ(unwrapper.unwrapNs(~uint64_t{0} >> 1), static_cast<int64_t>(9.2e18));
  EXPECT_EQ(unwrapper.unwrapNs(~uint64_t{0}), -1'000'000);  // a 64-bit step of 2^63 reads as −2^63: back to −1 tick
  // Ordinary use is unchanged: a 32-bit µs counter wrapping once.
  TickUnwrapper rift(32, 1000.0);
  EXPECT_EQ(rift.unwrapNs(0xFFFFFFF0u), 0xFFFFFFF0ll * 1000);
  EXPECT_EQ(rift.unwrapNs(0x10u), 0x100000010ll * 1000);
}

TEST(ReplayTransport, PlaysReportsDisconnectsAndReconnectsAtANewPath) {
  ReplayTransport replay(smallCapture());
  ASSERT_EQ(replay.enumerate(0x2833, 0x0021).size(), 1u);
  EXPECT_TRUE(replay.enumerate(0x28de, 0).empty());
  auto device = replay.open("/dev/hidraw3");
  std::array<uint8_t, 64> buffer{};
  auto r = device->read(buffer, 0);
  ASSERT_EQ(r.status, ReadStatus::Report);
  EXPECT_EQ(r.size, 64u);
  EXPECT_EQ(r.host_time_ns, 1'000'000);
  EXPECT_EQ(device->read(buffer, 0).status, ReadStatus::Report);
  EXPECT_EQ(device->read(buffer, 0).status, ReadStatus::Disconnected);
  EXPECT_EQ(device->read(buffer, 0).status, ReadStatus::Disconnected);  // stays gone
  EXPECT_THROW(device->sendFeatureReport(std::vector<uint8_t>{0x11}), HidError);
  const auto back = replay.enumerate();
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].path, "/dev/hidraw9");
  EXPECT_THROW(replay.open("/dev/hidraw3"), HidError);
  auto again = replay.open("/dev/hidraw9");
  EXPECT_EQ(again->read(buffer, 0).status, ReadStatus::Report);
  EXPECT_EQ(again->read(buffer, 0).status, ReadStatus::Ended);
  EXPECT_EQ(device->read(buffer, 0).status, ReadStatus::Disconnected);  // the old handle never comes back
}

TEST(ReplayTransport, ACaptureWhoseDeviceComesBackAsAnotherEndsInsteadOfHanging) {
  Capture c = smallCapture();
  c.records[4].device.vendor_id = 0x28de;  // the replugged device is a different one
  c.records[4].device.serial = "OTHER";
  ReplayTransport replay(c);
  SampleSink sink;
  DeviceSession session(replay, {"/dev/hidraw3"}, makeDriver("rift"), sink);
  int steps = 0;
  while (stepReplay(session)) ASSERT_LT(++steps, 100);
  EXPECT_EQ(session.stats().opens, 1u);
  EXPECT_EQ(session.stats().disconnects, 1u);
}

TEST(ReplayTransport, AnswersFeatureRequestsFromTheCapture) {
  Capture c = smallCapture();
  test::addRecord(c, CaptureRecordType::FeatureGet, 6'000'000, {0x01, 2, 1, 0, 0});
  ReplayTransport replay(c);
  auto device = replay.open("/dev/hidraw3");
  std::array<uint8_t, 64> buffer{0x01};
  EXPECT_EQ(device->getFeatureReport(buffer), 5u);
  EXPECT_EQ(buffer[1], 2);
  buffer[0] = 0x07;
  EXPECT_THROW(device->getFeatureReport(buffer), HidError);
}

TEST(RecordingTransport, RecordsWhatASessionSawSoThatItReplaysTheSame) {
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "recorded.soshid";
  ReplayTransport source(smallCapture());
  struct Count : SampleSink {
    int samples = 0;
    void onImuSample(const ImuSample&) override { ++samples; }
  } sink;
  {
    RecordingTransport recorder(source, path.string());
    DeviceSession session(recorder, {"/dev/hidraw3"}, makeDriver("rift"), sink);
    while (session.step(0) != DeviceSession::Step::Ended) {
    }
    EXPECT_EQ(session.stats().opens, 2u);
  }
  EXPECT_EQ(sink.samples, 3);
  const Capture recorded = readCaptureFile(path.string());
  EXPECT_EQ(recorded.device.path, "/dev/hidraw3");
  int inputs = 0, keepAlives = 0, disconnects = 0, reconnects = 0;
  for (const auto& r : recorded.records) {
    inputs += r.type == CaptureRecordType::InputReport;
    keepAlives += r.type == CaptureRecordType::FeatureSent && r.payload[0] == kRiftKeepAliveReportId;
    disconnects += r.type == CaptureRecordType::Disconnect;
    if (r.type == CaptureRecordType::Reconnect) {
      ++reconnects;
      EXPECT_EQ(r.device.path, "/dev/hidraw9");
    }
  }
  EXPECT_EQ(inputs, 3);
  EXPECT_EQ(keepAlives, 2);  // one per open
  EXPECT_EQ(disconnects, 1);
  EXPECT_EQ(reconnects, 1);
  // The recording replays through the same driver to the same samples.
  ReplayTransport replay(recorded);
  Count again;
  DeviceSession session(replay, {"/dev/hidraw3"}, makeDriver("rift"), again);
  while (session.step(0) != DeviceSession::Step::Ended) {
  }
  EXPECT_EQ(again.samples, 3);
}

TEST(RecordingTransport, ARecordingKilledMidSessionKeepsEveryRecordItWrote) {
  // Five seconds of Rift reports at 500 Hz, recorded live (real-time replay) by a child process that is killed.
  Capture source;
  source.device = test::riftDevice();
  for (int k = 0; k < 2500; ++k)
    test::addRecord(source, CaptureRecordType::InputReport, int64_t{k} * 2'000'000, test::riftReport(static_cast<uint16_t>(2 * k + 2), 2000u * k, {{}, {}}));
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "killed.soshid";
  std::filesystem::remove(path);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ReplayTransport replay(source, ReplayPacing::RealTime);
    RecordingTransport recorder(replay, path.string());
    SampleSink ignore;
    DeviceSession session(recorder, {"/dev/hidraw3"}, makeDriver("rift"), ignore);
    while (session.step(100) != DeviceSession::Step::Ended) {
    }
    _exit(0);
  }
  // Killed once the file holds 150 records of 12 + 64 bytes (it is flushed per report), whatever the machine's load:
  // mid-session, with reports still to come. The 60 s limit only catches a recorder that never writes.
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  while (std::filesystem::file_size(path, ec) < 150 * (12 + 64) || ec)
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(60)) break;
    else std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const Capture recorded = readCaptureFile(path.string(), CaptureTail::Salvage);
  EXPECT_LE(recorded.dropped_tail_bytes, 12u + 64u);  // at most the record being written
  size_t inputs = 0;
  for (const CaptureRecord& r : recorded.records)
    if (r.type == CaptureRecordType::InputReport) {
      ASSERT_LT(inputs, source.records.size());
      EXPECT_EQ(r.payload, source.records[inputs].payload) << inputs;  // in order, none lost before the cut
      ++inputs;
    }
  EXPECT_GT(inputs, 100u);  // killed after 150 records.s bytes were on disk (the header and feature records among them)
  EXPECT_LT(inputs, 2500u);
}

}  // namespace
}  // namespace sosvr::hmd
