add_executable(optiwb main.cpp demo_command.cpp)
target_link_libraries(optiwb PRIVATE owb_engine CLI11::CLI11 owb_warnings)
