# A moving scene through the command line: `make-scene --frames 2 --fps 1` writes two frames of `study` one second
# apart, with ground truth per frame; `eval --sos` scores each frame against its own truth (JSON: a row per frame,
# overall.frames), and clearly worse against the other frame's (the truth follows the motion); the video encoding
# of the sequence carries the truth along and scores as the images do; `render --frame K --gt` traces frame K's
# truth; a frame's missing truth is named.
set(dir ${OUT_DIR}/moving_sequence)
file(REMOVE_RECURSE ${dir})
file(MAKE_DIRECTORY ${dir})
include(${CMAKE_CURRENT_LIST_DIR}/run_sosvr.cmake)

# A number of decibels as whole hundredths (CMake's math is integer only).
function(centi_db value name)
  string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9]).*$" "\\1\\2" centi "${value}")
  set(${name} ${centi} PARENT_SCOPE)
endfunction()

run(0 make-scene --scene study --frames 2 --fps 1 --size 256x128 --samples 1 --depth-encoding inverse_u16 --gt-random 3
    --gt-size 64x64 --out ${dir}/seq)
expect("${out}" "2 frames at 1 fps, the scene moving, 3 ground-truth views 64x64 per frame")
foreach(k 00000 00001)
  if(NOT EXISTS ${dir}/seq/ground_truth/${k}/poses.csv OR NOT EXISTS ${dir}/seq/top_left_${k}.png)
    message(FATAL_ERROR "make-scene --frames 2 wrote no frame ${k} or no ground truth for it")
  endif()
endforeach()

run(0 eval --sos ${dir}/seq --json ${dir}/matched.json)
expect("${out}" "frame 1 ")
file(READ ${dir}/matched.json json)
string(JSON frames GET "${json}" overall frames)
string(JSON views GET "${json}" overall viewpoints)
string(JSON rows LENGTH "${json}" frames)
string(JSON second GET "${json}" frames 1 frame)
string(JSON matched GET "${json}" overall psnr_mean)
if(NOT frames EQUAL 2 OR NOT views EQUAL 6 OR NOT rows EQUAL 2 OR NOT second EQUAL 1)
  message(FATAL_ERROR "eval of a two-frame sequence: ${json}")
endif()

# Each frame against the other's truth: measured 12.4 dB against 16.0 (a second of motion moves the cubes by
# centimetres, degrees at 1-4 m); 1.5 dB apart at least.
file(COPY ${dir}/seq/ DESTINATION ${dir}/swapped)
file(RENAME ${dir}/swapped/ground_truth/00000 ${dir}/swapped/ground_truth/first)
file(RENAME ${dir}/swapped/ground_truth/00001 ${dir}/swapped/ground_truth/00000)
file(RENAME ${dir}/swapped/ground_truth/first ${dir}/swapped/ground_truth/00001)
run(0 eval --sos ${dir}/swapped --json ${dir}/swapped.json)
file(READ ${dir}/swapped.json json)
string(JSON swapped GET "${json}" overall psnr_mean)
centi_db(${matched} m)
centi_db(${swapped} s)
math(EXPR gap "${m} - ${s}")
if(gap LESS 150)
  message(FATAL_ERROR "each frame scored ${matched} dB against its own truth and ${swapped} dB against the other frame's")
endif()

# render --frame K --gt traces frame K's own scene: frame 1 scores as frame 0 does (16.69 against 16.71 dB measured;
# against the still scene's truth it would lose about 3.5 dB, as above).
foreach(k 0 1)
  run(0 render --sos ${dir}/seq --frame ${k} --gt --size 64x64 --eye left)
  string(REGEX MATCH "mean PSNR ([0-9.]+) dB" found "${out}")
  centi_db(${CMAKE_MATCH_1} render${k})
endforeach()
math(EXPR drift "${render0} - ${render1}")
if(drift GREATER 100 OR drift LESS -100)
  message(FATAL_ERROR "render --gt: frame 0 ${render0}, frame 1 ${render1} (hundredths of a dB)")
endif()

# Encoded (x264 at CRF 18, lossless depth): the truth travels with it, and the score stays within 0.5 dB (0.07 measured).
run(0 encode ${dir}/seq --out ${dir}/video --crf 18)
run(0 eval --sos ${dir}/video --json ${dir}/video.json)
file(READ ${dir}/video.json json)
string(JSON video GET "${json}" overall psnr_mean)
centi_db(${video} v)
math(EXPR loss "${m} - ${v}")
if(loss GREATER 50 OR loss LESS -50)
  message(FATAL_ERROR "the video sequence scored ${video} dB, the image sequence ${matched} dB")
endif()

# A frame whose truth is missing: named, before any rendering.
file(REMOVE_RECURSE ${dir}/swapped/ground_truth/00001)
run(1 eval --sos ${dir}/swapped)
expect("${err}" "swapped: no ground_truth/00001/ folder for frame 1")
