# run(EXPECTED_CODE ARGS...) and expect(TEXT REGEX), shared by the CLI scripts that run several commands.
#
# run(EXPECTED_CODE ARGS...): runs sosvr (under the emulator, if any) with ARGS, fails the test unless it exits
# EXPECTED_CODE, and leaves its stdout and stderr in `out` and `err`.
function(run expected_code)
  execute_process(COMMAND ${EMULATOR} ${COMMAND} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL expected_code)
    message(FATAL_ERROR "sosvr ${ARGN}: exit code ${code}, expected ${expected_code}\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# expect(TEXT REGEX): fails the test unless TEXT (a command's `out` or `err`) matches REGEX.
function(expect text regex)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "expected /${regex}/ in:\n${text}")
  endif()
endfunction()
