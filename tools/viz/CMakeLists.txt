# Presentation support for the `optiwb plot|replay|export` commands (docs/viz.md): the viz data
# file, the arm's link frames for meshes, URDF and JointTrajectory export.
add_library(owb_viz STATIC viz_data.cpp arm_frames.cpp ros_export.cpp)
target_include_directories(owb_viz PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(owb_viz PUBLIC owb_engine nlohmann_json::nlohmann_json PRIVATE owb_warnings)
# Where the commands find their assets: the plotting script and the page template in the source
# tree, the bundled page script in the build tree, the iiwa visual meshes in engine/data.
target_sources(owb_viz PRIVATE assets.cpp)
target_compile_definitions(owb_viz PRIVATE
  OWB_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot/optiwb_plot.py"
  OWB_REPLAY_TEMPLATE="${PROJECT_SOURCE_DIR}/tools/replay/page.html"
  OWB_REPLAY_BUNDLE="${OWB_REPLAY_BUNDLE}"
  OWB_IIWA_VISUAL_DIR="${PROJECT_SOURCE_DIR}/engine/data/iiwa14/visual")
add_dependencies(owb_viz owb_replay_bundle)
