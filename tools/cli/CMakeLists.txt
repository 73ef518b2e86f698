add_executable(optiwb main.cpp demo_command.cpp check_command.cpp check_scenario_command.cpp
  plan_command.cpp)
target_link_libraries(optiwb PRIVATE owb_engine CLI11::CLI11 owb_warnings)
target_link_libraries(optiwb PRIVATE nlohmann_json::nlohmann_json)
