# The C API (optiwb.h) as the shared library liboptiwb: the static engine linked in, only the
# owb_* functions exported (hidden visibility and a version script), install rules and the CMake
# package optiwb (target optiwb::optiwb). The target is owb_capi because `optiwb` is the CLI.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(owb_capi SHARED capi_core.cpp capi_result.cpp)
add_library(optiwb::optiwb ALIAS owb_capi)
target_include_directories(owb_capi PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(owb_capi PRIVATE owb_engine owb_warnings)
target_compile_definitions(owb_capi PRIVATE OWB_BUILDING_LIBRARY
  OWB_VERSION_STRING="${PROJECT_VERSION}")
set(OWB_CAPI_MAP ${CMAKE_CURRENT_SOURCE_DIR}/optiwb.map)
target_link_options(owb_capi PRIVATE "LINKER:--version-script=${OWB_CAPI_MAP}")
# Every symbol resolved at link time, except under the fuzz preset: clang links its sanitizer
# runtimes into executables only, so a sanitized shared library leaves __asan_*/__ubsan_*
# for the executable that loads it.
if(NOT OWB_FUZZ)
  target_link_options(owb_capi PRIVATE "LINKER:--no-undefined")
endif()
set_target_properties(owb_capi PROPERTIES
  OUTPUT_NAME optiwb
  EXPORT_NAME optiwb
  VERSION ${PROJECT_VERSION}
  SOVERSION 1  # OWB_ABI_VERSION of optiwb.h
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${OWB_CAPI_MAP}
  PUBLIC_HEADER ${PROJECT_SOURCE_DIR}/engine/include/optiwb.h)

set(OWB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/optiwb)
install(TARGETS owb_capi EXPORT optiwbTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT optiwb
  PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT optiwb
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT optiwbTargets NAMESPACE optiwb:: DESTINATION ${OWB_CMAKE_DIR} COMPONENT optiwb)
configure_package_config_file(optiwbConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/optiwbConfig.cmake INSTALL_DESTINATION ${OWB_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/optiwbConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/optiwbConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/optiwbConfigVersion.cmake
  DESTINATION ${OWB_CMAKE_DIR} COMPONENT optiwb)
