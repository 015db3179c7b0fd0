# `sosvr bench --profile P` (COMMAND): a headset row per setting, held to what render measures on the same panel. On a
# 128x64 room SOS with the CV1's optics at 432x240 and 48x56 eye buffers: four rows (the default and each preset);
# the default's panel PSNR is render --distort --gt's at the bench's head (the same path: measured 25.89 dB for both);
# it shades both whole eye buffers (the CV1's mesh samples all of them); a preset rendering smaller shades fewer.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/json_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run_command(made ${COMMAND} make-scene --scene room --out ${WORK_DIR}/sos --size 128x64)
run_json_command(bench ${WORK_DIR}/bench.json ${COMMAND} bench --sos ${WORK_DIR}/sos --size 48x56 --repeats 1
                 --profile ${PROFILE} --headsets-only --json ${WORK_DIR}/bench.json)
json_query(rows LENGTH "${bench}" headset)
expect(rows EQUAL 4 "bench --profile gave ${rows} headset rows, not the default and three presets")
set(names "")
foreach(i RANGE 3)
  json_get(name "${bench}" headset ${i} preset)
  json_get(ratio "${bench}" headset ${i} frame_over_floor)
  json_get(projection "${bench}" headset ${i} projection)
  list(APPEND names ${name})
  expect(ratio GREATER 0 "headset row ${name}: frame_over_floor ${ratio}")
  expect(projection STREQUAL "rectilinear" "headset row ${name}: projection ${projection}")
endforeach()
string(REPLACE ";" "," names "${names}")  # expect() takes its arguments as a list
expect(names STREQUAL "default,quality,balanced,fast" "the headset rows are ${names}")
json_get(default_pixels "${bench}" headset 0 eye_pixels)
json_get(fast_pixels "${bench}" headset 3 eye_pixels)
math(EXPR whole "2 * 48 * 56")
expect(default_pixels EQUAL whole "the default shades ${default_pixels} eye pixels of a stereo frame, not both whole buffers (${whole})")
expect(fast_pixels LESS default_pixels "fast (a smaller eye scale) shades ${fast_pixels}, not fewer than the default's ${default_pixels}")

# Render's panel score at the bench's head (benchHead: (0.05, 0.02, -0.03), turned 0.3 rad about +y).
run_command(rendered ${COMMAND} render --sos ${WORK_DIR}/sos --size 48x56 --distort ${PROFILE} --gt --pose 0.05,0.02,-0.03,0,0.1494381,0,0.9887711)
string(REGEX MATCH "panel: PSNR ([0-9.]+) dB" found "${rendered}")
set(render_psnr "${CMAKE_MATCH_1}")
string(LENGTH "${render_psnr}" found_length)
expect(found_length GREATER 0 "render --distort --gt printed no panel PSNR")
json_get(bench_psnr "${bench}" headset 0 panel_psnr)
expect_near(${bench_psnr} ${render_psnr} 0.01 "bench's default panel PSNR ${bench_psnr} dB is not render's ${render_psnr} at the same head")
