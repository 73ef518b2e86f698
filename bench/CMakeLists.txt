find_package(benchmark REQUIRED)

function(owb_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE owb_engine benchmark::benchmark owb_warnings)
endfunction()

owb_add_benchmark(kinematics_benchmark kinematics_benchmark.cpp)
