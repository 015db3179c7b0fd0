# `sosvr analyze` (COMMAND) on content without a built-in scene, and its quality reference against true ground truth.
# FIXTURE is the room dataset with two stored ground-truth views (make-scene --gt-random 2); the test copies it and
# takes "scene" out of sos.json, as another tool's dataset would be:
#   - with ground_truth/ it scores against the stored views (all of them, at their own 32x24) and names a setting
#     within the loss;
#   - without, it scores against the quality preset's render and says so;
#   - on a sequence with a ground_truth/NNNNN/ per frame (three frames, the scene's name removed), every frame is
#     scored against its own views and a setting's loss is its worst frame's;
#   - on a room it traces itself (256x128, 40x40 eyes, 2 views), the choice made against the quality reference loses
#     at most --max-loss + 0.2 dB against the traced truth (measured: the quality reference picked half targets, 1.3x
#     the default's speed, which loses 0.002 dB against the truth; the truth picked a 10.9x setting that loses 0.08:
#     the reference is the stricter judge, since settings differ from a render of the same samples by less than from
#     the scene).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/json_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
file(COPY ${FIXTURE}/ DESTINATION ${WORK_DIR}/stored)
file(READ ${WORK_DIR}/stored/sos.json manifest)
string(JSON manifest REMOVE "${manifest}" scene)
file(WRITE ${WORK_DIR}/stored/sos.json "${manifest}")
file(COPY ${WORK_DIR}/stored/ DESTINATION ${WORK_DIR}/none)
file(REMOVE_RECURSE ${WORK_DIR}/none/ground_truth)

run_json_command(stored_run ${WORK_DIR}/stored.json ${COMMAND} analyze --sos ${WORK_DIR}/stored --size 32x32 --views 4 --json ${WORK_DIR}/stored.json)
json_get(kind "${stored_run}" reference)
json_get(views "${stored_run}" views)
json_get(loss "${stored_run}" cheapest loss_db)
json_get(max_loss "${stored_run}" max_loss_db)
expect(kind STREQUAL "stored" "a dataset with ground_truth/ and no scene was scored against '${kind}'")
expect(views EQUAL 2 "${views} views scored: the dataset stores 2")
expect(NOT loss GREATER max_loss "the stored-truth choice loses ${loss} dB, over ${max_loss}")
expect(stored_run_printed MATCHES "2 of the stored ground-truth views [(]ground_truth/[)], each at its own pose, 32x24"
       "analyze did not say it scored the stored views at their size")

run_json_command(none_run ${WORK_DIR}/none.json ${COMMAND} analyze --sos ${WORK_DIR}/none --size 32x32 --views 2 --json ${WORK_DIR}/none.json)
json_get(kind "${none_run}" reference)
expect(kind STREQUAL "quality" "a dataset with no truth was scored against '${kind}'")
expect(none_run_printed MATCHES "against the quality preset's render: the losses are against the renderer's best, not against the scene [(]the dataset has no built-in scene and no ground_truth/[)]"
       "analyze did not say its losses are against the quality reference")

run_command(made ${COMMAND} make-scene --scene room --out ${WORK_DIR}/sequence --size 64x32 --samples 1 --frames 3 --fps 30
            --gt-random 2 --gt-size 32x24)
file(READ ${WORK_DIR}/sequence/sos.json manifest)
string(JSON manifest REMOVE "${manifest}" scene)
string(JSON manifest REMOVE "${manifest}" sequence scene_moves)  # a moving scene needs its name
file(WRITE ${WORK_DIR}/sequence/sos.json "${manifest}")
run_json_command(sequence_run ${WORK_DIR}/sequence.json ${COMMAND} analyze --sos ${WORK_DIR}/sequence --size 32x32 --json ${WORK_DIR}/sequence.json)
json_get(kind "${sequence_run}" reference)
json_query(frame_count LENGTH "${sequence_run}" frames)
json_get(pick "${sequence_run}" cheapest name)
json_get(pick_loss "${sequence_run}" cheapest loss_db)
expect(kind STREQUAL "stored" "the sequence was scored against '${kind}'")
expect(frame_count EQUAL 3 "${frame_count} frames analyzed of 3 (--frames 3)")
expect(sequence_run_printed MATCHES "frames 0 1 2 of 3, each against its own reference" "analyze did not name the frames it analyzed")
set(seen FALSE)
foreach(f 0 1 2)
  json_indices(indices "${sequence_run}" frames ${f} points)
  foreach(i IN LISTS indices)
    json_get(name "${sequence_run}" frames ${f} points ${i} name)
    if(name STREQUAL pick)
      json_get(loss "${sequence_run}" frames ${f} points ${i} loss_db)
      if(NOT seen OR loss GREATER worst)
        set(worst ${loss})
      endif()
      set(seen TRUE)
    endif()
  endforeach()
endforeach()
expect(seen "the pick '${pick}' is in no frame's points")
if(seen)
  expect_near(${worst} ${pick_loss} 0.000002 "the pick '${pick}' loses ${pick_loss} dB overall, its worst frame ${worst}")
  expect(NOT pick_loss GREATER 0.5 "the pick '${pick}' loses ${pick_loss} dB in its worst frame, over the 0.5 allowed")
endif()

run_command(made ${COMMAND} make-scene --scene room --out ${WORK_DIR}/room --size 256x128 --samples 1)
foreach(reference scene quality)
  run_json_command(${reference}_run ${WORK_DIR}/${reference}.json ${COMMAND} analyze --sos ${WORK_DIR}/room --size 40x40 --views 2
                   --reference ${reference} --json ${WORK_DIR}/${reference}.json)
endforeach()
json_get(pick "${quality_run}" cheapest name)
json_get(max_loss "${scene_run}" max_loss_db)
json_indices(indices "${scene_run}" points)
set(found FALSE)
foreach(i IN LISTS indices)
  json_get(name "${scene_run}" points ${i} name)
  if(name STREQUAL pick)
    set(found TRUE)
    json_get(true_loss "${scene_run}" points ${i} loss_db)
  endif()
endforeach()
expect(found "the quality reference's pick '${pick}' is not among the points scored against truth")
if(found)
  if(true_loss MATCHES "^-")
    set(true_loss 0)  # better than the default against truth: within any loss
  endif()
  to_micro(max_micro ${max_loss})
  to_micro(loss_micro ${true_loss})
  math(EXPR over "${loss_micro} - ${max_micro} - 200000")
  expect(NOT over GREATER 0 "the quality reference picked '${pick}', which loses ${true_loss} dB against truth: over --max-loss ${max_loss} + 0.2")
endif()
