find_package(GTest REQUIRED)
include(GoogleTest)

# Math and loading, no OpenGL: tests/unit/*.cpp.
file(GLOB SREFL_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(srefl_unit_tests ${SREFL_UNIT_TESTS})
target_link_libraries(srefl_unit_tests PRIVATE srefl_host GTest::gtest_main)
target_compile_definitions(srefl_unit_tests PRIVATE
  SREFL_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
# Under the sanitizers, not the sized cylinder's error tables: their half minute is the double
# quadrature over the light (sized_light_exact's surface integral), whose code the other tests
# run there too; RadiusZeroIsThePointFormula keeps the cylinder's path under them. Nor the rough
# mirrors' closed-form table and their photon comparisons (seconds of the surface quadrature and
# the tracer each: QuadratureConverges, TendsToThePerfectMirror and ReachAndCulling keep both
# routes' code under the sanitizers). Nor Fresnel's and colour's reference checks (~15 s of
# double quadrature; Fresnel.* and FresnelCompose.* run there). Nor the concave faces' maps against
# photons (seconds of fold pixels' row-by-row means; the other CylinderFaces.* and ConeFaces.* run there).
# Nor four long loops over code shorter tests run there: the segment tests' brute-force walk
# (Occlusion's other tests and the floor's occlusion keep the tests), the bench table's ACO
# compiles (Mesa's time, not srefl's; WithoutTheToolsSaysSoAndCountsNothing keeps the host side),
# the sphere's point-at-centre error table and the disc's cone quadrature against the surface
# integral (RoutesAgreeForATiltedReceiver and TinyRadiusIsThePointLight keep both routes).
if(SREFL_SANITIZE)
  set(SREFL_UNIT_TEST_FILTER TEST_FILTER
      "-CylinderSized.RealTimeFormAgainstTheExactIntegral:CylinderSized.ExactRuleConverges:FresnelReference.*:FresnelSized.*:ColourChannels.*:RoughMirror.ClosedFormAgainstTheIntegral:RoughMirror.QuadratureAgreesWithPhotons:RoughMirror.StiffCases:RoughMirror.SizedLightAgreesWithPhotons:CylinderFaces.MapMatchesPhotonsWithAndWithoutOcclusion:ConeFaces.MapMatchesPhotons:Occlusion.SegmentTestsMatchABruteForceWalk:CostSuite.TermsOfTheBenchTable:SizedLightClosed.SpherePointAtCenterErrorTable:SizedLightExact.ConeQuadratureMatchesTheSurfaceIntegralOnDiscs")
endif()
gtest_discover_tests(srefl_unit_tests DISCOVERY_TIMEOUT 60 ${SREFL_UNIT_TEST_FILTER})

# Need an OpenGL context (EGL, Mesa llvmpipe here): tests/gl/*.cpp, names end in _GL.
# They are skipped (not passed) when no context can be made, unless SREFL_REQUIRE_GL=1.
file(GLOB SREFL_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
if(SREFL_GL_TESTS)
  add_executable(srefl_gl_tests ${SREFL_GL_TESTS})
  target_link_libraries(srefl_gl_tests PRIVATE srefl_host GTest::gtest_main)
  target_compile_definitions(srefl_gl_tests PRIVATE
    SREFL_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
  # Under the sanitizers, not the GPU-against-GPU bit comparison of the map's runs: its minute is
  # llvmpipe compiling, which no sanitizer sees (MapPass's host code runs in the other GL tests);
  # nor the headers' error statements measured again (HeaderErrors_GL: llvmpipe compiling every
  # library function and the double references' quadratures, code the other tests run there); nor the cones' float32 twins and maps (ConeReference runs their
  # double reference there).
  # Nor the longest map comparisons (MapLoopBudget_GL's 96 mirrors, FloorOcclusion_GL's maps and
  # decided pairs): llvmpipe's minutes; the same host code runs under the sanitizers in their
  # siblings (the loop budget's other cases, FloorOcclusion_GL.PaperNeverOccludes and the probes).
  if(SREFL_SANITIZE)
    # Nor the camera view's comparisons (CameraView_GL): llvmpipe's and the double ray tracer's
    # seconds; their host code runs in render's CLI test. Nor the prepared view's fresh passes
    # (llvmpipe compiling ten passes' programs; PreparedView_GL.StillFramesRebuildNothing runs
    # the same host code there).
    set(SREFL_GL_TEST_FILTER TEST_FILTER "-PreparedView_GL.MovedFrameEqualsAFreshPass:MapLoopBudget_GL.RunsEqualTheSingleDrawBitForBit:MapLoopBudget_GL.GpuEqualsCpuFrom1To96Mirrors:FloorOcclusion_GL.MapsMatchTheReference:FloorOcclusion_GL.DecidedPairsDrawWhatEveryPairDraws:CameraView_GL.*:CylinderInner_GL.*:*Stability_GL*concave_*:HeaderErrors_GL.*:ConeTwins_GL.*:ConeFloor_GL.*:FresnelMaps_GL.*")
  endif()
  gtest_discover_tests(srefl_gl_tests DISCOVERY_TIMEOUT 60 ${SREFL_GL_TEST_FILTER}
    PROPERTIES LABELS gl SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
               ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()

# The command line, end to end: tests/cli/*.sh, each run with the built tool.
file(GLOB SREFL_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${SREFL_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  # The packaging check builds a consumer project against the library: the Release run's check,
  # which sanitizers add nothing to (it only slows CI by the consumer's build).
  # The quick bench, too: its parts have unit tests in both trees (CostSuite, the error and plot
  # code), and under the sanitizers its minute is llvmpipe's frames, which are not this project's code.
  if(SREFL_SANITIZE AND (name STREQUAL "cmake_consumer" OR name STREQUAL "bench_quick"))
    continue()
  endif()
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:srefl> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli SKIP_RETURN_CODE 77
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endforeach()

# Every composed shader through glslang (tests/glsl/validate.sh), all three targets.
add_executable(srefl_dump_shaders ${CMAKE_CURRENT_SOURCE_DIR}/glsl/dump_shaders.cpp)
target_link_libraries(srefl_dump_shaders PRIVATE srefl_host)
# Under the sanitizers only the composing runs (SREFL_COMPOSE_ONLY): glslang is not this project's
# code, and validating every shader again there cost CI a minute for nothing a sanitizer sees.
if(SREFL_SANITIZE)
  set(SREFL_VALIDATE_ENV "ASAN_OPTIONS=detect_leaks=0;SREFL_COMPOSE_ONLY=1")
else()
  set(SREFL_VALIDATE_ENV "ASAN_OPTIONS=detect_leaks=0")
endif()
add_test(NAME glslang_all_shaders COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/glsl/validate.sh
         $<TARGET_FILE:srefl_dump_shaders>)
set_tests_properties(glslang_all_shaders PROPERTIES LABELS glsl SKIP_RETURN_CODE 77
                     ENVIRONMENT "${SREFL_VALIDATE_ENV}")

# The camera view's host time a frame (tests/bench/view_host_bench.cpp): a printout, not a test.
add_executable(srefl_view_host_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/view_host_bench.cpp)
target_link_libraries(srefl_view_host_bench PRIVATE srefl_host)
target_compile_definitions(srefl_view_host_bench PRIVATE SREFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The command line through its output (tests/cli/*.cpp): they run build/srefl.
file(GLOB SREFL_CLI_GTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(srefl_cli_tests ${SREFL_CLI_GTESTS})
target_link_libraries(srefl_cli_tests PRIVATE glm::glm nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(srefl_cli_tests PRIVATE SREFL_BINARY="$<TARGET_FILE:srefl>"
  SREFL_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
add_dependencies(srefl_cli_tests srefl)
gtest_discover_tests(srefl_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# No include runs from a lower layer of host/ to a higher one (docs/architecture.md "Layers").
add_test(NAME host_layers COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/layers.py --check)
set_tests_properties(host_layers PROPERTIES LABELS docs)

# The README's table of the GLSL library is what its headers say (tools/function_table.py).
add_test(NAME readme_function_table COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/function_table.py --check)
set_tests_properties(readme_function_table PROPERTIES LABELS docs)

# The other clients, by pixels (issue 14): WebGL 2 in headless Chromium, Vulkan on lavapipe.
add_subdirectory(web)
add_subdirectory(vk)
