#pragma once
// A usbmon capture (usbmon_capture.hpp) turned into sosvr's HID capture of one device (capture_file.hpp): its
// interrupt-IN completions become input reports, HID GET_REPORT / SET_REPORT control transfers of feature reports
// (submission and completion paired by URB) become the feature answers and sent reports that replay answers from.
// Times are the capture's, from its first record. Pure: the caller reads and writes the files.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sosvr/hmd/transport/capture_file.hpp"
#include "sosvr/hmd/transport/usbmon_capture.hpp"

namespace sosvr::hmd {

/// Which device to take. With none of these, the capture must hold interrupt-IN traffic of exactly one device.
struct UsbmonSelection {
  std::optional<int> device;                             ///< usbmon's device number
  std::optional<std::pair<uint16_t, uint16_t>> vid_pid;  ///< needs the device descriptor in the capture
  std::string driver;                                    ///< rift, vive or tracker: whose reports it decodes (names the VID/PID)
};

/// What one device sent and was asked, as counted in the capture.
struct UsbmonDevice {
  uint16_t bus = 0;
  uint8_t device = 0;
  std::optional<std::pair<uint16_t, uint16_t>> vid_pid;  ///< from a device descriptor in the capture
  size_t interrupt_in = 0;                               ///< completed interrupt-IN transfers with data
  std::map<uint8_t, size_t> report_ids;                  ///< their first bytes (the report id of numbered reports)
  size_t accepted = 0;                                   ///< of those, reports the selection's driver decodes
  std::string label() const;                             ///< "1:62 (reports 0x20 ×20569, 0x25 ×16311)"
};

struct UsbmonImport {
  Capture capture;
  UsbmonDevice chosen;
  std::string reason;  ///< why this device: "--device 62", "the only device with interrupt-IN data", …
  std::vector<UsbmonDevice> devices;
  std::map<uint8_t, size_t> input_by_endpoint;
  std::map<uint8_t, size_t> feature_answers;  ///< by report id
  size_t feature_sent = 0;
  size_t failed_requests = 0;      ///< GET_REPORTs the device refused (stalled) or that were cancelled
  size_t unanswered_requests = 0;  ///< submitted but never completed within the capture
  size_t cancelled_reads = 0;      ///< interrupt-IN completions without data (cancelled at close, errors)
  size_t other_transfers = 0;      ///< the device's other control, bulk and isochronous transfers
  size_t other_devices = 0;        ///< events of other devices, skipped
};

/// "0x20 ×20569, 0x25 ×16311": counts by byte (report id, endpoint), the first `shown` of them, then "…".
std::string byteCountsText(const std::map<uint8_t, size_t>& counts, size_t shown = SIZE_MAX);

/// Throws sosvr::Error("<source>: …") when no device matches, the choice is ambiguous (listing the devices), or a
/// record of the chosen device is malformed: data cut at the snapshot length, a report over 4096 bytes (naming the
/// record and its offset).
UsbmonImport importUsbmon(const UsbmonCapture& capture, const UsbmonSelection& selection, const std::string& source);

}  // namespace sosvr::hmd
