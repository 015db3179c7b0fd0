add_executable(bench_geometry bench_geometry.cpp)
target_link_libraries(bench_geometry PRIVATE sos_core benchmark::benchmark sosvr_warnings)

add_executable(bench_tracer bench_tracer.cpp)
target_link_libraries(bench_tracer PRIVATE sos_core benchmark::benchmark sosvr_warnings)
