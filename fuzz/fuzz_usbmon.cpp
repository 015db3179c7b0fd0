// usbmon captures (pcap and pcapng) parsed, then imported for each way of choosing the device; the same bytes also go
// through both inflaters and the Vive configuration parsers (a compressed stream, padded or not, and its JSON).
#include <string_view>

#include "fuzz_target.hpp"
#include "sosvr/hmd/drivers/vive_config.hpp"
#include "sosvr/hmd/transport/inflate.hpp"
#include "sosvr/hmd/transport/usbmon_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sosvr::hmd;
  const std::span<const uint8_t> input(data, size);
  sosvr::fuzz::expectOnlyErrors([&] {
    const UsbmonCapture capture = parseUsbmonCapture(input, "fuzz");
    UsbmonSelection byDriver;
    byDriver.driver = "vive";
    UsbmonSelection byNumber;
    byNumber.device = 62;
    UsbmonSelection byIds;
    byIds.vid_pid = std::pair<uint16_t, uint16_t>(0x28de, 0x2000);
    for (const UsbmonSelection& selection : {UsbmonSelection{}, byDriver, byNumber, byIds})
      sosvr::fuzz::expectOnlyErrors([&] { importUsbmon(capture, selection, "fuzz"); });
  });
  (void)inflateBytes(input, 1 << 20);
  (void)inflateZlibStream(input, 1 << 20);
  (void)parseViveConfig(input);
  (void)parseViveConfigChunk(input);
  (void)parseViveConfigJson(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
