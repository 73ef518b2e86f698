# Allocation-free numeric kernels on flat arrays: Eigen only. Eigen types appear in the kernel
# headers, so Eigen (header-only) is part of this internal library's interface.
add_library(owb_kernels STATIC
  arm_kinematics.cpp
  ik_batch.cpp
  distance.cpp
)
target_include_directories(owb_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(owb_kernels PUBLIC Eigen3::Eigen PRIVATE owb_warnings)
