add_library(sos_platform STATIC
  src/egl_context.cpp
  src/egl_display.cpp
  src/egl_error.cpp)
add_library(sosvr::platform ALIAS sos_platform)
target_include_directories(sos_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sos_platform PUBLIC PkgConfig::EGL PRIVATE sosvr_warnings)
