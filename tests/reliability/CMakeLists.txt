# Reliability tests (issue 8): numeric edge cases (label unit) and the property test over seeded
# random scenarios (label scenario). The fuzz targets are in tests/fuzz (preset `fuzz`).
owb_add_test(reliability_edge_test LABELS unit SOURCES
  edge_cases_test.cpp fuzz_regressions_test.cpp limits_test.cpp)
target_link_libraries(reliability_edge_test PRIVATE nlohmann_json::nlohmann_json)

owb_add_test(reliability_property_test LABELS scenario SOURCES property_test.cpp)
target_link_libraries(reliability_property_test PRIVATE nlohmann_json::nlohmann_json)

# Cancellation and the time limit at many points of a plan (label scenario; the reaction time is
# measured by bench/cancel_benchmark.cpp).
owb_add_test(reliability_cancel_test LABELS scenario SOURCES cancellation_test.cpp)
target_link_libraries(reliability_cancel_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(reliability_cancel_test PRIVATE
  OWB_TEST_TIME_SCALE=${OWB_TEST_TIME_SCALE})
