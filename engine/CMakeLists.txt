# The engine: problem, robot, collision, DDP, smoothing, checker. owb_engine is the internal C++
# library every tool and test links; TBB, FCL and Ipopt stay PRIVATE to it.
add_library(owb_engine STATIC
  src/robot/robot_model.cpp
  src/robot/robot_kinematics.cpp
  src/problem/problem.cpp
)
target_include_directories(owb_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(owb_engine PUBLIC owb_kernels PRIVATE owb_warnings)
