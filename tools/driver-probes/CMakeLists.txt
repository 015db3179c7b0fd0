# Driver probes: small EGL + GLES programs with no sosvr code, each showing one behaviour the specification fixes
# and some driver gets wrong (docs/portability.md). Each is also a GL test that holds the driver to what
# docs/portability.md says of it: right, or (softpipe) wrong in exactly the documented way, so that a Mesa that fixes
# or changes the bug makes the test fail and the page be updated.
add_executable(vertex_id_probe vertex_id.cpp)
target_link_libraries(vertex_id_probe PRIVATE PkgConfig::EGL PkgConfig::GLESV2 sosvr_warnings)
if(SOSVR_BUILD_TESTS)
  add_test(NAME driver.vertex_id COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_vertex_id.sh "${CMAKE_CROSSCOMPILING_EMULATOR}"
           $<TARGET_FILE:vertex_id_probe>)
  set_tests_properties(driver.vertex_id PROPERTIES LABELS gl TIMEOUT 300)
endif()

add_executable(point_coverage_probe point_coverage.cpp)
target_link_libraries(point_coverage_probe PRIVATE PkgConfig::EGL PkgConfig::GLESV2 sosvr_warnings)
if(SOSVR_BUILD_TESTS)
  add_test(NAME driver.point_coverage COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_point_coverage.sh "${CMAKE_CROSSCOMPILING_EMULATOR}"
           $<TARGET_FILE:point_coverage_probe>)
  set_tests_properties(driver.point_coverage PROPERTIES LABELS gl TIMEOUT 300)
endif()
