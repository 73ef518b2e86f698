# ctest style.clang_format: every tracked C/C++ source of the repository is clang-format clean
# under the project's .clang-format (clang-format --dry-run --Werror; the offending files and
# lines are printed). Run as
#   cmake -DCLANG_FORMAT=<path> -DROOT=<source dir> -P clang_format_check.cmake
# Exits 77 (ctest: skipped) when clang-format is missing; outside a git checkout it checks the
# sources found under the top-level folders instead of the tracked ones.
cmake_minimum_required(VERSION 3.25)
if(NOT CLANG_FORMAT)
  message("clang-format not found: skipped")
  cmake_language(EXIT 77)
endif()
find_program(GIT git)
set(files "")
if(GIT AND EXISTS "${ROOT}/.git")
  execute_process(
    COMMAND "${GIT}" ls-files -- "*.c" "*.h" "*.cpp" "*.hpp"
    WORKING_DIRECTORY "${ROOT}" OUTPUT_VARIABLE listed RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    string(REPLACE "\n" ";" files "${listed}")
    list(FILTER files EXCLUDE REGEX "^$")
  endif()
endif()
if(NOT files)
  foreach(dir engine kernels bench tests tools)
    file(GLOB_RECURSE found RELATIVE "${ROOT}" "${ROOT}/${dir}/*.c" "${ROOT}/${dir}/*.h"
         "${ROOT}/${dir}/*.cpp" "${ROOT}/${dir}/*.hpp")
    list(APPEND files ${found})
  endforeach()
endif()
list(LENGTH files n)
if(n EQUAL 0)
  message(FATAL_ERROR "no C/C++ sources found under ${ROOT}")
endif()
execute_process(
  COMMAND "${CLANG_FORMAT}" --dry-run --Werror ${files}
  WORKING_DIRECTORY "${ROOT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "clang-format: the files above differ from .clang-format's layout "
                      "(fix: clang-format -i <file>)")
endif()
message("clang-format clean: ${n} files")
