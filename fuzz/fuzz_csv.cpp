// The CSV parsers: head trajectories, study plans and study ratings, all on the same input.
#include "fuzz_target.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto bytes = sosvr::fuzz::asBytes(data, size);
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::parseTrajectoryCsv(bytes, "fuzz.csv"); });
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::parseStudyPlanCsv(bytes, "fuzz.csv"); });
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::parseStudyRatingsCsv(bytes, "fuzz.csv"); });
  return 0;
}
