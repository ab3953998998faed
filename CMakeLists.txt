cmake_minimum_required(VERSION 3.20)
project(srefl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SREFL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SREFL_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SREFL_TESTS "Build the tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SREFL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 CONFIG)
find_package(Threads REQUIRED)

# The drop-in GLSL library is the product; the host embeds it so build/srefl stands alone.
file(GLOB_RECURSE SREFL_GLSL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl)
set(SREFL_EMBEDDED_GLSL ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_glsl.cpp)
add_custom_command(
  OUTPUT ${SREFL_EMBEDDED_GLSL}
  COMMAND ${CMAKE_COMMAND} -DGLSL_DIR=${CMAKE_CURRENT_SOURCE_DIR}/glsl -DOUT=${SREFL_EMBEDDED_GLSL}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/embed_glsl.cmake
  DEPENDS ${SREFL_GLSL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/tools/embed_glsl.cmake
  COMMENT "Embedding the GLSL library")

# The host library: scene loading, the double-precision reference, EGL, shader composition, I/O.
file(GLOB_RECURSE SREFL_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
list(FILTER SREFL_HOST_SOURCES EXCLUDE REGEX "/host/(examples|window|vk)/")
add_library(srefl_host STATIC ${SREFL_HOST_SOURCES} ${SREFL_EMBEDDED_GLSL})
target_include_directories(srefl_host PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/host> $<INSTALL_INTERFACE:include/srefl>)
target_compile_definitions(srefl_host PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(srefl_host PUBLIC glm::glm nlohmann_json::nlohmann_json PNG::PNG
                      OpenGL::OpenGL OpenGL::EGL Threads::Threads)

file(GLOB SREFL_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/srefl/*.cpp)
file(GLOB SREFL_WINDOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/window/*.cpp)
add_executable(srefl ${SREFL_TOOL_SOURCES} ${SREFL_WINDOW_SOURCES})
target_link_libraries(srefl PRIVATE srefl_host)
if(glfw3_FOUND AND SREFL_WINDOW_SOURCES)
  target_link_libraries(srefl PRIVATE glfw)
  target_compile_definitions(srefl PRIVATE SREFL_HAS_WINDOW=1)
endif()
set_target_properties(srefl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The offscreen Vulkan client (issue 14, host/vk): only where the Vulkan headers and loader are
# (Debian's libvulkan-dev); the rest of srefl needs no Vulkan.
find_package(Vulkan)
if(Vulkan_FOUND)
  add_library(srefl_vk STATIC host/vk/offscreen_renderer.cpp host/vk/spirv_dont_unroll.cpp)
  target_include_directories(srefl_vk PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/host>)
  target_link_libraries(srefl_vk PUBLIC Vulkan::Vulkan)
endif()

if(SREFL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The package (issue 7): srefl::host and SREFL_GLSL_DIR, from add_subdirectory(srefl) or, once
# installed, find_package(srefl) (cmake/sreflConfig.cmake.in); and the drop-in example using them.
add_library(srefl::host ALIAS srefl_host)
set_target_properties(srefl_host PROPERTIES EXPORT_NAME host)
set(SREFL_GLSL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/glsl CACHE INTERNAL "srefl's drop-in GLSL library")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SREFL_INSTALL_GLSL_DIR ${CMAKE_INSTALL_DATADIR}/srefl/glsl)
set(SREFL_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/srefl)
install(TARGETS srefl_host EXPORT sreflTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS srefl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY host/ DESTINATION include/srefl FILES_MATCHING PATTERN "*.hpp"
        PATTERN examples EXCLUDE PATTERN window EXCLUDE)
install(DIRECTORY glsl/ DESTINATION ${SREFL_INSTALL_GLSL_DIR})
install(EXPORT sreflTargets NAMESPACE srefl:: DESTINATION ${SREFL_INSTALL_CMAKE_DIR})
configure_package_config_file(cmake/sreflConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sreflConfig.cmake
  INSTALL_DESTINATION ${SREFL_INSTALL_CMAKE_DIR} PATH_VARS SREFL_INSTALL_GLSL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sreflConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sreflConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sreflConfigVersion.cmake
        DESTINATION ${SREFL_INSTALL_CMAKE_DIR})
add_subdirectory(host/examples)

if(SREFL_FUZZ)
  # libFuzzer targets (clang; tools/fuzz.sh): the scene loader and `points`, the stability
  # catalog's reader, the PFM reader, each on arbitrary bytes.
  set(SREFL_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(srefl_host PRIVATE -fsanitize=fuzzer-no-link ${SREFL_FUZZ_FLAGS})
  foreach(target fuzz_scene fuzz_catalog fuzz_pfm)
    add_executable(${target} fuzz/${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${SREFL_FUZZ_FLAGS})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer ${SREFL_FUZZ_FLAGS})
    target_link_libraries(${target} PRIVATE srefl_host)
  endforeach()
endif()
