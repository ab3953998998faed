// libFuzzer target (issue 16): arbitrary bytes through the PFM reader (decode_pfm, what
// read_pfm and `srefl compare` use once the file is read). Every input must be accepted or
// rejected with an IoError (the tool's exit 2), and nothing is allocated before the header has
// been checked against the bytes there are: -rss_limit_mb in tools/fuzz.sh makes a header that
// asks for more a finding. An accepted map has the header's size and compares with itself.
// Build and run: tools/fuzz.sh [SECONDS].
#include "io/image_io.hpp"
#include "reference/map_error.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    srefl::Image image;
    try {
        image = srefl::decode_pfm(bytes, "fuzz.pfm");
    } catch (const srefl::IoError&) {
        return 0;  // rejected: the tool's exit 2
    }
    const size_t pixels = static_cast<size_t>(image.width) * image.height;
    if (image.width < 1 || image.height < 1 || image.pixels.size() != pixels || pixels * 4 > size) {
        std::fprintf(stderr, "fuzz_pfm: accepted a %dx%d map from %zu bytes\n", image.width, image.height, size);
        std::abort();
    }
    (void)srefl::compare_maps(image, image);
    return 0;
}
