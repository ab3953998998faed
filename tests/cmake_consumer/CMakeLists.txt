# Another project consuming srefl (issue 7), both ways: find_package(srefl) of an installed copy
# (the default; point CMAKE_PREFIX_PATH at it), or -DSREFL_SOURCE_DIR=... to add_subdirectory it.
# -DSREFL_CONSUMER_REFERENCE_ONLY=ON: find_package(srefl COMPONENTS reference) and only the
# consumer of srefl::reference (tests/cli/cmake_consumer.sh runs it with OpenGL's find disabled).
cmake_minimum_required(VERSION 3.20)
project(srefl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
option(SREFL_CONSUMER_REFERENCE_ONLY "srefl::reference alone, no OpenGL" OFF)

if(SREFL_SOURCE_DIR)
  set(SREFL_TESTS OFF CACHE BOOL "" FORCE)
  add_subdirectory(${SREFL_SOURCE_DIR} srefl)
elseif(SREFL_CONSUMER_REFERENCE_ONLY)
  find_package(srefl 0.1 REQUIRED COMPONENTS reference)
else()
  find_package(srefl 0.1 REQUIRED)
endif()

# The double reference and the shader text, no OpenGL.
add_executable(consumer_reference reference_only.cpp)
target_link_libraries(consumer_reference PRIVATE srefl::reference)
if(NOT SREFL_CONSUMER_REFERENCE_ONLY)
  add_executable(consumer main.cpp)
  target_link_libraries(consumer PRIVATE srefl::host)
  target_compile_definitions(consumer PRIVATE SREFL_GLSL_DIR="${SREFL_GLSL_DIR}")
endif()
