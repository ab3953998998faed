// Which objects the floor shader tests each term's path against (docs/physics.md "Occlusion";
// docs/interface.md "SreflOcclusion"): per term (a drawn light x a drawn mirror) a mask of the
// blockers that may meet its paths (blocker_may_meet_term, draw/occlusion_pairs.hpp), and the
// blockers themselves, per kind, only those in some mask. A blocker may be an object the draw
// list culled (its own light reaches no floor: it still stands in the way). GL-free.
#pragma once
#include "scene.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace srefl {

// The blocker kinds in the order of a mask's words (uvec4 x, y, z, w) and of the term index's
// mirrors: circles, spheres, polygons, cylinders.
enum class OcclusionKind : int { circle = 0, sphere = 1, polygon = 2, cylinder = 3 };
constexpr int kOcclusionKinds = 4;
// A mask word holds one bit a blocker: at most 32 blockers of a kind.
constexpr int kMaxBlockersPerKind = 32;

struct OcclusionTable {
    // The blockers of each kind that block some term, in the order the terms first name them.
    std::array<std::vector<Object>, kOcclusionKinds> blockers;
    // Per term t = light * mirrors + m (m counts the drawn circles, spheres, polygons and
    // cylinders in the draw list's order): bit b of word K set where blocker b of kind K may
    // meet the term's paths.
    std::vector<std::array<std::uint32_t, kOcclusionKinds>> masks;
    int mirrors = 0;  // drawn mirrors (terms per light)
    // Some term of a mirror of kind K has a blocker: its loop tests paths.
    std::array<bool, kOcclusionKinds> tested{};
    // More than kMaxBlockersPerKind blockers of a kind (those past it are left out of the masks):
    // pack_floor_blocks throws BlockLimitError.
    bool too_many_blockers = false;
    bool empty() const;
};

// Which pairs make up the table.
enum class OcclusionPairs {
    decided,  // blocker_may_meet_term over the floor rectangle
    every,    // every blocker for every term (the bench's "all tests compiled in"; the probe,
              // whose receivers are not on the floor)
};

// The table of a scene's drawn lights and mirrors (each kind's drawn objects with their indices
// into scene.objects, in draw order). Empty where the scene's occlusion is off, it has fewer than
// two objects, or no blocker may meet any term.
OcclusionTable make_occlusion_table(const Scene& scene, const std::vector<Light>& lights,
                                    const std::array<std::vector<std::size_t>, kOcclusionKinds>& drawn,
                                    OcclusionPairs pairs, double x0, double z0, double x1, double z1);

}  // namespace srefl
