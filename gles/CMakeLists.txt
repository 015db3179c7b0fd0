add_library(sos_gles STATIC
  src/buffer.cpp
  src/capabilities.cpp
  src/debug.cpp
  src/extensions.cpp
  src/framebuffer.cpp
  src/gl_error.cpp
  src/program.cpp
  src/query.cpp
  src/shader_sources.cpp
  src/sos_uniforms.cpp
  src/texture.cpp
  src/vertex_array.cpp)
add_library(sosvr::gles ALIAS sos_gles)
target_include_directories(sos_gles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sos_gles PUBLIC sos_core sos_platform PkgConfig::GLESV2 glm::glm PRIVATE sosvr_warnings)

# Every file here is also validated offline as GLSL ES 3.00 (see tests/).
set(SOSVR_SHADER_FILES
  shaders/fullscreen.vert
  shaders/geometry_check.frag
  shaders/sos_geometry.glsl
  CACHE INTERNAL "GLSL files of gles/shaders")
sosvr_embed_shaders(sos_gles FILES ${SOSVR_SHADER_FILES})
