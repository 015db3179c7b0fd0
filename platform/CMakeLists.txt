# Windows need X11 and RandR (found at the top level); without them a window request fails with one line saying so.
if(SOSVR_HAVE_X11)
  set(SOSVR_WINDOW_SOURCE src/x11_window.cpp)
else()
  set(SOSVR_WINDOW_SOURCE src/x11_window_absent.cpp)
endif()
add_library(sos_platform STATIC
  src/egl_context.cpp
  src/egl_display.cpp
  src/egl_error.cpp
  src/headless_context.cpp
  src/window_context.cpp
  ${SOSVR_WINDOW_SOURCE})
add_library(sosvr::platform ALIAS sos_platform)
target_include_directories(sos_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sos_platform PUBLIC PkgConfig::EGL PRIVATE sosvr_warnings)
if(SOSVR_HAVE_X11)
  target_link_libraries(sos_platform PRIVATE X11::X11 X11::Xrandr)
endif()
