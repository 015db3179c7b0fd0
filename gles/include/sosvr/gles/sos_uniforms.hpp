#pragma once
// Uploads core's SOS parameters into a `SosGeometry` uniform of sos_geometry.glsl.
#include <string>

#include "sosvr/core/sos_mapping.hpp"
#include "sosvr/core/sos_params.hpp"
#include "sosvr/gles/program.hpp"

namespace sosvr::gles {

/// Sets `<uniformName>.radius` … `.poleMergeTo` on the program in use.
void setSosGeometry(const Program& program, const std::string& uniformName, const SosParams& params);

/// The GLSL `vec2 panorama` of a panorama: (eye, plane).
inline glm::vec2 panoramaVector(PanoramaId id) { return {static_cast<float>(id.eye), static_cast<float>(id.plane)}; }

}  // namespace sosvr::gles
