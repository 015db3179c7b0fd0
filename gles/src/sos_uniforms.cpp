#include "sosvr/gles/sos_uniforms.hpp"

namespace sosvr::gles {

void setSosGeometry(const Program& program, const std::string& uniformName, const SosParams& params) {
  // Must match the kSosProfile* constants of sos_geometry.glsl.
  int profile = 0;
  switch (params.profile) {
    case RadiusProfile::Cosine: profile = 0; break;
    case RadiusProfile::Constant: profile = 1; break;
    case RadiusProfile::PoleMerge: profile = 2; break;
  }
  program.set(uniformName + ".radius", static_cast<float>(params.radius));
  program.set(uniformName + ".halfHeight", static_cast<float>(params.halfHeight));
  program.set(uniformName + ".profile", profile);
  program.set(uniformName + ".poleMergeFrom", static_cast<float>(params.poleMergeFrom));
  program.set(uniformName + ".poleMergeTo", static_cast<float>(params.poleMergeTo));
}

}  // namespace sosvr::gles
