# WebGL 2 in headless Chromium (issue 14): the library's functions and the composed floor shader,
# by pixels, against the double reference; the demo page's screenshot; web/'s embedded files
# current. Skipped (77) without a Chromium binary, unless SREFL_REQUIRE_GL=1.
add_executable(srefl_webgl_test webgl_test.cpp headless_chromium.cpp ../support/client_maps.cpp)
target_link_libraries(srefl_webgl_test PRIVATE srefl_host)
add_dependencies(srefl_webgl_test srefl)
add_test(NAME webgl_pixels COMMAND srefl_webgl_test $<TARGET_FILE:srefl> ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/webgl)
set_tests_properties(webgl_pixels PROPERTIES LABELS "web;gl" SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# The page's own checks run no srefl C++ but `srefl points`, and the three.js drop-in's
# (web/three/srefl_three.js: its floor term by pixels against the double reference, which the
# unit tests run under the sanitizers) only the reference's functions: nothing for a sanitizer to
# see, so the ASan + UBSan tree leaves them out (they cost ~45 s of Chromium there).
if(NOT SREFL_SANITIZE)
  # Skipped (77) without Chromium or web/three/node_modules (tools/setup.sh installs it).
  add_executable(srefl_three_test three_test.cpp headless_chromium.cpp)
  target_link_libraries(srefl_three_test PRIVATE srefl_reference)
  add_test(NAME web_three_floor COMMAND srefl_three_test ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/three)
  set_tests_properties(web_three_floor PROPERTIES LABELS "web;gl" SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME web_embedded_current COMMAND python3 ${PROJECT_SOURCE_DIR}/web/embed.py --check)
  set_tests_properties(web_embedded_current PROPERTIES LABELS web)
  add_test(NAME web_demo_page COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/demo_page.py $<TARGET_FILE:srefl>
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/web_demo.png)
  set_tests_properties(web_demo_page PROPERTIES LABELS "web;gl" SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
