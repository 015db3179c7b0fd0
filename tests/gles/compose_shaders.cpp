// Writes every embedded .vert/.frag, composed exactly as the renderer hands it to the driver, into a folder, so that
// glslangValidator can check it offline as GLSL ES 3.00 (tests/gles/validate_shaders.cmake).
#include <cstdio>
#include <fstream>
#include <string>

#include "sosvr/gles/shader_sources.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: compose_shaders OUTPUT_DIR\n");
    return 2;
  }
  int written = 0;
  for (const auto& shader : sosvr::gles::embeddedShaders()) {
    const std::string name(shader.name);
    if (!name.ends_with(".vert") && !name.ends_with(".frag")) continue;  // includes are checked through their users
    const std::string path = std::string(argv[1]) + "/" + name;
    std::ofstream out(path, std::ios::binary);
    out << sosvr::gles::composeShader(name);
    if (!out) {
      std::fprintf(stderr, "compose_shaders: cannot write %s\n", path.c_str());
      return 1;
    }
    ++written;
  }
  std::printf("%d shaders\n", written);
  return written > 0 ? 0 : 1;
}
