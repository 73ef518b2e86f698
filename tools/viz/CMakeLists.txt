# Presentation support for the `optiwb plot|replay|export` commands (docs/viz.md): the viz data
# file, the arm's link frames for meshes, URDF and JointTrajectory export.
add_library(owb_viz STATIC viz_data.cpp arm_frames.cpp ros_export.cpp)
target_include_directories(owb_viz PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(owb_viz PUBLIC owb_engine nlohmann_json::nlohmann_json PRIVATE owb_warnings)
# Where the commands find their assets (assets.hpp): the install tree's share/optiwb next to the
# executable, else the plotting script and the page template in the source tree, the bundled
# page script in the build tree, the iiwa visual meshes in engine/data.
include(GNUInstallDirs)
set(OWB_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/optiwb CACHE INTERNAL "")
file(RELATIVE_PATH data_from_bin /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${OWB_INSTALL_DATADIR})
target_sources(owb_viz PRIVATE assets.cpp)
target_compile_definitions(owb_viz PRIVATE
  OWB_DATA_FROM_BIN="${data_from_bin}"
  OWB_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot/optiwb_plot.py"
  OWB_REPLAY_TEMPLATE="${PROJECT_SOURCE_DIR}/tools/replay/page.html"
  OWB_REPLAY_BUNDLE="${OWB_REPLAY_BUNDLE}"
  OWB_IIWA_VISUAL_DIR="${PROJECT_SOURCE_DIR}/engine/data/iiwa14/visual")
add_dependencies(owb_viz owb_replay_bundle)

# Component `cli`: the assets beside the command (tools/cli/CMakeLists.txt installs it).
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot/optiwb_plot.py
  DESTINATION ${OWB_INSTALL_DATADIR} COMPONENT cli)
install(FILES ${PROJECT_SOURCE_DIR}/tools/replay/page.html ${OWB_REPLAY_BUNDLE}
  DESTINATION ${OWB_INSTALL_DATADIR}/replay COMPONENT cli)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/data/iiwa14/visual
  DESTINATION ${OWB_INSTALL_DATADIR}/iiwa14 COMPONENT cli)
install(FILES ${PROJECT_SOURCE_DIR}/engine/data/iiwa14/LICENSE
  DESTINATION ${OWB_INSTALL_DATADIR}/iiwa14 COMPONENT cli)
