#include "reference/map_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace srefl {

MapError compare_maps(const Image& map, const Image& reference) {
    if (map.width != reference.width || map.height != reference.height)
        throw std::invalid_argument("compare_maps: the maps differ in size");
    MapError e;
    double diff = 0.0, sum = 0.0, max_diff = 0.0, max_ref = 0.0;
    long long both = 0, either = 0;
    for (size_t p = 0; p < map.pixels.size(); ++p) {
        const double a = map.pixels[p], b = reference.pixels[p];
        if (!std::isfinite(a)) {
            e.finite = false;
            continue;
        }
        diff += std::abs(a - b);
        sum += std::abs(b);
        max_diff = std::max(max_diff, std::abs(a - b));
        max_ref = std::max(max_ref, std::abs(b));
        both += a > 0 && b > 0;
        either += a > 0 || b > 0;
    }
    e.rel_l1 = sum > 0 ? diff / sum : (diff > 0 ? INFINITY : 0.0);
    e.rel_max = max_ref > 0 ? max_diff / max_ref : (max_diff > 0 ? INFINITY : 0.0);
    e.iou = either > 0 ? double(both) / double(either) : 1.0;
    return e;
}

}  // namespace srefl
