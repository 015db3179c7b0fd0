#include "sosvr/hmd/transport/usbmon_import.hpp"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

#include "sosvr/core/error.hpp"
#include "sosvr/hmd/drivers/driver.hpp"

namespace sosvr::hmd {

namespace {

// HID class requests (HID 1.11, 7.2) and the standard GET_DESCRIPTOR of the device descriptor.
constexpr uint8_t kClassIn = 0xA1, kClassOut = 0x21, kGetReport = 0x01, kSetReport = 0x09, kFeature = 3;
constexpr uint8_t kStandardIn = 0x80, kGetDescriptor = 0x06;

uint16_t setupValue(const UsbmonEvent& e) { return static_cast<uint16_t>(e.setup[2] | (e.setup[3] << 8)); }
bool isFeatureRequest(const UsbmonEvent& e, uint8_t requestType, uint8_t request) {
  return e.has_setup && e.setup[0] == requestType && e.setup[1] == request && (setupValue(e) >> 8) == kFeature;
}
bool isDeviceDescriptorRequest(const UsbmonEvent& e) {
  return e.has_setup && e.setup[0] == kStandardIn && e.setup[1] == kGetDescriptor && setupValue(e) == 0x0100;
}
bool isInputReport(const UsbmonEvent& e) {
  return e.kind == 'C' && e.transfer == UsbTransferType::Interrupt && e.in() && e.status == 0 && !e.data.empty();
}

// As hidapi hands feature reports over: the id first. A numbered report carries it on the wire already; an unnumbered
// one (id 0) does not, and gets the 0 hidapi puts in front.
std::vector<uint8_t> withReportId(uint8_t id, const std::vector<uint8_t>& data) {
  const size_t prefix = id == 0 ? 1 : 0;
  std::vector<uint8_t> out(prefix + data.size(), 0);
  std::copy(data.begin(), data.end(), out.begin() + static_cast<std::ptrdiff_t>(prefix));
  return out;
}

uint32_t deviceKey(uint16_t bus, uint8_t device) { return (static_cast<uint32_t>(bus) << 8) | device; }
uint64_t urbKey(const UsbmonEvent& e) { return e.urb_id ^ (static_cast<uint64_t>(deviceKey(e.bus, e.device)) << 40); }

std::string hexByte(unsigned v) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", v);
  return text;
}

std::string deviceList(const std::vector<UsbmonDevice>& devices) {
  std::string out;
  for (const UsbmonDevice& d : devices) out += (out.empty() ? "" : "; ") + d.label();
  return out.empty() ? "none" : out;
}

// Every device in the capture with what it sent; device descriptors paired with their requests give VID/PID.
std::vector<UsbmonDevice> surveyDevices(const UsbmonCapture& capture, const std::string& driver) {
  std::map<uint32_t, UsbmonDevice> byKey;
  std::unordered_map<uint64_t, const UsbmonEvent*> descriptorRequests;
  for (const UsbmonEvent& e : capture.events) {
    UsbmonDevice& d = byKey[deviceKey(e.bus, e.device)];
    d.bus = e.bus;
    d.device = e.device;
    if (isInputReport(e)) {
      ++d.interrupt_in;
      ++d.report_ids[e.data[0]];
      if (!driver.empty() && driverAcceptsReport(driver, e.data)) ++d.accepted;
    }
    if (e.transfer != UsbTransferType::Control) continue;
    if (e.kind == 'S' && isDeviceDescriptorRequest(e)) descriptorRequests[urbKey(e)] = &e;
    if (e.kind == 'C' && descriptorRequests.erase(urbKey(e)) && e.status == 0 && e.data.size() >= 12 && e.data[1] == 1)
      d.vid_pid = std::pair<uint16_t, uint16_t>(static_cast<uint16_t>(e.data[8] | (e.data[9] << 8)),
                                                static_cast<uint16_t>(e.data[10] | (e.data[11] << 8)));
  }
  std::vector<UsbmonDevice> out;
  for (auto& [key, d] : byKey) out.push_back(std::move(d));
  return out;
}

const UsbmonDevice& chooseDevice(const std::vector<UsbmonDevice>& devices, const UsbmonSelection& s, const std::string& source,
                                 std::string& reason) {
  auto fail = [&](const std::string& why) -> const UsbmonDevice& {
    throw Error(source + ": " + why + " (devices: " + deviceList(devices) + ")");
  };
  std::vector<const UsbmonDevice*> candidates;
  for (const UsbmonDevice& d : devices) candidates.push_back(&d);
  auto keep = [&](auto predicate) { std::erase_if(candidates, [&](const UsbmonDevice* d) { return !predicate(*d); }); };
  if (s.device) {
    keep([&](const UsbmonDevice& d) { return d.device == *s.device; });
    if (candidates.empty()) return fail("no device " + std::to_string(*s.device) + " in the capture");
    if (candidates.size() > 1) return fail("device " + std::to_string(*s.device) + " appears on several buses");
    reason = "--device " + std::to_string(*s.device);
  }
  if (s.vid_pid) {
    const std::string wanted = vidPidText(s.vid_pid->first, s.vid_pid->second);
    if (std::none_of(devices.begin(), devices.end(), [](const UsbmonDevice& d) { return d.vid_pid.has_value(); }))
      return fail("the capture holds no device descriptors (it started after the devices were enumerated), so --vid-pid " + wanted +
                  " cannot be matched: choose with --device N or --driver");
    keep([&](const UsbmonDevice& d) { return d.vid_pid == s.vid_pid; });
    if (candidates.empty()) return fail("no device " + wanted + " in the capture");
    if (candidates.size() > 1) return fail("several devices are " + wanted + ": choose with --device N");
    reason += (reason.empty() ? "" : ", ") + ("--vid-pid " + wanted);
  }
  if (!s.driver.empty()) {
    if (!s.device && !s.vid_pid) {
      std::stable_sort(candidates.begin(), candidates.end(), [](auto* a, auto* b) { return a->accepted > b->accepted; });
      if (candidates.empty() || candidates[0]->accepted == 0) return fail("no device sent reports the " + s.driver + " driver decodes");
      if (candidates.size() > 1 && candidates[1]->accepted == candidates[0]->accepted)
        return fail("two devices sent as many reports the " + s.driver + " driver decodes: choose with --device N");
      candidates.erase(candidates.begin() + 1, candidates.end());
      reason = "the device whose reports the " + s.driver + " driver decodes: " + std::to_string(candidates[0]->accepted) + " of " +
               std::to_string(candidates[0]->interrupt_in);
    } else if (candidates[0]->accepted == 0) {
      return fail("device " + std::to_string(candidates[0]->device) + " sent no report the " + s.driver + " driver decodes");
    }
  }
  if (!s.device && !s.vid_pid && s.driver.empty()) {
    keep([](const UsbmonDevice& d) { return d.interrupt_in > 0; });
    if (candidates.empty()) return fail("no device sent interrupt-IN reports");
    if (candidates.size() > 1)
      return fail(std::to_string(candidates.size()) + " devices sent reports: choose with --device N, --vid-pid or --driver");
    reason = "the only device that sent reports";
  }
  return *candidates[0];
}

HidDeviceInfo capturedDeviceInfo(const UsbmonDevice& d, const UsbmonSelection& s) {
  HidDeviceInfo info;
  info.path = "usbmon:" + std::to_string(d.bus) + "-" + std::to_string(d.device);
  std::optional<std::pair<uint16_t, uint16_t>> ids = d.vid_pid ? d.vid_pid : s.vid_pid;
  const KnownDevice* known = nullptr;
  if (!ids && !s.driver.empty()) {  // no descriptor: the first model the driver serves names it
    for (const KnownDevice& k : knownDevices())
      if (k.driver == s.driver) {
        known = &k;
        break;
      }
    if (known) ids = std::pair<uint16_t, uint16_t>(known->vendor_id, known->product_id);
  }
  if (ids) {
    info.vendor_id = ids->first;
    info.product_id = ids->second;
    if (!known) known = findKnownDevice(ids->first, ids->second);
  }
  if (known) info.product = known->model;
  return info;
}

}  // namespace

