// `srefl compare MAP.pfm REFERENCE.pfm`: how far a floor map is from a reference
// (docs/physics.md, "Measuring error"), one line: rel-L1, max relative, IoU of the lit masks.
// A NaN or Inf in either map leaves the error unmeasured: exit 2 with the counts, never a number.
#include "cli.hpp"
#include "io/image_io.hpp"
#include "reference/map_error.hpp"

#include <cmath>
#include <cstdio>

namespace srefl::cli {
namespace {

size_t non_finite(const Image& m) {
    size_t n = 0;
    for (float v : m.pixels) n += !std::isfinite(v);
    return n;
}

}  // namespace

int compare_command(Args args) {
    const std::string map_path = args.positional("MAP.pfm");
    const std::string ref_path = args.positional("REFERENCE.pfm");
    args.expect_empty();
    Image map, ref;
    try {
        map = read_pfm(map_path);
        ref = read_pfm(ref_path);
    } catch (const IoError& e) {
        throw UsageError(e.what());
    }
    if (map.width != ref.width || map.height != ref.height)
        throw UsageError("the maps differ in size: " + std::to_string(map.width) + "x" + std::to_string(map.height) +
                         " and " + std::to_string(ref.width) + "x" + std::to_string(ref.height));
    const size_t bad_map = non_finite(map), bad_ref = non_finite(ref);
    if (bad_map || bad_ref)
        throw UsageError("not measured: non-finite values (NaN or Inf): " + std::to_string(bad_map) + " of " +
                         std::to_string(map.pixels.size()) + " in " + map_path + ", " + std::to_string(bad_ref) +
                         " of " + std::to_string(ref.pixels.size()) + " in " + ref_path);
    const MapError e = compare_maps(map, ref);
    std::printf("rel_l1 %.6e rel_max %.6e iou %.6f finite %s\n", e.rel_l1, e.rel_max, e.iou, e.finite ? "yes" : "no");
    return 0;
}

}  // namespace srefl::cli
