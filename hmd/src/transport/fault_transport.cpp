#include "sosvr/hmd/transport/fault_transport.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <random>

namespace sosvr::hmd {

struct FaultTransport::State {
  std::vector<Fault> faults;
  std::mt19937_64 random;
  std::mutex mutex;
  FaultStats stats;
  // The inner device outlives the session's close on a vanish: the replay continues where it was when it returns.
  std::map<std::string, std::shared_ptr<HidDevice>> innerDevices;  // by the path the session sees
  std::map<std::string, std::string> innerPath;                    // seen path -> inner path
  std::map<std::string, std::string> renamed;                      // inner path -> path it is listed at now
  int hiddenPolls = 0;
  std::string hiddenPath;  // inner path of the vanished device
  std::vector<bool> vanishUsed;

  enum class Presence { Here, VanishesNow, Away };
  // Whether a report at time `t` on the device listed at `path` meets a Vanish fault (the mutex is held).
  Presence presence(int64_t t, const std::string& path) {
    for (size_t k = 0; k < faults.size(); ++k) {
      const Fault& f = faults[k];
      if (f.kind != FaultKind::Vanish || t < f.from_ns || t >= f.until_ns) continue;
      if (vanishUsed[k]) return Presence::Away;  // reports sent while it was away are lost
      vanishUsed[k] = true;
      ++stats.vanished;
      hiddenPath = innerPath[path];
      hiddenPolls = f.absent_polls;
      renamed[hiddenPath] = f.new_path.empty() ? path : f.new_path;
      return Presence::VanishesNow;
    }
    return Presence::Here;
  }

  const Fault* active(FaultKind kind, int64_t t) const {
    for (const Fault& f : faults)
      if (f.kind == kind && t >= f.from_ns && t < f.until_ns) return &f;
    return nullptr;
  }
};

namespace {

class FaultDevice : public HidDevice {
 public:
  FaultDevice(std::shared_ptr<HidDevice> inner, HidDeviceInfo info, std::shared_ptr<FaultTransport::State> state)
      : inner_(std::move(inner)), info_(std::move(info)), state_(std::move(state)) {}

  const HidDeviceInfo& info() const override { return info_; }

  ReadResult read(std::span<uint8_t> buffer, int timeoutMs) override {
    if (!pending_.empty()) {  // the real report that a garbage one went ahead of
      const size_t n = std::min(pending_.size(), buffer.size());
      std::memcpy(buffer.data(), pending_.data(), n);
      pending_.clear();
      return {ReadStatus::Report, n, pendingTime_};
    }
    for (;;) {
      ReadResult r = inner_->read(buffer, timeoutMs);
      if (r.status != ReadStatus::Report) return r;
      std::lock_guard lock(state_->mutex);
      const int64_t t = r.host_time_ns;
      const auto presence = state_->presence(t, info_.path);
      if (presence == FaultTransport::State::Presence::VanishesNow) return {ReadStatus::Disconnected, 0, t};
      if (presence == FaultTransport::State::Presence::Away) continue;
      if (state_->active(FaultKind::Stall, t)) {
        ++state_->stats.stalled;
        return {ReadStatus::Timeout, 0, t};
      }
      if (state_->active(FaultKind::Garbage, t)) {
        ++state_->stats.garbage;
        pending_.assign(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(r.size));
        pendingTime_ = t;
        const size_t n = std::min<size_t>(1 + state_->random() % 64, buffer.size());
        for (size_t i = 0; i < n; ++i) buffer[i] = static_cast<uint8_t>(state_->random());
        return {ReadStatus::Report, n, t};
      }
      if (state_->active(FaultKind::ShortReads, t)) {
        ++state_->stats.cut;
        r.size = std::max<size_t>(1, r.size / 2);
      }
      return r;
    }
  }

  size_t getFeatureReport(std::span<uint8_t> buffer) override { return inner_->getFeatureReport(buffer); }
  void sendFeatureReport(std::span<const uint8_t> report) override { inner_->sendFeatureReport(report); }

 private:
  std::shared_ptr<HidDevice> inner_;
  HidDeviceInfo info_;
  std::shared_ptr<FaultTransport::State> state_;
  std::vector<uint8_t> pending_;
  int64_t pendingTime_ = 0;
};

}  // namespace

FaultTransport::FaultTransport(HidTransport& inner, std::vector<Fault> faults, uint64_t seed)
    : inner_(inner), state_(std::make_shared<State>()) {
  state_->faults = std::move(faults);
  state_->vanishUsed.assign(state_->faults.size(), false);
  state_->random.seed(seed);
}

FaultTransport::~FaultTransport() = default;

std::vector<HidDeviceInfo> FaultTransport::enumerate(uint16_t vendorId, uint16_t productId) {
  std::vector<HidDeviceInfo> listed;
  std::lock_guard lock(state_->mutex);
  const bool hiding = state_->hiddenPolls > 0;
  if (hiding) --state_->hiddenPolls;
  for (HidDeviceInfo d : inner_.enumerate(vendorId, productId)) {
    if (hiding && d.path == state_->hiddenPath) continue;
    const auto renamed = state_->renamed.find(d.path);
    const std::string inner = d.path;
    if (renamed != state_->renamed.end()) d.path = renamed->second;
    state_->innerPath[d.path] = inner;
    listed.push_back(d);
  }
  return listed;
}

std::unique_ptr<HidDevice> FaultTransport::open(const std::string& path) {
  std::lock_guard lock(state_->mutex);
  const auto mapped = state_->innerPath.find(path);
  const std::string inner = mapped == state_->innerPath.end() ? path : mapped->second;
  if (state_->hiddenPolls > 0 && inner == state_->hiddenPath)
    throw HidError(HidError::Kind::NotFound, path + ": device not present");
  std::shared_ptr<HidDevice>& device = state_->innerDevices[inner];
  if (!device) device = inner_.open(inner);
  HidDeviceInfo info = device->info();
  info.path = path;
  return std::make_unique<FaultDevice>(device, info, state_);
}

FaultStats FaultTransport::stats() const {
  std::lock_guard lock(state_->mutex);
  return state_->stats;
}

}  // namespace sosvr::hmd
