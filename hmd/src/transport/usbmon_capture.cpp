#include "sosvr/hmd/transport/usbmon_capture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sosvr/core/error.hpp"

namespace sosvr::hmd {

namespace {

constexpr int kLinkUsbMmapped = 220;
constexpr int kLinkUsb = 189;
constexpr uint32_t kMaxPacketBytes = 256u << 20;

// Fixed-width fields in the file's byte order; callers check the span first.
struct Fields {
  std::span<const uint8_t> b;
  bool big = false;
  uint64_t get(size_t at, int n) const {
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(b[at + static_cast<size_t>(big ? n - 1 - i : i)]) << (8 * i);
    return v;
  }
  uint16_t u16(size_t at) const { return static_cast<uint16_t>(get(at, 2)); }
  uint32_t u32(size_t at) const { return static_cast<uint32_t>(get(at, 4)); }
  uint64_t u64(size_t at) const { return get(at, 8); }
};

class Failure {
 public:
  explicit Failure(const std::string& source) : source_(source) {}
  [[noreturn]] void record(size_t number, size_t offset, const std::string& why) const {
    throw Error(source_ + ": record " + std::to_string(number) + " at byte " + std::to_string(offset) + ": " + why);
  }
  [[noreturn]] void at(size_t offset, const std::string& why) const {
    throw Error(source_ + ": byte " + std::to_string(offset) + ": " + why);
  }

