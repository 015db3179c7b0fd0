#include "sosvr/hmd/transport/replay_transport.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <mutex>
#include <thread>

namespace sosvr::hmd {

struct ReplayTransport::State {
  Capture capture;
  ReplayPacing pacing;
  size_t cursor = 0;
  bool present = true;
  int generation = 0;  ///< bumps at each reconnect; a device object of an older generation is gone
  HidDeviceInfo current;
  int64_t startNs = -1;  ///< steady clock at the first open (RealTime pacing)
  int64_t lastTimeNs = 0;
  std::vector<CaptureRecord> sent;
  std::array<size_t, 256> nextAnswer{};  ///< per feature report id: the record after the last answer given
  mutable std::mutex mutex;

  int64_t captureNow() const { return startNs < 0 ? 0 : steadyNowNs() - startNs; }

  // Skips the feature-report records at the cursor (they answer requests, they are not read).
  void skipFeatureRecords() {
    while (cursor < capture.records.size() && (capture.records[cursor].type == CaptureRecordType::FeatureGet ||
                                               capture.records[cursor].type == CaptureRecordType::FeatureSent))
      ++cursor;
  }
};

namespace {

class ReplayDevice : public HidDevice {
 public:
  ReplayDevice(std::shared_ptr<ReplayTransport::State> state, int generation)
      : state_(std::move(state)), generation_(generation), info_(state_->current) {}

  const HidDeviceInfo& info() const override { return info_; }

  ReadResult read(std::span<uint8_t> buffer, int timeoutMs) override {
    std::unique_lock lock(state_->mutex);
    auto& s = *state_;
    if (s.generation != generation_ || !s.present) return {ReadStatus::Disconnected, 0, s.lastTimeNs};
    s.skipFeatureRecords();
    if (s.cursor >= s.capture.records.size()) return {ReadStatus::Ended, 0, s.lastTimeNs};
    const CaptureRecord& r = s.capture.records[s.cursor];
    if (r.type == CaptureRecordType::Disconnect || r.type == CaptureRecordType::Reconnect) {
      if (r.type == CaptureRecordType::Disconnect) ++s.cursor;  // a Reconnect stays for enumerate to find
      s.present = false;
      s.lastTimeNs = r.time_ns;
      return {ReadStatus::Disconnected, 0, r.time_ns};
    }
    if (s.pacing == ReplayPacing::RealTime) {
      const int64_t wait = r.time_ns - s.captureNow();
      if (wait > 0) {
        const int64_t allowed = timeoutMs < 0 ? wait : std::min<int64_t>(wait, int64_t{timeoutMs} * 1'000'000);
        lock.unlock();
        std::this_thread::sleep_for(std::chrono::nanoseconds(allowed));
        if (allowed < wait) return {ReadStatus::Timeout, 0, steadyNowNs()};
        lock.lock();
        if (s.generation != generation_ || s.cursor >= s.capture.records.size() || &s.capture.records[s.cursor] != &r)
          return {ReadStatus::Timeout, 0, r.time_ns};
      }
    }
    const size_t n = std::min(buffer.size(), r.payload.size());
    std::memcpy(buffer.data(), r.payload.data(), n);
    ++s.cursor;
    s.lastTimeNs = r.time_ns;
    return {ReadStatus::Report, n, r.time_ns};
  }

  size_t getFeatureReport(std::span<uint8_t> buffer) override {
    std::lock_guard lock(state_->mutex);
    auto& s = *state_;
    if (s.generation != generation_ || !s.present)
      throw HidError(HidError::Kind::Disconnected, "replayed device " + info_.path + " is disconnected");
    if (buffer.empty()) throw HidError(HidError::Kind::Io, "feature report buffer is empty");
    const uint8_t id = buffer[0];
    const auto& records = s.capture.records;
    auto matches = [id](const CaptureRecord& r) { return r.type == CaptureRecordType::FeatureGet && r.payload[0] == id; };
    auto firstFrom = [&](size_t from) { return std::find_if(records.begin() + static_cast<std::ptrdiff_t>(from), records.end(), matches); };
    // Answers of one id are given in the order recorded (a configuration read in chunks asks the same id many
    // times), starting from the first at the read position: what the device said at this point. When they run out,
    // the recorded ones are given again from the first: a device asked again after a reconnect says the same.
    size_t& next = s.nextAnswer[id];
    auto it = firstFrom(std::max(s.cursor, next));
    if (it == records.end()) it = firstFrom(next);
    if (it == records.end()) it = firstFrom(0);
    if (it == records.end()) throw HidError(HidError::Kind::Io, "the capture holds no answer to feature report " + std::to_string(id));
    next = static_cast<size_t>(it - records.begin()) + 1;
    const size_t n = std::min(buffer.size(), it->payload.size());
    std::memcpy(buffer.data(), it->payload.data(), n);
    return n;
  }

  void sendFeatureReport(std::span<const uint8_t> report) override {
    std::lock_guard lock(state_->mutex);
    auto& s = *state_;
    if (s.generation != generation_ || !s.present)
      throw HidError(HidError::Kind::Disconnected, "replayed device " + info_.path + " is disconnected");
    s.sent.push_back({CaptureRecordType::FeatureSent, s.lastTimeNs, {report.begin(), report.end()}, {}, 0});
  }

 private:
  std::shared_ptr<ReplayTransport::State> state_;
  int generation_;
  HidDeviceInfo info_;
};

bool matchesIds(const HidDeviceInfo& d, uint16_t vendorId, uint16_t productId) {
  return (vendorId == 0 || d.vendor_id == vendorId) && (productId == 0 || d.product_id == productId);
}

}  // namespace

ReplayTransport::ReplayTransport(Capture capture, ReplayPacing pacing) : state_(std::make_shared<State>()) {
  state_->current = capture.device;
  state_->capture = std::move(capture);
  state_->pacing = pacing;
}

ReplayTransport::~ReplayTransport() = default;

std::vector<HidDeviceInfo> ReplayTransport::enumerate(uint16_t vendorId, uint16_t productId) {
  std::lock_guard lock(state_->mutex);
  auto& s = *state_;
  if (!s.present) {
    s.skipFeatureRecords();
    if (s.cursor < s.capture.records.size() && s.capture.records[s.cursor].type == CaptureRecordType::Reconnect) {
      const CaptureRecord& r = s.capture.records[s.cursor];
      if (s.pacing == ReplayPacing::AsFastAsPossible || s.captureNow() >= r.time_ns) {
        s.present = true;
        s.current = r.device;
        s.lastTimeNs = r.time_ns;
        ++s.generation;
        ++s.cursor;
      }
    }
  }
  if (!s.present || !matchesIds(s.current, vendorId, productId)) return {};
  return {s.current};
}

std::unique_ptr<HidDevice> ReplayTransport::open(const std::string& path) {
  enumerate();
  std::lock_guard lock(state_->mutex);
  auto& s = *state_;
  if (!s.present || s.current.path != path) throw HidError(HidError::Kind::NotFound, "no replayed device at " + path);
  if (s.startNs < 0) s.startNs = steadyNowNs();
  return std::make_unique<ReplayDevice>(state_, s.generation);
}

int64_t ReplayTransport::nowNs() const {
  std::lock_guard lock(state_->mutex);
  return state_->pacing == ReplayPacing::RealTime ? state_->captureNow() : state_->lastTimeNs;
}

std::vector<CaptureRecord> ReplayTransport::sentReports() const {
  std::lock_guard lock(state_->mutex);
  return state_->sent;
}

const HidDeviceInfo& ReplayTransport::recordedDevice() const { return state_->capture.device; }

}  // namespace sosvr::hmd
