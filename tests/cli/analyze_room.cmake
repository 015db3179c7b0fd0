# `sosvr analyze` of the room dataset (ARGS, writing JSON_FILE), held to what it claims rather than its format: the
# room needs 6-DoF, the setting it picks is within the loss it allows and no setting within that loss is cheaper,
# each point's loss is against the paper default, the default's PSNR is the one measured here, and the choice runs:
# the command line it prints and `render --settings` of its JSON render with the knobs it measured.
include(${CMAKE_CURRENT_LIST_DIR}/json_checks.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run_json_command(json ${JSON_FILE} ${COMMAND} ${ARGS})

json_get(dof "${json}" degrees_of_freedom)
expect(dof EQUAL 6 "the room's parallax needs 6-DoF, analyze says ${dof}")
json_query(decisions LENGTH "${json}" decisions)
expect(decisions EQUAL 0 "the room (6-DoF, walls all round: no far field) gave ${decisions} things to skip")
json_get(max_loss "${json}" max_loss_db)
json_get(cheapest_name "${json}" cheapest name)
json_get(cheapest_loss "${json}" cheapest loss_db)
json_get(cheapest_ms "${json}" cheapest frame_ms)
expect(NOT cheapest_loss GREATER max_loss "the cheapest setting '${cheapest_name}' loses ${cheapest_loss} dB, over ${max_loss}")

json_get(first "${json}" points 0 name)
json_get(first_loss "${json}" points 0 loss_db)
json_get(default_psnr "${json}" points 0 psnr)
expect(first STREQUAL "default" "the first point is '${first}', not the paper default the losses are against")
expect(first_loss EQUAL 0 "the default's own loss is ${first_loss}")
# Measured: 27.10 dB on llvmpipe, 27.07 on softpipe (a 32x32 eye of the 64x32 fixture against the room traced there); the
# 0.6 dB margin is twenty times the two drivers' difference.
expect(default_psnr GREATER 26.5 "the default's PSNR is ${default_psnr} dB, measured 27.10")

json_indices(indices "${json}" points)
foreach(i IN LISTS indices)
  json_get(name "${json}" points ${i} name)
  json_get(loss "${json}" points ${i} loss_db)
  json_get(ms "${json}" points ${i} frame_ms)
  if(NOT loss GREATER max_loss)
    expect(NOT ms LESS cheapest_ms "'${name}' is within the loss (${loss} dB) at ${ms} ms, cheaper than the pick '${cheapest_name}' (${cheapest_ms} ms)")
  endif()
endforeach()

# What it recommends is runnable: the options it prints, and its JSON through --settings, give render its knobs.
string(REGEX MATCH "cheapest within [0-9.]+ dB of the paper default: [^\n]*dB: ([^\n]*)" line "${json_printed}")
set(described "${CMAKE_MATCH_1}")
string(REGEX MATCH "to render with it: sosvr render --sos [^ \n]+([^\n(]*)" line "${json_printed}")
string(STRIP "${CMAKE_MATCH_1}" options)
expect(NOT described STREQUAL "" "analyze printed no choice:\n${json_printed}")
list(FIND ARGS "--sos" at)
math(EXPR at "${at} + 1")
list(GET ARGS ${at} sos)
separate_arguments(option_list UNIX_COMMAND "${options}")
foreach(source "options;${option_list}" "settings;--settings;${JSON_FILE}")
  list(POP_FRONT source how)
  run_command(rendered ${COMMAND} render --sos ${sos} --size 16x16 --eye left ${source} --out ${WORK_DIR}/${how}.png)
  string(FIND "${rendered}" "${described}" found)
  string(REPLACE ";" "," shown "${rendered}")  # expect() takes its arguments as a list
  expect(found GREATER -1 "render with analyze's ${how} did not use its choice '${described}':\n${shown}")
endforeach()
