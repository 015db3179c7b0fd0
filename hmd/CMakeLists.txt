# The HMD layer, by area (the same folders under include/sosvr/hmd/ and src/): transport (HID behind an interface:
# hidapi, capture files, their replay and recording, fault injection, hotplug, usbmon import, device sessions),
# drivers (one file per device, each with its pure packet parser; the Vive's configuration and scales; clocks),
# fusion (IMU fusion, prediction, the neck model, pose sources) and optics (lens models, viewer profiles, distortion
# meshes). Uses core, hidapi, libusb and zlib; never GL.
set(SOSVR_HIDAPI_BACKEND "hidraw" CACHE STRING "hidapi backend: hidraw (Linux default) or libusb (no /dev/hidraw, e.g. Android)")
set_property(CACHE SOSVR_HIDAPI_BACKEND PROPERTY STRINGS hidraw libusb)
if(NOT SOSVR_HIDAPI_BACKEND MATCHES "^(hidraw|libusb)$")
  message(FATAL_ERROR "SOSVR_HIDAPI_BACKEND must be hidraw or libusb, not '${SOSVR_HIDAPI_BACKEND}'")
endif()
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-${SOSVR_HIDAPI_BACKEND})
# zlib (zlib1g-dev): the Vive configuration is a zlib stream and usbmon captures usually come gzip-compressed.
find_package(ZLIB REQUIRED)

add_library(sos_hmd STATIC
  src/drivers/device_clock.cpp
  src/drivers/drivers.cpp
  src/drivers/report_json.cpp
  src/drivers/rift_driver.cpp
  src/drivers/rift_packet.cpp
  src/drivers/tracker_driver.cpp
  src/drivers/tracker_packet.cpp
  src/drivers/vive_config.cpp
  src/drivers/vive_driver.cpp
  src/drivers/vive_packet.cpp
  src/drivers/vive_scales.cpp
  src/drivers/watchman_driver.cpp
  src/drivers/watchman_packet.cpp
  src/fusion/hmd_pose_source.cpp
  src/fusion/imu_fusion.cpp
  src/fusion/pose_sources.cpp
  src/fusion/sample_statistics.cpp
  src/optics/distortion_mesh.cpp
  src/optics/lens_model.cpp
  src/optics/panel_truth.cpp
  src/optics/viewer_profile.cpp
  src/optics/visibility_mask.cpp
  src/transport/capture_file.cpp
  src/transport/device_session.cpp
  src/transport/fault_transport.cpp
  src/transport/hid_transport.cpp
  src/transport/hidapi_transport.cpp
  src/transport/inflate.cpp
  src/transport/recording_transport.cpp
  src/transport/replay_transport.cpp
  src/transport/usb_hotplug.cpp
  src/transport/usbmon_capture.cpp
  src/transport/usbmon_import.cpp)
add_library(sosvr::hmd ALIAS sos_hmd)
target_include_directories(sos_hmd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(sos_hmd PRIVATE SOSVR_HIDAPI_BACKEND_NAME="hidapi-${SOSVR_HIDAPI_BACKEND}")
target_link_libraries(sos_hmd
  PUBLIC sos_core glm::glm
  PRIVATE sosvr_warnings PkgConfig::HIDAPI PkgConfig::LIBUSB ZLIB::ZLIB nlohmann_json::nlohmann_json Threads::Threads)
