# The HMD layer (HID transport, drivers, fusion, distortion meshes) arrives with its own issue; until then the target
# exists so that the dependency graph of DESIGN.md is in place: hmd uses core, hidapi and libusb, never GL.
add_library(sos_hmd INTERFACE)
add_library(sosvr::hmd ALIAS sos_hmd)
target_link_libraries(sos_hmd INTERFACE sos_core PkgConfig::HIDAPI PkgConfig::LIBUSB)
