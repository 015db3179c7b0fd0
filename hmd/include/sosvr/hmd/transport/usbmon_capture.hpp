#pragma once
// Linux usbmon captures as tcpdump and Wireshark write them: pcap (either byte order, micro- or nanosecond
// timestamps) or pcapng (any number of sections and interfaces, if_tsresol honoured), link type 220
// (LINUX_USB_MMAPPED: a 64-byte usbmon header per record) or 189 (LINUX_USB: 48 bytes), then the transfer's data. A
// pure parser over the file's bytes (decompress a .gz first): every problem names the record and its byte offset.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sosvr::hmd {

enum class UsbTransferType : uint8_t { Isochronous = 0, Interrupt = 1, Control = 2, Bulk = 3 };

/// One usbmon event: a URB submitted ('S'), completed ('C') or failed to submit ('E').
struct UsbmonEvent {
  size_t record = 0;    ///< 1-based packet number in the file, as Wireshark counts
  size_t offset = 0;    ///< byte offset of the record (pcap record header or pcapng block) in the file
  int64_t time_ns = 0;  ///< the capture's timestamp, ns since the epoch
  uint64_t urb_id = 0;  ///< pairs a submission with its completion
  char kind = 'S';
  UsbTransferType transfer = UsbTransferType::Control;
  uint8_t endpoint = 0;  ///< with 0x80 for IN
  uint8_t device = 0;
  uint16_t bus = 0;
  bool has_setup = false;
  std::array<uint8_t, 8> setup{};  ///< control submissions: bmRequestType, bRequest, wValue, wIndex, wLength
  int32_t status = 0;              ///< 0 or −errno (−32: stalled, −2: cancelled)
  uint32_t length = 0;             ///< the URB's length field
  uint32_t captured = 0;           ///< data bytes usbmon captured (len_cap)
  std::vector<uint8_t> data;       ///< what of those the file holds (fewer when cut at the snapshot length)

  bool in() const { return (endpoint & 0x80) != 0; }
  bool truncated() const { return data.size() < captured; }
};

struct UsbmonCapture {
  std::string format;  ///< "pcap" or "pcapng"
  int link_type = 0;   ///< 220 or 189 (the first interface's, for pcapng)
  std::vector<UsbmonEvent> events;
  size_t other_blocks = 0;  ///< pcapng blocks that carry no packet (statistics, name resolution, custom)
};

/// Throws sosvr::Error("<source>: record N at byte B: …") for a bad magic or version, a record or block cut short or
/// longer than the file, a link type other than usbmon's, or a usbmon header that does not fit its record.
UsbmonCapture parseUsbmonCapture(std::span<const uint8_t> bytes, const std::string& source);

}  // namespace sosvr::hmd
