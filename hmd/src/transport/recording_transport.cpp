#include "sosvr/hmd/transport/recording_transport.hpp"

#include <mutex>

namespace sosvr::hmd {

struct RecordingTransport::Shared {
  std::string path;
  std::unique_ptr<CaptureWriter> writer;
  int64_t startNs = 0;
  std::mutex mutex;

  void append(CaptureRecordType type, int64_t hostNs, std::span<const uint8_t> payload) {
    std::lock_guard lock(mutex);
    writer->append(type, hostNs - startNs, payload);
  }
};

namespace {

class RecordingDevice : public HidDevice {
 public:
  RecordingDevice(std::unique_ptr<HidDevice> inner, std::shared_ptr<RecordingTransport::Shared> shared)
      : inner_(std::move(inner)), shared_(std::move(shared)) {}

  const HidDeviceInfo& info() const override { return inner_->info(); }

  ReadResult read(std::span<uint8_t> buffer, int timeoutMs) override {
    const ReadResult result = inner_->read(buffer, timeoutMs);
    if (result.status == ReadStatus::Report && result.size > 0)
      shared_->append(CaptureRecordType::InputReport, result.host_time_ns, buffer.first(result.size));
    else if (result.status == ReadStatus::Disconnected && !disconnected_) {
      disconnected_ = true;
      shared_->append(CaptureRecordType::Disconnect, result.host_time_ns, {});
    }
    return result;
  }

  size_t getFeatureReport(std::span<uint8_t> buffer) override {
    const size_t n = inner_->getFeatureReport(buffer);
    if (n > 0) shared_->append(CaptureRecordType::FeatureGet, steadyNowNs(), buffer.first(n));
    return n;
  }

  void sendFeatureReport(std::span<const uint8_t> report) override {
    inner_->sendFeatureReport(report);
    shared_->append(CaptureRecordType::FeatureSent, steadyNowNs(), report);
  }

 private:
  std::unique_ptr<HidDevice> inner_;
  std::shared_ptr<RecordingTransport::Shared> shared_;
  bool disconnected_ = false;
};

}  // namespace

RecordingTransport::RecordingTransport(HidTransport& inner, std::string path)
    : inner_(inner), shared_(std::make_shared<Shared>()) {
  shared_->path = std::move(path);
}

RecordingTransport::~RecordingTransport() = default;

std::vector<HidDeviceInfo> RecordingTransport::enumerate(uint16_t vendorId, uint16_t productId) {
  return inner_.enumerate(vendorId, productId);
}

std::unique_ptr<HidDevice> RecordingTransport::open(const std::string& path) {
  auto device = inner_.open(path);
  std::lock_guard lock(shared_->mutex);
  if (!shared_->writer) {
    shared_->writer = std::make_unique<CaptureWriter>(shared_->path, device->info());
    shared_->startNs = steadyNowNs();
  } else {
    shared_->writer->appendReconnect(steadyNowNs() - shared_->startNs, device->info());
  }
  return std::make_unique<RecordingDevice>(std::move(device), shared_);
}

size_t RecordingTransport::records() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->writer ? shared_->writer->records() : 0;
}

}  // namespace sosvr::hmd
