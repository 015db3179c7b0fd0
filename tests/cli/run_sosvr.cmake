# run(EXPECTED_CODE ARGS...): runs sosvr (under the emulator, if any) with ARGS, fails the test unless it exits
# EXPECTED_CODE, and leaves its stdout and stderr in `out` and `err` (shared by the CLI scripts that run several
# commands).
function(run expected_code)
  execute_process(COMMAND ${EMULATOR} ${COMMAND} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL expected_code)
    message(FATAL_ERROR "sosvr ${ARGN}: exit code ${code}, expected ${expected_code}\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
