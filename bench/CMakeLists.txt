find_package(benchmark REQUIRED)

function(owb_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE owb_engine benchmark::benchmark owb_warnings)
endfunction()

owb_add_benchmark(kinematics_benchmark kinematics_benchmark.cpp)

owb_add_benchmark(ddp_benchmark ddp_benchmark.cpp memory_counter.cpp)
target_compile_definitions(ddp_benchmark PRIVATE OWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

owb_add_benchmark(smoothing_benchmark smoothing_benchmark.cpp)
target_compile_definitions(smoothing_benchmark PRIVATE OWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

owb_add_benchmark(collision_benchmark collision_benchmark.cpp)

owb_add_benchmark(cancel_benchmark cancel_benchmark.cpp)
target_compile_definitions(cancel_benchmark PRIVATE OWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
