# The layering of CONVENTIONS.md, checked on every build: a module's headers and sources include
# the public headers of its own module and of the modules before it in RELIEFSEG_MODULES only.
# Run as `cmake -DSOURCE_DIR=<tree> -P check_layering.cmake`; fails naming each upward include.
cmake_minimum_required(VERSION 3.25)
set(modules core texture learn snake relief parts reuse scan eval synth)
set(allowed "")
set(violations "")
foreach(module IN LISTS modules)
  list(APPEND allowed ${module})
  file(GLOB_RECURSE files
    ${SOURCE_DIR}/include/reliefseg/${module}/*.h
    ${SOURCE_DIR}/src/${module}/*.h
    ${SOURCE_DIR}/src/${module}/*.cpp)
  foreach(file IN LISTS files)
    file(STRINGS ${file} includes REGEX "^#include \"reliefseg/[a-z]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"reliefseg/([a-z]+)/.*" "\\1" used "${line}")
      if(NOT used IN_LIST allowed)
        file(RELATIVE_PATH where ${SOURCE_DIR} ${file})
        list(APPEND violations "${where}: ${module} includes ${used}, a module above it")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "the module layering is broken (CONVENTIONS.md):\n  ${text}")
endif()
