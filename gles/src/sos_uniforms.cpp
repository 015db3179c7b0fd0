#include "sosvr/gles/sos_uniforms.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/gles/gpu_dataset.hpp"

namespace sosvr::gles {

SosGeometryUniforms::SosGeometryUniforms(const Program& program, const std::string& name)
    : radius_(program, name + ".radius"),
      halfHeight_(program, name + ".halfHeight"),
      poleMergeFrom_(program, name + ".poleMergeFrom"),
      poleMergeTo_(program, name + ".poleMergeTo") {}

void SosGeometryUniforms::set(const SosParams& params) const {
  radius_.set(static_cast<float>(params.radius));
  halfHeight_.set(static_cast<float>(params.halfHeight));
  poleMergeFrom_.set(static_cast<float>(params.poleMergeFrom));
  poleMergeTo_.set(static_cast<float>(params.poleMergeTo));
}

std::string sosProfileDefine(RadiusProfile profile) {
  switch (profile) {
    case RadiusProfile::Cosine: return "SOS_PROFILE kSosProfileCosine";
    case RadiusProfile::Constant: return "SOS_PROFILE kSosProfileConstant";
    case RadiusProfile::PoleMerge: return "SOS_PROFILE kSosProfilePoleMerge";
  }
  throw std::invalid_argument("unknown radius profile");
}

std::vector<std::string> datasetDefines(const GpuSosDataset& dataset) {
  std::vector<std::string> out{sosProfileDefine(dataset.params().profile)};
  if (dataset.depthFormat() == GpuDepthFormat::InverseU16) out.emplace_back("DEPTH_U16");
  return out;
}

void DepthDecodingUniform::set(const GpuSosDataset& dataset) const {
  if (dataset.depthFormat() == GpuDepthFormat::InverseU16)
    inverseDepth_.set(glm::vec2(static_cast<float>(dataset.inverseScale()), static_cast<float>(dataset.inverseOffset())));
}

glm::vec4 fovTangents(const Fov& fov) {
  return {static_cast<float>(std::tan(fov.angleLeft)), static_cast<float>(std::tan(fov.angleRight)),
          static_cast<float>(std::tan(fov.angleUp)), static_cast<float>(std::tan(fov.angleDown))};
}

void EyeRayUniforms::set(const EyeCamera& eye) const {
  eyeToWorld_.set(glm::mat3(glm::mat3_cast(glm::quat(eye.pose.orientation))));
  tangents_.set(fovTangents(eye.fov));
  size_.set(glm::vec2(eye.width, eye.height));
}

}  // namespace sosvr::gles
