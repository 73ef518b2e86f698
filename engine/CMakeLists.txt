# The engine: problem, robot, collision, DDP, smoothing, checker. owb_engine is the internal C++
# library every tool and test links; TBB, FCL and Ipopt stay PRIVATE to it.
add_library(owb_engine STATIC
  src/robot/robot_model.cpp
  src/robot/robot_kinematics.cpp
  src/problem/problem.cpp
  src/problem/result.cpp
  src/cost/trajectory_cost.cpp
  src/parallel/executor.cpp
  src/ddp/lattice.cpp
  src/ddp/lattice_estimate.cpp
  src/ddp/layer.cpp
  src/ddp/feasibility.cpp
  src/ddp/relaxation.cpp
  src/ddp/node_checks.cpp
  src/ddp/pose_verdicts.cpp
  src/ddp/ddp_solver.cpp
  src/planner/linear_sampling.cpp
  src/planner/planner.cpp
  src/io/json_input.cpp
  src/io/scenario_reader.cpp
  src/io/robot_overrides.cpp
  src/io/environment_reader.cpp
  src/io/occupancy_map.cpp
  src/io/mesh_file.cpp
  src/io/result_writer.cpp
  src/io/result_reader.cpp
  src/io/stl_reader.cpp
  src/collision/collision_model.cpp
  src/collision/collision_distances.cpp
  src/collision/narrow_phase.cpp
  src/forbidden/forbidden_map.cpp
  src/forbidden/planar.cpp
  src/check/check_geometry.cpp
  src/check/check_planar.cpp
  src/check/check_sampling.cpp
  src/check/check_cost.cpp
  src/check/check_motion.cpp
  src/check/check_collision.cpp
  src/check/check_plan.cpp
  src/check/checker.cpp
  src/smoothing/bspline.cpp
  src/smoothing/base_path.cpp
  src/smoothing/shadow_planes.cpp
  src/smoothing/smoothing_nlp.cpp
  src/smoothing/smoothing_eval.cpp
  src/smoothing/smoothing_geometry.cpp
  src/smoothing/smoothing_hessian.cpp
  src/smoothing/smoothing_ipopt.cpp
  src/smoothing/smoothing_validate.cpp
  src/smoothing/smoothing.cpp
  src/smoothing/smoothing_messages.cpp
  src/smoothing/smoothing_repair.cpp
)
target_include_directories(owb_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(owb_engine PUBLIC owb_kernels PRIVATE owb_warnings TBB::tbb fcl PkgConfig::IPOPT
  nlohmann_json::nlohmann_json)

# The C API: the shared library liboptiwb (target owb_capi, exported as optiwb::optiwb).
add_subdirectory(src/capi)
