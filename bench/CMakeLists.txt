add_executable(bench_geometry bench_geometry.cpp)
target_link_libraries(bench_geometry PRIVATE sos_core benchmark::benchmark sosvr_warnings)

add_executable(bench_tracer bench_tracer.cpp)
target_link_libraries(bench_tracer PRIVATE sos_core benchmark::benchmark sosvr_warnings)

add_executable(bench_renderer bench_renderer.cpp)
target_link_libraries(bench_renderer PRIVATE sos_core sos_platform sos_gles benchmark::benchmark sosvr_warnings)

add_executable(bench_metrics bench_metrics.cpp)
target_link_libraries(bench_metrics PRIVATE sos_core benchmark::benchmark sosvr_warnings)
