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
    // Two grey maps or two colour ones (rel-L1 over every channel): the planes side by side.
    std::vector<Image> maps, refs;
    try {
        maps = read_pfm_channels(map_path);
        refs = read_pfm_channels(ref_path);
    } catch (const IoError& e) {
        throw UsageError(e.what());
    }
    if (maps.size() != refs.size())
        throw UsageError(std::string("one map is grey, the other colour: ") + map_path + " has " +
                         std::to_string(maps.size()) + " channel(s), " + ref_path + " " + std::to_string(refs.size()));
    const auto side_by_side = [](const std::vector<Image>& planes) {
        if (planes.size() == 1) return planes[0];
        Image all(planes[0].width * 3, planes[0].height);
        for (int j = 0; j < all.height; ++j)
            for (int c = 0; c < 3; ++c)
                for (int i = 0; i < planes[0].width; ++i) all.at(c * planes[0].width + i, j) = planes[size_t(c)].at(i, j);
        return all;
    };
    const Image map = side_by_side(maps), ref = side_by_side(refs);
    if (maps[0].width != refs[0].width || maps[0].height != refs[0].height)
        throw UsageError("the maps differ in size: " + std::to_string(maps[0].width) + "x" + std::to_string(maps[0].height) +
                         " and " + std::to_string(refs[0].width) + "x" + std::to_string(refs[0].height));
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
