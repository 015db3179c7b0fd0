add_executable(sosvr
  sosvr/main.cpp
  sosvr/probe_command.cpp)
target_link_libraries(sosvr PRIVATE sos_core sos_platform sos_gles sos_hmd CLI11::CLI11 sosvr_warnings)
