# Vulkan by pixels (issue 14): the offscreen client on the first Vulkan device (lavapipe here).
# Skipped (77) without a device or glslangValidator, unless SREFL_REQUIRE_GL=1; built without the
# Vulkan headers, the test says so and is skipped the same way.
if(TARGET srefl_vk)
  add_executable(srefl_vulkan_test vulkan_test.cpp ../support/client_maps.cpp)
  target_link_libraries(srefl_vulkan_test PRIVATE srefl_host srefl_vk)
  add_dependencies(srefl_vulkan_test srefl)
  add_test(NAME vulkan_pixels COMMAND srefl_vulkan_test $<TARGET_FILE:srefl> ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME vulkan_pixels COMMAND bash -c
    "echo 'SKIP: srefl was built without Vulkan (libvulkan-dev)'; [ \"$SREFL_REQUIRE_GL\" = 1 ] && exit 1; exit 77")
endif()
set_tests_properties(vulkan_pixels PROPERTIES LABELS "vk;gl" SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
