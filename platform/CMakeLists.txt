# Windows need X11 and RandR (found at the top level); without them a window request fails with one line saying so.
if(SOSVR_HAVE_X11)
  set(SOSVR_WINDOW_SOURCE src/x11_window.cpp)
else()
  set(SOSVR_WINDOW_SOURCE src/x11_window_absent.cpp)
endif()
# OpenXR (the headset runtimes): the loader, optional; without it `sosvr xr` fails with one line saying so.
if(SOSVR_HAVE_OPENXR)
  set(SOSVR_XR_SOURCES src/xr/openxr_binding.cpp src/xr/openxr_error.cpp src/xr/openxr_instance.cpp src/xr/openxr_session.cpp
                       src/xr/openxr_swapchain.cpp)
endif()
add_library(sos_platform STATIC
  src/egl_context.cpp
  src/egl_devices.cpp
  src/egl_display.cpp
  src/egl_error.cpp
  src/headless_context.cpp
  src/window_context.cpp
  ${SOSVR_WINDOW_SOURCE}
  ${SOSVR_XR_SOURCES})
add_library(sosvr::platform ALIAS sos_platform)
target_include_directories(sos_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sos_platform PUBLIC PkgConfig::EGL PRIVATE sosvr_warnings)
if(SOSVR_HAVE_X11)
  target_link_libraries(sos_platform PRIVATE X11::X11 X11::Xrandr)
endif()
if(SOSVR_HAVE_OPENXR)
  target_link_libraries(sos_platform PUBLIC PkgConfig::OPENXR)
  target_compile_definitions(sos_platform PUBLIC SOSVR_HAVE_OPENXR=1)
endif()
