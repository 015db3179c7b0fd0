#pragma once
// A HidTransport decorator that injects the failures real HID devices show, on the inner transport's clock (a
// replay's capture time): reports cut short, garbage between reports, a stall (nothing arrives), and the device
// vanishing in the middle of a report and coming back, possibly at another path. It makes the reliability of the
// drivers, sessions, pose sources and recorders testable on any capture (tests/hmd/fault_injection_test.cpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

enum class FaultKind {
  ShortReads,  ///< each report in the span arrives cut to half its length (at least its id byte)
  Garbage,     ///< each report in the span is preceded by a report of seeded random bytes and length
  Stall,       ///< the reports in the span never arrive: reads time out
  Vanish,      ///< at the first report of the span the read fails (Disconnected); the device is not enumerated
               ///< for `absent_polls` enumerations, then returns at `new_path`; reports in the span are lost
};

struct Fault {
  FaultKind kind = FaultKind::Stall;
  int64_t from_ns = 0;   ///< on the inner transport's clock
  int64_t until_ns = 0;  ///< exclusive
  std::string new_path;  ///< Vanish: where the device comes back ("" = where it was)
  int absent_polls = 2;  ///< Vanish: enumerations that do not list it
};

struct FaultStats {
  uint64_t cut = 0, garbage = 0, stalled = 0, vanished = 0;
};

class FaultTransport : public HidTransport {
 public:
  FaultTransport(HidTransport& inner, std::vector<Fault> faults, uint64_t seed = 1);
  ~FaultTransport() override;

  std::vector<HidDeviceInfo> enumerate(uint16_t vendorId = 0, uint16_t productId = 0) override;
  using HidTransport::open;
  std::unique_ptr<HidDevice> open(const std::string& path) override;
  int64_t nowNs() const override { return inner_.nowNs(); }

  FaultStats stats() const;

  struct State;

 private:
  HidTransport& inner_;
  std::shared_ptr<State> state_;
};

}  // namespace sosvr::hmd
