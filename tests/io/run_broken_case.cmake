# Runs `optiwb check-scenario scenario.json` inside one folder of tests/data/broken and checks
# exit code 2 and that stderr is exactly the folder's expected.txt.
# Usage: cmake -DOPTIWB=<exe> -DCASE_DIR=<folder> -P run_broken_case.cmake
execute_process(COMMAND ${OPTIWB} check-scenario scenario.json
  WORKING_DIRECTORY ${CASE_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${CASE_DIR}/expected.txt expected)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit code ${rc}, expected 2\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err STREQUAL expected)
  message(FATAL_ERROR "stderr differs\n  got:      ${err}\n  expected: ${expected}")
endif()
