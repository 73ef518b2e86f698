find_package(GTest REQUIRED)
include(GoogleTest)

# Under the sanitizers the engine runs 3-20 times slower: the few wall-clock bounds and time
# limits of the tests (a stage must stop at its limit instead of running its whole budget; a
# fixture plan with a guard limit) are multiplied by OWB_TEST_TIME_SCALE there. It is 1 in every
# other build, where the tests check exactly what they always did.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*thread")
  set(OWB_TEST_TIME_SCALE 20)
elseif(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*address")
  set(OWB_TEST_TIME_SCALE 5)
else()
  set(OWB_TEST_TIME_SCALE 1)
endif()

# owb_add_test(<name> LABELS <labels...> SOURCES <files...>)
function(owb_add_test name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE owb_engine GTest::gtest_main owb_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    OWB_SHARED_DIR="${OWB_SHARED_DIR}" OWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

owb_add_test(kinematics_test LABELS unit SOURCES
  kernels/arm_fk_test.cpp
  kernels/arm_ik_test.cpp
  kernels/urdf_chain.cpp
)

owb_add_test(checker_test LABELS unit SOURCES
  check/check_geometry_test.cpp
  check/checker_test.cpp
  check/violation_phrase_test.cpp
)

owb_add_test(ddp_test LABELS unit SOURCES
  ddp/ddp_optimality_test.cpp
  ddp/relaxation_test.cpp
)

owb_add_test(smoothing_test LABELS unit SOURCES
  smoothing/bspline_test.cpp
  smoothing/restoration_stall_test.cpp
  smoothing/shadow_planes_test.cpp
  smoothing/smoothing_derivatives_test.cpp
  smoothing/smoothing_test.cpp
)
target_compile_definitions(smoothing_test PRIVATE OWB_TEST_TIME_SCALE=${OWB_TEST_TIME_SCALE})

owb_add_test(collision_test LABELS unit SOURCES
  collision/distance_test.cpp
  collision/collision_model_test.cpp
  collision/stl_reader_test.cpp
)
target_link_libraries(collision_test PRIVATE fcl)

owb_add_test(forbidden_test LABELS unit SOURCES
  forbidden/forbidden_map_test.cpp
)

owb_add_test(mesh_containment_test LABELS unit SOURCES
  robot/mesh_containment_test.cpp
  kernels/urdf_chain.cpp
)

add_subdirectory(io)

owb_add_test(binding_test LABELS scenario SOURCES
  ddp/constraint_binding_test.cpp
  ddp/golden_test.cpp
)
target_link_libraries(binding_test PRIVATE nlohmann_json::nlohmann_json)

owb_add_test(smoothing_scenario_test LABELS scenario SOURCES smoothing/smoothing_scenario_test.cpp)
target_link_libraries(smoothing_scenario_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(smoothing_scenario_test PRIVATE
  OWB_TEST_TIME_SCALE=${OWB_TEST_TIME_SCALE})

owb_add_test(sweep_cases_test LABELS scenario SOURCES smoothing/sweep_cases_test.cpp)
target_compile_definitions(sweep_cases_test PRIVATE OWB_TEST_TIME_SCALE=${OWB_TEST_TIME_SCALE})

owb_add_test(check_cli_test LABELS scenario SOURCES check/check_cli_test.cpp)
target_compile_definitions(check_cli_test PRIVATE OWB_OPTIWB="$<TARGET_FILE:optiwb>")
add_dependencies(check_cli_test optiwb)

# The second opinion of tools/sweep/independent_check.py (robot.md's kinematics and limits,
# no optiwb code) on two plans, and on copies with planted faults.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME independent_check
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check/independent_check_test.py
            $<TARGET_FILE:optiwb> ${PROJECT_SOURCE_DIR})
  set_tests_properties(independent_check PROPERTIES LABELS scenario)
endif()

add_subdirectory(capi)
add_subdirectory(viz)

add_subdirectory(reliability)
add_subdirectory(fuzz)

# Style: every tracked C/C++ source is clang-format clean (skipped where clang-format is
# missing). clang-tidy is the tidy preset's build (README, "Checks").
find_program(OWB_CLANG_FORMAT clang-format)
add_test(NAME style.clang_format
  COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${OWB_CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/style/clang_format_check.cmake)
set_tests_properties(style.clang_format PROPERTIES LABELS style SKIP_RETURN_CODE 77)
