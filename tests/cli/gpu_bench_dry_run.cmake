# scripts/gpu-bench.sh dry-run on this machine's Mesa (small sizes, SCRIPT run with BUILD_DIR): it lists the EGL
# devices into its log and writes one JSON per size, each naming its renderer and size, with the bench's runs.
include(${CMAKE_CURRENT_LIST_DIR}/json_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run_command(printed ${CMAKE_COMMAND} -E env OUT=${WORK_DIR}/out "SOSVR_GPU_BENCH_SIZES=16x24 24x16"
            "SOSVR_GPU_BENCH_ARGS=--sos-size 64x32 --repeats 1 --quick" SOSVR_GPU_BENCH_LIMIT=300 sh ${SCRIPT} ${BUILD_DIR})
file(READ ${WORK_DIR}/out/gpu-bench.log log)
expect(log MATCHES "EGL device 0: " "the log lists no EGL device")
foreach(size 16x24 24x16)
  file(READ ${WORK_DIR}/out/bench-gl-${size}.json json)
  json_get(written "${json}" sizes 0 size)
  json_get(renderer "${json}" gl_renderer)
  json_query(runs LENGTH "${json}" sizes 0 runs)
  expect(written STREQUAL size "bench-gl-${size}.json holds the size ${written}")
  expect(renderer MATCHES "llvmpipe|softpipe" "bench-gl-${size}.json: renderer '${renderer}'")
  expect(runs GREATER 3 "bench-gl-${size}.json has ${runs} runs")
endforeach()
