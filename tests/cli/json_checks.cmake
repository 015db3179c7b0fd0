# Helpers for the CLI tests that hold a command's JSON to what it claims (include()d by those scripts). CMake compares
# numbers as doubles in if(LESS/GREATER/EQUAL), which is all these checks need.

# json_query(OUT GET|LENGTH|TYPE JSON KEY...): string(JSON)'s answer at the path, failing the test naming the path when
# it is missing. json_get(OUT JSON KEY...) is the value there.
function(json_query out mode json)
  string(JSON value ERROR_VARIABLE error ${mode} "${json}" ${ARGN})
  if(error)
    string(REPLACE ";" "." path "${ARGN}")
    message(FATAL_ERROR "the JSON has no ${path}: ${error}")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

function(json_get out json)
  json_query(value GET "${json}" ${ARGN})
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

# json_indices(OUT JSON KEY...): 0 to n-1 for the array at the path (an empty list for an empty array).
function(json_indices out json)
  json_query(count LENGTH "${json}" ${ARGN})
  set(indices "")
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      list(APPEND indices ${i})
    endforeach()
  endif()
  set(${out} "${indices}" PARENT_SCOPE)
endfunction()

# expect(CONDITION... MESSAGE): fails the test with MESSAGE (which must hold no ";") unless if(CONDITION) holds (a regular
# expression in CONDITION writes its literal brackets as [(] and [)]: a backslash escape is undone on the way). Every failure is reported
# (not only the first): cmake -P then exits non-zero when the script ends.
macro(expect)
  set(expect_args ${ARGN})
  list(POP_BACK expect_args expect_message)
  if(NOT (${expect_args}))
    message(SEND_ERROR "${expect_message}")
  endif()
endmacro()

# run_command(OUT_TEXT COMMAND...): runs the command (under EMULATOR when set), fails on a non-zero exit, and gives
# what it printed (stdout and stderr).
function(run_command out)
  execute_process(COMMAND ${EMULATOR} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "exit code ${code} from ${ARGN}\n${output}")
  endif()
  set(${out} "${output}" PARENT_SCOPE)
endfunction()

# run_json_command(OUT_JSON FILE COMMAND...): run_command, then reads FILE, which the command wrote. The printed text
# is in OUT_JSON_printed.
function(run_json_command out file)
  run_command(output ${ARGN})
  file(READ "${file}" json)
  set(${out} "${json}" PARENT_SCOPE)
  set(${out}_printed "${output}" PARENT_SCOPE)
endfunction()

# to_micro(OUT VALUE): a decimal number (as JSON writes it: 14.85, -0.0316, 2.1e-05) as an integer count of millionths
# (truncated), for the differences that if() cannot take; CMake's math() is integer only.
function(to_micro out value)
  if(NOT value MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?([eE]([-+]?[0-9]+))?$")
    message(FATAL_ERROR "to_micro: '${value}' is not a plain decimal number")
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(whole "${CMAKE_MATCH_2}")
  set(digits "${CMAKE_MATCH_2}${CMAKE_MATCH_4}")
  string(REPLACE "+" "" exponent "0${CMAKE_MATCH_6}")  # "0-5" reads as -5 below, "0" as none
  string(LENGTH "${whole}" whole_length)
  math(EXPR keep "${whole_length} + (${exponent}) + 6")  # the digits up to the millionths
  if(keep LESS_EQUAL 0)
    set(${out} 0 PARENT_SCOPE)
    return()
  endif()
  string(REPEAT "0" ${keep} zeros)
  string(SUBSTRING "${digits}${zeros}" 0 ${keep} kept)
  math(EXPR micro "${kept}")  # math() reads leading zeros as decimal digits
  set(${out} "${sign}${micro}" PARENT_SCOPE)
endfunction()

# expect_near(A B MAX MESSAGE): expect() that the decimal numbers A and B are less than MAX apart (a decimal too),
# compared in millionths.
function(expect_near a b max message)
  to_micro(a_micro ${a})
  to_micro(b_micro ${b})
  to_micro(max_micro ${max})
  math(EXPR off "${a_micro} - ${b_micro}")
  if(NOT (off GREATER -${max_micro} AND off LESS ${max_micro}))
    message(SEND_ERROR "${message}")
  endif()
endfunction()
