# Pictures, replay page and ROS export (issue 7, docs/viz.md).
find_package(urdfdom REQUIRED)  # Debian liburdfdom-dev: parses the exported URDF back

owb_add_test(viz_test LABELS unit SOURCES viz_test.cpp ${PROJECT_SOURCE_DIR}/tests/kernels/urdf_chain.cpp)
target_include_directories(viz_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(viz_test PRIVATE owb_viz urdfdom::urdfdom_model)

set(OWB_VIZ_RESULT ${CMAKE_CURRENT_BINARY_DIR}/analog1_paper.result.json)
function(owb_viz_cli_test name labels)
  add_executable(${name} ${name}.cpp ${PROJECT_SOURCE_DIR}/tests/kernels/urdf_chain.cpp)
  target_link_libraries(${name} PRIVATE owb_viz GTest::gtest_main owb_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE OWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OWB_OPTIWB="$<TARGET_FILE:optiwb>" OWB_VIZ_RESULT="${OWB_VIZ_RESULT}"
    OWB_VIZ_WORK="${CMAKE_CURRENT_BINARY_DIR}/${name}.out")
  add_dependencies(${name} optiwb)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${labels}" FIXTURES_REQUIRED owb_viz_analog1)
endfunction()

# Under ThreadSanitizer the analog1_paper fixture and the figures drawn from it are left out: the
# fixture plans analog1_paper at the paper lattice (DDP + a 500-iteration smoothing round), which
# under TSan on the loaded 2-core machine did not finish even its DDP within the scaled 600 s
# limit (exit 5, 660 s), and the figures are drawn by Python, where TSan finds nothing. The DDP
# and smoothing with 2 threads run under TSan in the ddp, smoothing and reliability tests.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*thread")
# analog1_paper planned once (fixture), then drawn by `optiwb plot` and `optiwb replay`. The
# 30 s guard limit is scaled under the sanitizers (tests/CMakeLists.txt).
math(EXPR OWB_VIZ_TIME_LIMIT "30 * ${OWB_TEST_TIME_SCALE}")
add_test(NAME viz_plan_analog1_paper
  COMMAND ${CMAKE_COMMAND} -DOPTIWB=$<TARGET_FILE:optiwb>
          -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/analog1_paper/scenario.json
          -DRESULT=${OWB_VIZ_RESULT} -DTIME_LIMIT=${OWB_VIZ_TIME_LIMIT} -P ${CMAKE_CURRENT_SOURCE_DIR}/plan_fixture.cmake)
set_tests_properties(viz_plan_analog1_paper PROPERTIES FIXTURES_SETUP owb_viz_analog1
  LABELS scenario)


# Figures of analog1_paper, checked from figures.json (series lengths, axis ranges, markers).
owb_viz_cli_test(plot_test scenario)
target_link_libraries(plot_test PRIVATE urdfdom::urdfdom_model)
endif()
# The replay page in headless Chromium (label browser: `ctest -LE browser` skips it where no
# browser can be installed; tools/bootstrap/test.sh runs it whenever Chromium is present).
# OWB_BROWSER_TESTS=OFF (the sanitizer presets) leaves the target out: its label is not run there.
if(OWB_BROWSER_TESTS)
  owb_viz_cli_test(replay_browser_test browser)
endif()
