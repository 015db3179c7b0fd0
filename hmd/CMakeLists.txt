# The HMD layer: HID transport (hidapi, capture replay, recording), drivers (pure packet parsers + device sessions),
# fusion, prediction, neck model, pose sources, distortion meshes and usbmon capture import. Uses core, hidapi, libusb
# and zlib; never GL.
set(SOSVR_HIDAPI_BACKEND "hidraw" CACHE STRING "hidapi backend: hidraw (Linux default) or libusb (no /dev/hidraw, e.g. Android)")
set_property(CACHE SOSVR_HIDAPI_BACKEND PROPERTY STRINGS hidraw libusb)
if(NOT SOSVR_HIDAPI_BACKEND MATCHES "^(hidraw|libusb)$")
  message(FATAL_ERROR "SOSVR_HIDAPI_BACKEND must be hidraw or libusb, not '${SOSVR_HIDAPI_BACKEND}'")
endif()
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-${SOSVR_HIDAPI_BACKEND})
# zlib (zlib1g-dev): the Vive configuration is a zlib stream and usbmon captures usually come gzip-compressed.
find_package(ZLIB REQUIRED)

add_library(sos_hmd STATIC
  src/capture_file.cpp
  src/device_clock.cpp
  src/device_session.cpp
  src/distortion_mesh.cpp
  src/drivers.cpp
  src/rift_driver.cpp
  src/tracker_driver.cpp
  src/vive_driver.cpp
  src/fault_transport.cpp
  src/hid_transport.cpp
  src/hidapi_transport.cpp
  src/hmd_pose_source.cpp
  src/imu_fusion.cpp
  src/inflate.cpp
  src/lens_model.cpp
  src/pose_sources.cpp
  src/recording_transport.cpp
  src/replay_transport.cpp
  src/report_json.cpp
  src/sample_statistics.cpp
  src/rift_packet.cpp
  src/tracker_packet.cpp
  src/usb_hotplug.cpp
  src/usbmon_capture.cpp
  src/usbmon_import.cpp
  src/viewer_profile.cpp
  src/vive_config.cpp
  src/vive_packet.cpp
  src/vive_scales.cpp)
add_library(sosvr::hmd ALIAS sos_hmd)
target_include_directories(sos_hmd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(sos_hmd PRIVATE SOSVR_HIDAPI_BACKEND_NAME="hidapi-${SOSVR_HIDAPI_BACKEND}")
target_link_libraries(sos_hmd
  PUBLIC sos_core glm::glm
  PRIVATE sosvr_warnings PkgConfig::HIDAPI PkgConfig::LIBUSB ZLIB::ZLIB nlohmann_json::nlohmann_json Threads::Threads)
