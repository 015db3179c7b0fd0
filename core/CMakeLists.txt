add_library(sos_core STATIC
  src/eye_camera.cpp
  src/panorama_grid.cpp
  src/pose.cpp
  src/render_mode.cpp
  src/sos_mapping.cpp
  src/sos_params.cpp)
add_library(sosvr::core ALIAS sos_core)
target_include_directories(sos_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sos_core
  PUBLIC glm::glm
  PRIVATE sosvr_warnings PkgConfig::OIIO nlohmann_json::nlohmann_json Threads::Threads)
