# ctest fixture: plans analog1_paper for the plot and replay tests. A result newer than both the
# optiwb binary and the scenario is reused (test.sh runs the browser tests in a second ctest).
# Exit 0 (optimal) and 4 (ddp_only: the checked DDP plan) are plans; anything else fails.
if(EXISTS ${RESULT} AND ${RESULT} IS_NEWER_THAN ${OPTIWB} AND ${RESULT} IS_NEWER_THAN ${SCENARIO})
  message(STATUS "reusing ${RESULT}")
  return()
endif()
file(REMOVE ${RESULT})
execute_process(COMMAND ${OPTIWB} plan ${SCENARIO} -o ${RESULT}.tmp --time-limit ${TIME_LIMIT} -q
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 AND NOT rc EQUAL 4)
  message(FATAL_ERROR "optiwb plan ${SCENARIO} exited with ${rc}")
endif()
file(RENAME ${RESULT}.tmp ${RESULT})
