# The drop-in example (issue 7): an OpenGL program of its own that uses srefl's GLSL from
# SREFL_GLSL_DIR; srefl::host only lends it a headless context. Run headless by ctest.
add_executable(srefl_example_drop_in drop_in.cpp)
target_link_libraries(srefl_example_drop_in PRIVATE srefl::host)
target_compile_definitions(srefl_example_drop_in PRIVATE SREFL_GLSL_DIR="${SREFL_GLSL_DIR}")
if(SREFL_TESTS)
  add_test(NAME example_drop_in COMMAND srefl_example_drop_in)
  set_tests_properties(example_drop_in PROPERTIES SKIP_RETURN_CODE 77 LABELS gl)
endif()
