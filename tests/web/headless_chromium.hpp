// Headless Chromium as a WebGL 2 client for the tests: ANGLE on SwiftShader (no GPU, no display),
// a page loaded from file://, its DOM after the load event read back with --dump-dom.
#pragma once
#include <optional>
#include <string>

namespace srefl::test {

// The Chromium binary: $SREFL_CHROMIUM (if executable), else `chromium` or `chromium-browser` on PATH; none: nullopt.
std::optional<std::string> find_chromium();

// Chromium's flags for headless WebGL 2 on SwiftShader (one place, for the tests and the scripts).
extern const char* const kHeadlessFlags;

// The page's DOM after its load event (its scripts ran); throws std::runtime_error with the
// browser's exit status when it fails or runs past timeout_s. extra_flags: more of Chromium's
// flags (e.g. --allow-file-access-from-files, which ES modules from file:// need).
std::string dump_dom(const std::string& chromium, const std::string& url, int timeout_s = 120,
                     const std::string& extra_flags = "");

}  // namespace srefl::test