std::string UsbmonDevice::label() const {
  std::string out = std::to_string(bus);
  out += ":";
  out += std::to_string(device);
  if (vid_pid) {
    out += ' ';
    out += vidPidText(vid_pid->first, vid_pid->second);
  }
  if (report_ids.empty()) return out + " (no reports)";
  return out + " (reports " + byteCountsText(report_ids, 4) + ")";
}

std::string byteCountsText(const std::map<uint8_t, size_t>& counts, size_t shown) {
  std::string out;
  for (const auto& [key, count] : counts) {
    if (shown-- == 0) return out + ", …";
    out += (out.empty() ? "" : ", ") + hexByte(key) + " ×" + std::to_string(count);
  }
  return out;
}

UsbmonImport importUsbmon(const UsbmonCapture& capture, const UsbmonSelection& selection, const std::string& source) {
  UsbmonImport out;
  out.devices = surveyDevices(capture, selection.driver);
  out.chosen = chooseDevice(out.devices, selection, source, out.reason);
  out.capture.device = capturedDeviceInfo(out.chosen, selection);
  const int64_t startNs = capture.events.empty() ? 0 : capture.events.front().time_ns;
  int64_t lastNs = 0;
  auto add = [&](const UsbmonEvent& e, CaptureRecordType type, std::vector<uint8_t> payload) {
    if (e.truncated())
      throw Error(source + ": record " + std::to_string(e.record) + " at byte " + std::to_string(e.offset) + ": holds " +
                  std::to_string(e.data.size()) + " of its " + std::to_string(e.captured) +
                  " bytes of data (cut at the capture's snapshot length: capture with a larger -s)");
    if (payload.size() > kCaptureMaxPayload)
      throw Error(source + ": record " + std::to_string(e.record) + " at byte " + std::to_string(e.offset) + ": a report of " +
                  std::to_string(payload.size()) + " bytes (at most 4096)");
    // usbmon stamps events in the order it sees them; a capture merged from several files could still step back.
    lastNs = std::max(lastNs, e.time_ns - startNs);
    out.capture.records.push_back({type, lastNs, std::move(payload), {}, e.offset});
  };
  std::unordered_map<uint64_t, const UsbmonEvent*> pending;  // control submissions awaiting their completion
  for (const UsbmonEvent& e : capture.events) {
    if (e.bus != out.chosen.bus || e.device != out.chosen.device) {
      ++out.other_devices;
      continue;
    }
    if (e.transfer == UsbTransferType::Interrupt) {
      if (isInputReport(e)) {
        ++out.input_by_endpoint[e.endpoint];
        add(e, CaptureRecordType::InputReport, e.data);
      } else if (e.kind != 'S' && e.in()) {
        ++out.cancelled_reads;
      } else if (e.kind == 'S' && !e.in()) {
        ++out.other_transfers;  // an output report
      }
      continue;
    }
    if (e.transfer != UsbTransferType::Control) {
      out.other_transfers += e.kind != 'S';
      continue;
    }
    if (e.kind == 'S') {
      if (isFeatureRequest(e, kClassOut, kSetReport) && !e.data.empty()) {
        ++out.feature_sent;
        add(e, CaptureRecordType::FeatureSent, withReportId(static_cast<uint8_t>(setupValue(e) & 0xFF), e.data));
      }
      pending[urbKey(e)] = &e;
      continue;
    }
    const auto it = pending.find(urbKey(e));
    if (it == pending.end()) {  // submitted before the capture started
      ++out.other_transfers;
      continue;
    }
    const UsbmonEvent& request = *it->second;
    pending.erase(it);
    if (!isFeatureRequest(request, kClassIn, kGetReport)) {
      out.other_transfers += !isFeatureRequest(request, kClassOut, kSetReport);
      continue;
    }
    if (e.kind == 'E' || e.status != 0 || e.data.empty()) {
      ++out.failed_requests;
      continue;
    }
    const auto id = static_cast<uint8_t>(setupValue(request) & 0xFF);
    ++out.feature_answers[id];
    add(e, CaptureRecordType::FeatureGet, withReportId(id, e.data));
  }
  for (const auto& [key, request] : pending) out.unanswered_requests += isFeatureRequest(*request, kClassIn, kGetReport);
  return out;
}

}  // namespace sosvr::hmd
