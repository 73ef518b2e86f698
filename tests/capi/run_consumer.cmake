# ctest driver of the consumer project: install the optiwb component of this build into a
# build-local prefix, configure and build tests/capi/consumer against it with find_package, run it.
# -D BUILD_DIR, PREFIX, SOURCE_DIR, WORK_DIR, SCENARIO, GENERATOR, C_COMPILER, C_FLAGS, LINK_FLAGS
file(REMOVE_RECURSE ${PREFIX} ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component optiwb)
foreach(f include/optiwb.h lib/cmake/optiwb/optiwbConfig.cmake
    lib/cmake/optiwb/optiwbConfigVersion.cmake lib/cmake/optiwb/optiwbTargets.cmake)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
file(GLOB engine_headers ${PREFIX}/include/*/*.hpp ${PREFIX}/include/*.hpp)
if(engine_headers)
  message(FATAL_ERROR "engine headers installed: ${engine_headers}")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -G ${GENERATOR}
  -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_BUILD_TYPE=Release
  "-DCMAKE_C_FLAGS=${C_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR})
run(${WORK_DIR}/consumer ${SCENARIO})
