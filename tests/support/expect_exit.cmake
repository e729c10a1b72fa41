# Runs PROGRAM COMMAND --quick and fails unless it exits with EXPECTED_EXIT
# and its standard error contains EXPECTED_TEXT (a plain string).
execute_process(COMMAND "${PROGRAM}" "${COMMAND}" --quick
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT code EQUAL EXPECTED_EXIT)
  message(FATAL_ERROR "${PROGRAM} ${COMMAND}: exit ${code}, expected ${EXPECTED_EXIT}\n${err}")
endif()
string(FIND "${err}" "${EXPECTED_TEXT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${PROGRAM} ${COMMAND}: stderr lacks '${EXPECTED_TEXT}':\n${err}")
endif()
