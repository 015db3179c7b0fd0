# Driver probes: small EGL + GLES programs with no sosvr code (probe_gl.hpp), each showing one behaviour the
# specification fixes and some driver gets wrong (docs/portability.md). Each is also a GL test that holds the driver to
# what docs/portability.md says of it: right, or (softpipe) wrong in exactly the documented way, so that a Mesa that
# fixes or changes the bug makes the test fail and the page be updated.
# sosvr_add_driver_probe(NAME): NAME.cpp built as NAME_probe, checked by check_NAME.sh as the test driver.NAME.
function(sosvr_add_driver_probe name)
  add_executable(${name}_probe ${name}.cpp)
  target_link_libraries(${name}_probe PRIVATE PkgConfig::EGL PkgConfig::GLESV2 sosvr_warnings)
  if(SOSVR_BUILD_TESTS)
    add_test(NAME driver.${name} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_${name}.sh "${CMAKE_CROSSCOMPILING_EMULATOR}"
             $<TARGET_FILE:${name}_probe>)
    set_tests_properties(driver.${name} PROPERTIES LABELS gl TIMEOUT 300)
  endif()
endfunction()

sosvr_add_driver_probe(vertex_id)
sosvr_add_driver_probe(point_coverage)
sosvr_add_driver_probe(depth16_rounding)
