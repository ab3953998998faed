# Another project consuming srefl (issue 7), both ways: find_package(srefl) of an installed copy
# (the default; point CMAKE_PREFIX_PATH at it), or -DSREFL_SOURCE_DIR=... to add_subdirectory it.
cmake_minimum_required(VERSION 3.20)
project(srefl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

if(SREFL_SOURCE_DIR)
  set(SREFL_TESTS OFF CACHE BOOL "" FORCE)
  add_subdirectory(${SREFL_SOURCE_DIR} srefl)
else()
  find_package(srefl 0.1 REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE srefl::host)
target_compile_definitions(consumer PRIVATE SREFL_GLSL_DIR="${SREFL_GLSL_DIR}")
