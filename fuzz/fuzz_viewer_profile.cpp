// Viewer profiles (JSON): parsed, and when valid, a small distortion mesh built and the mapping inverted.
#include "fuzz_target.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sosvr::hmd;
  sosvr::fuzz::expectOnlyErrors([&] {
    const ViewerProfile profile = parseViewerProfile(sosvr::fuzz::asBytes(data, size), "fuzz.json");
    const DistortionMesh mesh = buildDistortionMesh(profile, Eye::Right, 4, 4);
    for (const DistortionVertex& v : mesh.vertices)
      (void)screenFromTangent(profile, Eye::Right, tangentFromScreen(profile, Eye::Right, {v.position[0], v.position[1]}, 0), 0);
  });
  return 0;
}
