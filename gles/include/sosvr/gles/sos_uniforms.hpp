#pragma once
// Uniforms that several programs share: core's SOS parameters as a `SosGeometry` (sos_geometry.glsl), the dataset's
// depth decoding (depth_decoding.glsl), and an eye's camera for eyeRay() (eye_ray.glsl).
#include <string>
#include <vector>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/geometry/sos_params.hpp"
#include "sosvr/gles/program.hpp"

namespace sosvr::gles {

class GpuSosDataset;

/// `<name>.radius` … `.poleMergeTo` of a program (the profile is compiled in: sosProfileDefine).
class SosGeometryUniforms {
 public:
  SosGeometryUniforms() = default;
  SosGeometryUniforms(const Program& program, const std::string& name);
  void set(const SosParams& params) const;

 private:
  Uniform<float> radius_, halfHeight_, poleMergeFrom_, poleMergeTo_;
};

/// The shader define that compiles a radius profile's maps into sos_geometry.glsl ("SOS_PROFILE kSosProfile…").
std::string sosProfileDefine(RadiusProfile profile);

/// What every program that reads a dataset is compiled with: its radius profile and, for 16-bit inverse depth,
/// DEPTH_U16 (depth_decoding.glsl).
std::vector<std::string> datasetDefines(const GpuSosDataset& dataset);

/// `uInverseDepth` where the dataset stores 16-bit inverse depth (set from the dataset's scale and offset).
class DepthDecodingUniform {
 public:
  DepthDecodingUniform() = default;
  explicit DepthDecodingUniform(const Program& program) : inverseDepth_(program, "uInverseDepth") {}
  void set(const GpuSosDataset& dataset) const;

 private:
  Uniform<glm::vec2> inverseDepth_;
};

/// An eye camera for eyeRay(): `uEyeToWorld`, `uTangents`, `uSize`.
class EyeRayUniforms {
 public:
  EyeRayUniforms() = default;
  explicit EyeRayUniforms(const Program& program)
      : eyeToWorld_(program, "uEyeToWorld"), tangents_(program, "uTangents"), size_(program, "uSize") {}
  void set(const EyeCamera& eye) const;

 private:
  Uniform<glm::mat3> eyeToWorld_;
  Uniform<glm::vec4> tangents_;
  Uniform<glm::vec2> size_;
};

/// tan(left), tan(right), tan(up), tan(down) as the shaders take them.
glm::vec4 fovTangents(const Fov& fov);

/// The GLSL `vec2 panorama` of a panorama: (eye, plane).
inline glm::vec2 panoramaVector(PanoramaId id) { return {static_cast<float>(id.eye), static_cast<float>(id.plane)}; }

}  // namespace sosvr::gles
