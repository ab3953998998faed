// `srefl compare MAP.pfm REFERENCE.pfm`: how far a floor map is from a reference
// (docs/physics.md, "Measuring error"), one line: rel-L1, max relative, IoU of the lit masks.
#include "cli.hpp"
#include "io/image_io.hpp"
#include "reference/map_error.hpp"

#include <cstdio>

namespace srefl::cli {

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
    if (map.width != ref.width || map.height != ref.height) throw UsageError("the maps differ in size");
    const MapError e = compare_maps(map, ref);
    std::printf("rel_l1 %.6e rel_max %.6e iou %.6f finite %s\n", e.rel_l1, e.rel_max, e.iou, e.finite ? "yes" : "no");
    return 0;
}

}  // namespace srefl::cli
