# The C API (issue 6): the header compiled as C, the run-time contract, the exported symbols, a
# consumer project against an install tree, the examples, and `optiwb plan` on top of the API.
# Every test links the shared library only, never the engine. Labels: capi, unit.
find_package(Threads REQUIRED)
find_package(Python3 COMPONENTS Interpreter)

set(OWB_CAPI_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${OWB_CAPI_TMP})
set(OWB_SCENARIOS ${PROJECT_SOURCE_DIR}/scenarios)
set(OWB_CAPI_LABELS capi unit)

add_executable(capi_c_test capi_c_test.c)
target_link_libraries(capi_c_test PRIVATE owb_capi m)
set_target_properties(capi_c_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)
target_compile_options(capi_c_test PRIVATE -Wall -Wextra -Wpedantic -Wconversion
  -Wstrict-prototypes -Wmissing-prototypes $<$<BOOL:${OWB_WERROR}>:-Werror>)
add_test(NAME capi_c_test COMMAND capi_c_test ${OWB_SCENARIOS} ${OWB_CAPI_TMP})

add_executable(capi_test capi_test.cpp)
target_link_libraries(capi_test PRIVATE owb_capi GTest::gtest_main Threads::Threads owb_warnings)
target_compile_definitions(capi_test PRIVATE OWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One ctest test for the suite: gtest_discover_tests cannot give its cases two labels.
add_test(NAME capi_test COMMAND capi_test)

# The C example, built as a user would (it includes optiwb.h only).
add_executable(capi_example_c ${PROJECT_SOURCE_DIR}/examples/c/plan.c)
target_link_libraries(capi_example_c PRIVATE owb_capi)
set_target_properties(capi_example_c PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
add_test(NAME capi_example_c
  COMMAND capi_example_c ${OWB_SCENARIOS}/straight_line/scenario.json 1)
set_tests_properties(capi_example_c PROPERTIES
  PASS_REGULAR_EXPRESSION "status (optimal|ddp_only)\ncost [0-9.]+ .*\nt +0\\.000  q")

add_test(NAME capi_consumer COMMAND ${CMAKE_COMMAND}
  -D BUILD_DIR=${PROJECT_BINARY_DIR}
  -D PREFIX=${CMAKE_CURRENT_BINARY_DIR}/install
  -D SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
  -D SCENARIO=${OWB_SCENARIOS}/straight_line/scenario.json
  -D GENERATOR=${CMAKE_GENERATOR}
  -D C_COMPILER=${CMAKE_C_COMPILER}
  "-D C_FLAGS=${CMAKE_C_FLAGS}"
  "-D LINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(capi_consumer PROPERTIES PASS_REGULAR_EXPRESSION
  "optiwb ${PROJECT_VERSION}: (optimal|ddp_only), [0-9]+ samples x 10 joints")

set(OWB_CAPI_TESTS capi_c_test capi_test capi_example_c capi_consumer)

# Under the sanitizer presets: TSan with tests/tsan.supp (TBB's joins are invisible to it); the
# Python scripts get the sanitizer runtime preloaded into the interpreter (python3 is not
# instrumented; ctypes loads an instrumented liboptiwb).
set(OWB_PYTHON_PRELOAD)
set(OWB_CAPI_ENV)
if(CMAKE_C_FLAGS MATCHES "-fsanitize=[a-z,]*address")
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE OWB_SANITIZER_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(OWB_CAPI_ENV "ASAN_OPTIONS=detect_leaks=0")  # the interpreter's own allocations
elseif(CMAKE_C_FLAGS MATCHES "-fsanitize=thread")
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libtsan.so
    OUTPUT_VARIABLE OWB_SANITIZER_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(OWB_CAPI_ENV "TSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/tsan.supp")
endif()
if(OWB_SANITIZER_RUNTIME)
  set(OWB_PYTHON_PRELOAD ${CMAKE_CURRENT_SOURCE_DIR}/run_preloaded.py ${OWB_SANITIZER_RUNTIME})
endif()

if(Python3_Interpreter_FOUND)
  add_test(NAME capi_symbols COMMAND Python3::Interpreter
    ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.py $<TARGET_FILE:owb_capi>
    ${PROJECT_SOURCE_DIR}/engine/include/optiwb.h)
  add_test(NAME capi_example_python COMMAND Python3::Interpreter ${OWB_PYTHON_PRELOAD}
    ${PROJECT_SOURCE_DIR}/examples/python/plan.py $<TARGET_FILE:owb_capi>
    ${OWB_SCENARIOS}/straight_line/scenario.json)
  set_tests_properties(capi_example_python PROPERTIES
    PASS_REGULAR_EXPRESSION "status (optimal|ddp_only) \\([0-9]+ progress calls, last 1\\)")
  if(OWB_CAPI_ENV)
    set_tests_properties(capi_example_python PROPERTIES ENVIRONMENT "${OWB_CAPI_ENV}")
  endif()
  add_test(NAME cli_plan_test COMMAND Python3::Interpreter
    ${CMAKE_CURRENT_SOURCE_DIR}/cli_plan_test.py $<TARGET_FILE:optiwb> ${OWB_SCENARIOS}
    ${OWB_CAPI_TMP})
  # The command from a moved install tree (its library, its assets).
  add_test(NAME cli_install_test COMMAND Python3::Interpreter
    ${CMAKE_CURRENT_SOURCE_DIR}/cli_install_test.py ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
    ${OWB_SCENARIOS} ${OWB_CAPI_TMP})
  list(APPEND OWB_CAPI_TESTS capi_symbols capi_example_python cli_plan_test cli_install_test)
endif()
if(CMAKE_C_FLAGS MATCHES "-fsanitize=thread")
  set_tests_properties(${OWB_CAPI_TESTS} PROPERTIES ENVIRONMENT "${OWB_CAPI_ENV}")
endif()
set_tests_properties(${OWB_CAPI_TESTS} PROPERTIES LABELS "${OWB_CAPI_LABELS}")
add_dependencies(capi_test optiwb)
