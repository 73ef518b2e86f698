# A project outside optiwb that uses the installed package, as an embedding application would.
cmake_minimum_required(VERSION 3.25)
project(optiwb_consumer LANGUAGES C)
find_package(optiwb 0.1 REQUIRED CONFIG)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE optiwb::optiwb)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
