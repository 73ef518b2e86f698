# libFuzzer targets (issue 8): the scenario reader, the STL reader, the occupancy-map reader,
# the C API's owb_problem_create_from_json, and owb_solve on small generated scenarios. Only
# with clang and OWB_FUZZ=ON (configure preset `fuzz`, which also instruments the engine with
# -fsanitize=fuzzer-no-link,address,undefined).
# ctest label `fuzz`: each target runs for OWB_FUZZ_SECONDS on a corpus seeded, at configure
# time, from scenarios/, tests/data/broken/ and the test data (copied into the build tree, not
# kept in git). The longer run is documented in docs/reliability.md.
option(OWB_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT OWB_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OWB_FUZZ needs clang (libFuzzer); use the `fuzz` configure preset")
endif()
set(OWB_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")

set(src ${PROJECT_SOURCE_DIR})
set(seed_root ${CMAKE_CURRENT_BINARY_DIR}/seeds)

# owb_add_fuzzer(<name> SOURCES <files...> SEEDS <globs...>)
function(owb_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;SEEDS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE owb_warnings)
  target_compile_definitions(${name} PRIVATE OWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Seeds: one flat folder per target, files renamed <parent>_<name> so that equal names from
  # different cases do not collide.
  set(seed_dir ${seed_root}/${name})
  file(REMOVE_RECURSE ${seed_dir})
  file(MAKE_DIRECTORY ${seed_dir})
  # Every input a fuzzer found (tests/data/fuzz_regressions/<target>*/) is replayed first.
  foreach(pattern ${F_SEEDS} ${PROJECT_SOURCE_DIR}/tests/data/fuzz_regressions/${name}*/*)
    file(GLOB files ${pattern})
    foreach(f ${files})
      get_filename_component(parent ${f} DIRECTORY)
      get_filename_component(parent ${parent} NAME)
      get_filename_component(base ${f} NAME)
      file(COPY_FILE ${f} ${seed_dir}/${parent}_${base})
    endforeach()
  endforeach()
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME fuzz.${name}
    COMMAND ${name} -max_total_time=${OWB_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 ${corpus} ${seed_dir})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

owb_add_fuzzer(fuzz_scenario_json SOURCES fuzz_scenario_json.cpp
  SEEDS ${src}/scenarios/*/scenario.json ${src}/tests/data/broken/*/scenario.json
        ${src}/tests/io/data/*/*.json)
target_link_libraries(fuzz_scenario_json PRIVATE owb_engine)

owb_add_fuzzer(fuzz_stl SOURCES fuzz_stl.cpp
  SEEDS ${src}/scenarios/*/*.stl ${src}/tests/data/broken/*/*.stl ${src}/tests/io/data/*/*.stl)
target_link_libraries(fuzz_stl PRIVATE owb_engine)

owb_add_fuzzer(fuzz_occupancy_map SOURCES fuzz_occupancy_map.cpp
  SEEDS ${src}/tests/data/broken/*/map.pgm ${src}/tests/data/broken/*/map.yaml
        ${src}/tests/io/data/*/*.pgm ${src}/tests/io/data/*/*.yaml)
target_link_libraries(fuzz_occupancy_map PRIVATE owb_engine)

# The C API sources are compiled into the fuzzer rather than linking liboptiwb: clang links the
# sanitizer runtimes into executables only, and the library is linked with --no-undefined.
owb_add_fuzzer(fuzz_capi_json SOURCES fuzz_capi_json.cpp
  ${src}/engine/src/capi/capi_core.cpp ${src}/engine/src/capi/capi_result.cpp
  SEEDS ${src}/scenarios/*/scenario.json ${src}/tests/data/broken/*/scenario.json)
target_include_directories(fuzz_capi_json PRIVATE ${src}/engine/include)
target_compile_definitions(fuzz_capi_json PRIVATE OWB_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(fuzz_capi_json PRIVATE owb_engine)

# owb_solve on small scenarios the bytes describe (a plan per input: a few executions a second).
# FuzzedDataProvider turns any bytes, the empty input included, into a scenario.
owb_add_fuzzer(fuzz_capi_solve SOURCES fuzz_capi_solve.cpp
  ${src}/engine/src/capi/capi_core.cpp ${src}/engine/src/capi/capi_result.cpp)
target_include_directories(fuzz_capi_solve PRIVATE ${src}/engine/include)
target_compile_definitions(fuzz_capi_solve PRIVATE OWB_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(fuzz_capi_solve PRIVATE owb_engine nlohmann_json::nlohmann_json)
# A starting corpus of byte strings (the same ones on every configure): without it libFuzzer starts
# from the empty input, whose scenario takes every option's first value, and grows its inputs a
# few bytes at a time.
foreach(i RANGE 1 20)
  string(RANDOM LENGTH 240 RANDOM_SEED ${i} bytes)
  file(WRITE ${seed_root}/fuzz_capi_solve/random_${i} "${bytes}")
endforeach()
