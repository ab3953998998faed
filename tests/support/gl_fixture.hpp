// One headless context for a whole GL test program. Without one the tests are skipped (ctest
// shows them as skipped, not passed), unless SREFL_REQUIRE_GL=1 (CI) makes that a failure.
#pragma once
#include "gl/egl_context.hpp"

#include <gtest/gtest.h>
#include <cstdlib>
#include <memory>
#include <string>

namespace srefl::test {

inline EglContext* shared_context(std::string* why = nullptr) {
    static std::string error;
    static std::unique_ptr<EglContext> context = [] {
        try {
            return EglContext::create();
        } catch (const ContextError& e) {
            error = e.what();
            return std::unique_ptr<EglContext>();
        }
    }();
    if (why) *why = error;
    return context.get();
}

#define SREFL_REQUIRE_CONTEXT()                                                    \
    do {                                                                           \
        std::string why_;                                                          \
        if (!::srefl::test::shared_context(&why_)) {                               \
            const char* require_ = std::getenv("SREFL_REQUIRE_GL");                \
            if (require_ && std::string(require_) == "1") FAIL() << why_;          \
            GTEST_SKIP() << why_;                                                  \
        }                                                                          \
    } while (0)

}  // namespace srefl::test
