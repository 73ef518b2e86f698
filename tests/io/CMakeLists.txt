# Scenario and result files (issue 3): reader, schema, result round trip, broken-scenario corpus.
owb_add_test(io_test LABELS unit SOURCES
  scenario_reader_test.cpp
  schema_test.cpp
  json_schema_check.cpp
  result_io_test.cpp
)
target_link_libraries(io_test PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(io_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

# One ctest per broken scenario: `optiwb check-scenario` must exit 2 with the exact message.
file(GLOB broken_cases LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tests/data/broken/*)
foreach(dir ${broken_cases})
  if(IS_DIRECTORY ${dir})
    get_filename_component(case_name ${dir} NAME)
    add_test(NAME broken_scenario.${case_name}
      COMMAND ${CMAKE_COMMAND} -DOPTIWB=$<TARGET_FILE:optiwb> -DCASE_DIR=${dir}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/run_broken_case.cmake)
    set_tests_properties(broken_scenario.${case_name} PROPERTIES LABELS scenario)
  endif()
endforeach()
# Every scenario in scenarios/ passes check-scenario.
file(GLOB scenario_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/scenarios/*)
foreach(dir ${scenario_dirs})
  if(EXISTS ${dir}/scenario.json)
    get_filename_component(case_name ${dir} NAME)
    add_test(NAME check_scenario.${case_name}
      COMMAND $<TARGET_FILE:optiwb> check-scenario ${dir}/scenario.json)
    set_tests_properties(check_scenario.${case_name} PROPERTIES LABELS scenario)
  endif()
endforeach()
