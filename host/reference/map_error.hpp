// How far a floor map is from a reference map on the same grid (docs/physics.md, "Measuring error").
#pragma once
#include "floor_grid.hpp"

namespace srefl {

struct MapError {
    double rel_l1 = 0.0;   // sum |E - E_ref| / sum E_ref (0 when both maps are all zero)
    double rel_max = 0.0;  // max |E - E_ref| / max E_ref
    double iou = 1.0;      // |lit & lit_ref| / |lit | lit_ref|, lit meaning E > 0 (1 when both empty)
    bool finite = true;    // no NaN or Inf in the map
};

// Sizes must match (std::invalid_argument otherwise).
MapError compare_maps(const Image& map, const Image& reference);

}  // namespace srefl
