# Runs COMMAND with ARGS twice, writing OUTPUT_FLAG FILE each time, and fails unless both files are identical:
# the same seed must give the same numbers.
foreach(run 1 2)
  execute_process(COMMAND ${EMULATOR} ${COMMAND} ${ARGS} ${OUTPUT_FLAG} ${OUT_DIR}/run${run}.json RESULT_VARIABLE code OUTPUT_QUIET)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "run ${run} exited ${code}")
  endif()
endforeach()
file(READ ${OUT_DIR}/run1.json first)
file(READ ${OUT_DIR}/run2.json second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "two runs with the same seed differ:\n${first}\n---\n${second}")
endif()
