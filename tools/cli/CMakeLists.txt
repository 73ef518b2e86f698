add_executable(optiwb main.cpp demo_command.cpp check_command.cpp check_scenario_command.cpp
  plan_command.cpp)
# `plan` goes through the C API (liboptiwb); the other subcommands use the engine directly.
target_link_libraries(optiwb PRIVATE owb_engine owb_capi CLI11::CLI11 owb_warnings)
target_link_libraries(optiwb PRIVATE nlohmann_json::nlohmann_json)
# plot, replay, export (issue 7): presentation support in tools/viz.
target_sources(optiwb PRIVATE plot_command.cpp replay_command.cpp export_command.cpp viz_inputs.cpp)
target_link_libraries(optiwb PRIVATE owb_viz)
target_sources(optiwb PRIVATE version_command.cpp)
target_compile_definitions(optiwb PRIVATE OWB_PROJECT_VERSION="${PROJECT_VERSION}")

# Component `cli`: bin/optiwb, finding liboptiwb in the prefix's library directory (component
# `optiwb`) and its assets in share/optiwb (tools/viz/CMakeLists.txt). `cmake --install BUILD
# --prefix P` installs both.
include(GNUInstallDirs)
file(RELATIVE_PATH lib_from_bin /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(optiwb PROPERTIES INSTALL_RPATH "$ORIGIN/${lib_from_bin}")
install(TARGETS optiwb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
