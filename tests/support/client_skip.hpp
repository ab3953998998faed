// How a client test (WebGL 2 in Chromium, Vulkan) says its client cannot start: exit 77, ctest's
// SKIP_RETURN_CODE, with one line saying why; or 1 when SREFL_REQUIRE_GL=1 (tools/test.sh, CI)
// asks for every client to be there.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <string>

namespace srefl::test {

inline int cannot_start(const std::string& why) {
    const char* require = std::getenv("SREFL_REQUIRE_GL");
    if (require && std::string(require) == "1") {
        std::printf("FAIL (SREFL_REQUIRE_GL=1): %s\n", why.c_str());
        return 1;
    }
    std::printf("SKIP: %s\n", why.c_str());
    return 77;
}

}  // namespace srefl::test