 private:
  const std::string& source_;
};

// The usbmon header and data of one packet (link type 220 or 189), in `order`'s byte order.
void decodeUsbmonPacket(std::span<const uint8_t> packet, int linkType, bool big, UsbmonEvent& e, const Failure& fail) {
  const size_t header = linkType == kLinkUsbMmapped ? 64 : 48;
  if (packet.size() < header)
    fail.record(e.record, e.offset,
                "usbmon header needs " + std::to_string(header) + " bytes, the record holds " + std::to_string(packet.size()));
  const Fields f{packet, big};
  e.urb_id = f.u64(0);
  e.kind = static_cast<char>(packet[8]);
  if (e.kind != 'S' && e.kind != 'C' && e.kind != 'E')
    fail.record(e.record, e.offset, "usbmon event type " + std::to_string(packet[8]) + " is none of S, C, E");
  if (packet[9] > 3) fail.record(e.record, e.offset, "usbmon transfer type " + std::to_string(packet[9]) + " is none of 0 ... 3");
  e.transfer = static_cast<UsbTransferType>(packet[9]);
  e.endpoint = packet[10];
  e.device = packet[11];
  e.bus = f.u16(12);
  e.has_setup = packet[14] == 0;
  std::copy(packet.begin() + 40, packet.begin() + 48, e.setup.begin());
  e.status = static_cast<int32_t>(f.u32(28));
  e.length = f.u32(32);
  e.captured = f.u32(36);
  size_t dataAt = header;
  if (linkType == kLinkUsbMmapped && e.transfer == UsbTransferType::Isochronous) {
    const uint64_t descriptors = f.u32(60);
    if (descriptors * 16 > packet.size() - header)
      fail.record(e.record, e.offset, std::to_string(descriptors) + " isochronous descriptors do not fit the record");
    dataAt += static_cast<size_t>(descriptors) * 16;
  }
  const size_t held = std::min<size_t>(e.captured, packet.size() - dataAt);
  e.data.assign(packet.begin() + static_cast<std::ptrdiff_t>(dataAt), packet.begin() + static_cast<std::ptrdiff_t>(dataAt + held));
}

void requireUsbmonLink(int linkType, size_t number, size_t offset, const Failure& fail) {
  if (linkType != kLinkUsbMmapped && linkType != kLinkUsb)
    fail.record(number, offset, "link type " + std::to_string(linkType) + " is not a Linux usbmon capture (220 or 189)");
}

UsbmonCapture parsePcap(std::span<const uint8_t> b, const Failure& fail) {
  if (b.size() < 24) fail.at(0, "pcap header is cut short (" + std::to_string(b.size()) + " of 24 bytes)");
  const uint32_t magic = Fields{b, false}.u32(0);
  const bool big = magic == 0xd4c3b2a1 || magic == 0x4d3cb2a1;
  const bool nanoseconds = magic == 0xa1b23c4d || magic == 0x4d3cb2a1;
  const Fields f{b, big};
  if (f.u16(4) != 2) fail.at(4, "pcap version " + std::to_string(f.u16(4)) + "." + std::to_string(f.u16(6)) + " (expected 2.4)");
  UsbmonCapture out;
  out.format = "pcap";
  out.link_type = static_cast<int>(f.u32(20) & 0x0FFFFFFF);  // the upper bits may carry FCS information
  requireUsbmonLink(out.link_type, 1, 0, fail);
  size_t offset = 24;
  for (size_t number = 1; offset < b.size(); ++number) {
    if (b.size() - offset < 16)
      fail.record(number, offset, "record header is cut short (" + std::to_string(b.size() - offset) + " of 16 bytes)");
    const uint32_t included = f.u32(offset + 8);
    if (included > kMaxPacketBytes) fail.record(number, offset, "record of " + std::to_string(included) + " bytes (at most 256 MiB)");
    if (included > b.size() - offset - 16)
      fail.record(number, offset,
                  "record of " + std::to_string(included) + " bytes, " + std::to_string(b.size() - offset - 16) +
                      " left: the capture was cut short");
    UsbmonEvent e;
    e.record = number;
    e.offset = offset;
    e.time_ns = static_cast<int64_t>(f.u32(offset)) * 1'000'000'000 + static_cast<int64_t>(f.u32(offset + 4)) * (nanoseconds ? 1 : 1000);
    decodeUsbmonPacket(b.subspan(offset + 16, included), out.link_type, big, e, fail);
    out.events.push_back(std::move(e));
    offset += 16 + included;
  }
  return out;
}

// pcapng's if_tsresol: 10^-n, or 2^-n with the top bit set; nanoseconds from a timestamp in those units.
int64_t pcapngNanoseconds(uint64_t units, uint8_t resolution) {
  const int exponent = resolution & 0x7f;
  if (!(resolution & 0x80) && exponent <= 9) {
    uint64_t scale = 1;
    for (int i = exponent; i < 9; ++i) scale *= 10;
    return static_cast<int64_t>(units * scale);
  }
  // Whole seconds exactly, the fraction in long double (its 64-bit mantissa holds any sub-second count).
  const long double perSecond = (resolution & 0x80) ? std::ldexp(1.0L, std::min(exponent, 63)) : std::pow(10.0L, exponent);
  const long double seconds = std::floor(static_cast<long double>(units) / perSecond);
  const long double fraction = static_cast<long double>(units) - seconds * perSecond;
  return static_cast<int64_t>(seconds) * 1'000'000'000 + static_cast<int64_t>(fraction * 1e9L / perSecond);
}

UsbmonCapture parsePcapng(std::span<const uint8_t> b, const Failure& fail) {
  struct Interface {
    int link = 0;
    uint32_t snap = 0;
    uint8_t resolution = 6;
  };
  UsbmonCapture out;
  out.format = "pcapng";
  std::vector<Interface> interfaces;
  bool big = false;
  size_t offset = 0, number = 1;
  while (offset < b.size()) {
    if (b.size() - offset < 12) fail.at(offset, "pcapng block header is cut short");
    const uint32_t type = Fields{b, big}.u32(offset);  // a section header's type reads the same in either order
    if (type == 0x0A0D0D0A) {                          // a section header: its byte-order magic sets the order of everything in it
      if (b.size() - offset < 28) fail.at(offset, "pcapng section header is cut short");
      const uint32_t magic = Fields{b, false}.u32(offset + 8);
      if (magic != 0x1A2B3C4D && magic != 0x4D3C2B1A) fail.at(offset + 8, "pcapng byte-order magic is wrong");
      big = magic == 0x4D3C2B1A;
      interfaces.clear();
    } else if (offset == 0) {
      fail.at(0, "not a pcap or pcapng file");
    }
    const Fields f{b, big};
    const uint32_t length = f.u32(offset + 4);
    if (length < 12 || length % 4 != 0)
      fail.at(offset, "pcapng block length " + std::to_string(length) + " is not a multiple of 4 of at least 12");
    if (length > b.size() - offset)
      fail.at(offset, "pcapng block of " + std::to_string(length) + " bytes, " + std::to_string(b.size() - offset) +
                          " left: the capture was cut short");
    if (f.u32(offset + length - 4) != length) fail.at(offset, "pcapng block's trailing length differs from its leading one");
    const std::span<const uint8_t> block = b.subspan(offset, length);
    if (type == 1) {  // interface description
      if (length < 20) fail.at(offset, "pcapng interface block is cut short");
      Interface i{f.u16(offset + 8), f.u32(offset + 12), 6};
      for (size_t at = 16; at + 4 <= length - 4;) {
        const uint16_t code = f.u16(offset + at), size = f.u16(offset + at + 2);
        if (code == 0) break;
        if (at + 4 + size > length - 4) fail.at(offset + at, "pcapng option runs past its block");
        if (code == 9 && size >= 1) i.resolution = block[at + 4];
        at += 4 + (size + 3u) / 4 * 4;
      }
      interfaces.push_back(i);
    } else if (type == 6 || type == 2 || type == 3) {  // enhanced, obsolete and simple packets
      UsbmonEvent e;
      e.record = number++;
      e.offset = offset;
      size_t dataAt = 28, captured = 0;
      uint32_t interface = 0;
      if (type == 3) {
        dataAt = 12;
        captured = length - 16;
        if (!interfaces.empty() && interfaces[0].snap != 0) captured = std::min<size_t>(captured, interfaces[0].snap);
        captured = std::min<size_t>(captured, f.u32(offset + 8));
      } else {
        if (length < 32) fail.record(e.record, offset, "pcapng packet block is cut short");
        interface = type == 6 ? f.u32(offset + 8) : f.u16(offset + 8);
        captured = f.u32(offset + 20);
        if (captured > length - 32)
          fail.record(e.record, offset, "packet of " + std::to_string(captured) + " bytes in a block of " + std::to_string(length));
      }
      if (interface >= interfaces.size())
        fail.record(e.record, offset, "packet of interface " + std::to_string(interface) + ", which no block described");
      const Interface& i = interfaces[interface];
      requireUsbmonLink(i.link, e.record, offset, fail);
      if (out.link_type == 0) out.link_type = i.link;
      if (type == 3)
        e.time_ns = out.events.empty() ? 0 : out.events.back().time_ns;  // simple packets carry no time
      else
        e.time_ns = pcapngNanoseconds((static_cast<uint64_t>(f.u32(offset + 12)) << 32) | f.u32(offset + 16), i.resolution);
      decodeUsbmonPacket(block.subspan(dataAt, captured), i.link, big, e, fail);
      out.events.push_back(std::move(e));
    } else if (type != 0x0A0D0D0A) {
      ++out.other_blocks;
    }
    offset += length;
  }
  return out;
}

}  // namespace

UsbmonCapture parseUsbmonCapture(std::span<const uint8_t> bytes, const std::string& source) {
  const Failure fail(source);
  if (bytes.size() < 4) fail.at(0, "not a pcap or pcapng file (" + std::to_string(bytes.size()) + " bytes)");
  const uint32_t magic = Fields{bytes, false}.u32(0);
  if (magic == 0xa1b2c3d4 || magic == 0xd4c3b2a1 || magic == 0xa1b23c4d || magic == 0x4d3cb2a1) return parsePcap(bytes, fail);
  if (magic == 0x0A0D0D0A) return parsePcapng(bytes, fail);
  char start[16];
  std::snprintf(start, sizeof start, "%08x", magic);
  fail.at(0, std::string("not a pcap or pcapng file (it starts with 0x") + start + ")");
}

}  // namespace sosvr::hmd
