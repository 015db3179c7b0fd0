// Writes every embedded .vert/.frag, composed exactly as the renderer hands it to the driver, into a folder, so that
// glslangValidator can check it offline as GLSL ES 3.00 (tests/gles/validate_shaders.cmake).
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "sosvr/gles/shader_sources.hpp"
#include "sosvr/gles/sos_uniforms.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: compose_shaders OUTPUT_DIR\n");
    return 2;
  }
  int written = 0;
  const std::string kCosine = sosvr::gles::sosProfileDefine(sosvr::RadiusProfile::Cosine);
  auto write = [&](const std::string& name, const std::vector<std::string>& defines, const std::string& tag) {
    const size_t dot = name.rfind('.');
    const std::string path = std::string(argv[1]) + "/" + name.substr(0, dot) + tag + name.substr(dot);
    std::ofstream out(path, std::ios::binary);
    out << sosvr::gles::composeShader(name, defines);
    if (!out) {
      std::fprintf(stderr, "compose_shaders: cannot write %s\n", path.c_str());
      return false;
    }
    ++written;
    return true;
  };
  for (const auto& shader : sosvr::gles::embeddedShaders()) {
    const std::string name(shader.name);
    if (!name.ends_with(".vert") && !name.ends_with(".frag")) continue;  // includes are checked through their users
    if (!write(name, {kCosine}, "")) return 1;
  }
  // Every radius profile's maps (sos_geometry.glsl compiles one).
  for (const sosvr::RadiusProfile profile : {sosvr::RadiusProfile::Constant, sosvr::RadiusProfile::PoleMerge}) {
    std::string tag = "_";
    tag += sosvr::radiusProfileName(profile);
    for (const char* name : {"splat.vert", "lookup_merge.frag", "geometry_check.frag"})
      if (!write(name, {sosvr::gles::sosProfileDefine(profile)}, tag)) return 1;
  }
  // The compiled-in variants the renderer builds (SosRenderer::mergeDefines, the closing and the first push).
  for (const char* hypotheses : {"1", "2", "4"})
    for (const char* filter : {"kFilterNearest", "kFilterBilinear", "kFilterBicubic"})
      for (const char* refine : {"0", "1"})
        for (const char* mergeClass : {"kClassFar", "kClassAll"})
          if (!write("lookup_merge.frag",
                     {kCosine, "DEPTH_U16", std::string("HYPOTHESES ") + hypotheses, std::string("FILTER ") + filter,
                      std::string("REFINE ") + refine, std::string("MERGE_CLASS ") + mergeClass},
                     std::string("_u16_h") + hypotheses + "_" + filter + "_r" + refine + "_" + mergeClass))
            return 1;
  if (!write("splat.vert", {kCosine, "DEPTH_U16"}, "_u16") || !write("splat.vert", {kCosine, "PACKED"}, "_packed") ||
      !write("splat.frag", {"PACKED"}, "_packed") || !write("close_reduce.frag", {"RADIUS 3", "BIN 1"}, "_r3b1") ||
      !write("close_reduce.frag", {"RADIUS 2", "BIN 2", "PACKED"}, "_r2b2_packed") ||
      !write("close_reduce.frag", {"RADIUS 0", "BIN 2"}, "_r0b2") || !write("hole_push.frag", {"FIRST"}, "_first"))
    return 1;
  std::printf("%d shaders\n", written);
  return written > 0 ? 0 : 1;
}
