#include "sosvr/hmd/transport/capture_file.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "byte_order.hpp"

namespace sosvr::hmd {

namespace {

constexpr char kMagic[8] = {'S', 'O', 'S', 'V', 'R', 'H', 'I', 'D'};
constexpr uint16_t kVersion = 1;
constexpr size_t kHeaderFixed = 8 + 2 + 4;
constexpr size_t kRecordHeader = 1 + 1 + 2 + 8;
constexpr size_t kMaxDeviceJson = 64 * 1024;

[[noreturn]] void fail(const std::string& source, size_t offset, const std::string& why) {
  throw Error(source + ": byte " + std::to_string(offset) + ": " + why);
}

// An integer field within [lo, hi], or `absent` when missing. nlohmann's own conversion would wrap an integer out of
// range and convert a float out of range with undefined behaviour (fuzz_capture: "product_id": 6.7e45).
int64_t integerField(const nlohmann::json& json, const char* key, int64_t lo, int64_t hi, int64_t absent, const std::string& source,
                     size_t offset) {
  const auto it = json.find(key);
  if (it == json.end()) return absent;
  bool integer = false;
  int64_t v = 0;
  if (it->is_number_unsigned()) {
    const uint64_t u = it->get<uint64_t>();
    integer = u <= static_cast<uint64_t>(hi);
    v = static_cast<int64_t>(std::min<uint64_t>(u, static_cast<uint64_t>(hi)));
  } else if (it->is_number_integer()) {
    integer = true;
    v = it->get<int64_t>();
  }
  if (!integer || v < lo || v > hi)
    fail(source, offset, std::string("device description: ") + key + " must be an integer " + std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

HidDeviceInfo deviceFromJson(std::span<const uint8_t> text, const std::string& source, size_t offset) {
  const auto json = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (json.is_discarded() || !json.is_object()) fail(source, offset, "device description is not a JSON object");
  HidDeviceInfo d;
  try {
    d.path = json.value("path", "");
    d.vendor_id = static_cast<uint16_t>(integerField(json, "vendor_id", 0, 0xFFFF, 0, source, offset));
    d.product_id = static_cast<uint16_t>(integerField(json, "product_id", 0, 0xFFFF, 0, source, offset));
    d.manufacturer = json.value("manufacturer", "");
    d.product = json.value("product", "");
    d.serial = json.value("serial", "");
    d.interface_number = static_cast<int>(integerField(json, "interface", -1, 255, -1, source, offset));
    d.usage_page = static_cast<uint16_t>(integerField(json, "usage_page", 0, 0xFFFF, 0, source, offset));
    d.usage = static_cast<uint16_t>(integerField(json, "usage", 0, 0xFFFF, 0, source, offset));
  } catch (const nlohmann::json::exception&) {
    fail(source, offset, "device description has a field of the wrong type");
  }
  return d;
}

}  // namespace

std::string deviceInfoToJson(const HidDeviceInfo& d) {
  const nlohmann::json json = {{"path", d.path},           {"vendor_id", d.vendor_id},   {"product_id", d.product_id},
                               {"manufacturer", d.manufacturer}, {"product", d.product}, {"serial", d.serial},
                               {"interface", d.interface_number}, {"usage_page", d.usage_page}, {"usage", d.usage}};
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

Capture parseCapture(std::span<const uint8_t> b, const std::string& source, CaptureTail tail) {
  if (b.size() < kHeaderFixed) fail(source, b.size(), "truncated header (" + std::to_string(b.size()) + " of 14 bytes)");
  if (std::memcmp(b.data(), kMagic, sizeof kMagic) != 0) fail(source, 0, "not a sosvr HID capture (bad magic)");
  const uint16_t version = bytes::le16(b, 8);
  if (version != kVersion) fail(source, 8, "unsupported capture version " + std::to_string(version));
  const uint32_t jsonSize = bytes::le32(b, 10);
  if (jsonSize > kMaxDeviceJson) fail(source, 10, "device description of " + std::to_string(jsonSize) + " bytes is too long");
  if (b.size() - kHeaderFixed < jsonSize) fail(source, kHeaderFixed, "truncated device description");
  Capture capture;
  capture.device = deviceFromJson(b.subspan(kHeaderFixed, jsonSize), source, kHeaderFixed);

  size_t at = kHeaderFixed + jsonSize;
  int64_t lastTime = 0;
  while (at < b.size()) {
    const auto cutShort = [&](const std::string& why) {
      if (tail == CaptureTail::Strict) fail(source, at, why + "; the recording was cut short (--salvage keeps the records before it)");
      capture.dropped_tail_bytes = b.size() - at;
    };
    if (b.size() - at < kRecordHeader) {
      cutShort("truncated record header (" + std::to_string(b.size() - at) + " of 12 bytes)");
      break;
    }
    CaptureRecord r;
    r.offset = at;
    const uint8_t type = b[at];
    if (type < 1 || type > 5) fail(source, at, "unknown record type " + std::to_string(type));
    r.type = static_cast<CaptureRecordType>(type);
    if (b[at + 1] != 0) fail(source, at + 1, "record flags are not zero");
    const uint16_t length = bytes::le16(b, at + 2);
    if (length > kCaptureMaxPayload) fail(source, at + 2, "record payload of " + std::to_string(length) + " bytes is over 4096");
    r.time_ns = static_cast<int64_t>(bytes::le64(b, at + 4));
    if (r.time_ns < lastTime) fail(source, at + 4, "record time goes backwards");
    lastTime = r.time_ns;
    if (b.size() - at - kRecordHeader < length) {
      cutShort("truncated record (payload of " + std::to_string(length) + " bytes, " + std::to_string(b.size() - at - kRecordHeader) +
               " left)");
      break;
    }
    const auto payload = b.subspan(at + kRecordHeader, length);
    if (r.type == CaptureRecordType::Reconnect) r.device = deviceFromJson(payload, source, at + kRecordHeader);
    else if (r.type == CaptureRecordType::Disconnect && length != 0) fail(source, at, "disconnect record has a payload");
    else if (r.type != CaptureRecordType::Disconnect && length == 0) fail(source, at, "empty report record");
    r.payload.assign(payload.begin(), payload.end());
    capture.records.push_back(std::move(r));
    at += kRecordHeader + length;
  }
  return capture;
}

Capture readCaptureFile(const std::string& path, CaptureTail tail) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open capture file");
  const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw Error(path + ": read error");
  return parseCapture(bytes, path, tail);
}

CaptureWriter::CaptureWriter(const std::string& path, const HidDeviceInfo& device) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw Error(path + ": cannot create capture file: " + std::strerror(errno));
  const std::string json = deviceInfoToJson(device);
  uint8_t fixed[kHeaderFixed];
  std::memcpy(fixed, kMagic, sizeof kMagic);
  bytes::putLe16(fixed + 8, kVersion);
  bytes::putLe32(fixed + 10, static_cast<uint32_t>(json.size()));
  if (std::fwrite(fixed, 1, sizeof fixed, file_) != sizeof fixed || std::fwrite(json.data(), 1, json.size(), file_) != json.size() ||
      std::fflush(file_) != 0)
    throw Error(path + ": cannot write capture header");
}

CaptureWriter::~CaptureWriter() {
  if (file_) std::fclose(file_);
}

void CaptureWriter::append(CaptureRecordType type, int64_t timeNs, std::span<const uint8_t> payload) {
  const size_t length = std::min(payload.size(), kCaptureMaxPayload);
  timeNs = std::max(timeNs, lastTimeNs_);  // the steady clock never goes back, but keep the file valid regardless
  lastTimeNs_ = timeNs;
  uint8_t head[kRecordHeader] = {static_cast<uint8_t>(type), 0};
  bytes::putLe16(head + 2, static_cast<uint16_t>(length));
  bytes::putLe64(head + 4, static_cast<uint64_t>(timeNs));
  // One buffered write per record, then a flush: a kill between records leaves a complete file.
  if (std::fwrite(head, 1, sizeof head, file_) != sizeof head || std::fwrite(payload.data(), 1, length, file_) != length ||
      std::fflush(file_) != 0)
    throw Error(path_ + ": cannot write capture record: " + std::strerror(errno));
  ++records_;
}

void CaptureWriter::appendReconnect(int64_t timeNs, const HidDeviceInfo& device) {
  const std::string json = deviceInfoToJson(device);
  append(CaptureRecordType::Reconnect, timeNs, std::span(reinterpret_cast<const uint8_t*>(json.data()), json.size()));
}

}  // namespace sosvr::hmd
