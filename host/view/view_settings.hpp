// What the camera view (`srefl render`, `srefl view`) draws and how: the settings of a ViewPass
// frame, GL-free (host/view/prepared_view.hpp prepares a frame from them).
#pragma once
#include "method.hpp"

namespace srefl {

// The side of the real-time defaults' sphere tables under a light with a size (ViewSettings).
constexpr int kSizedSphereTable = 256;

struct ViewSettings {
    Method method = Method::exact;  // the floor's reflection: paper or exact (splat draws exact)
    bool reflection_only = false;   // floor shows the reflected term alone; no direct light, no objects
    double exposure = 0.0;          // radiance multiplier before Reinhard; 0: auto_exposure(scene)
    // The spheres' per-fragment early-out: skip the solve where E < 1e-3 of its peak
    // (ref::sphere_cutoff_radius), below what 8 bits show after tone mapping.
    double sphere_cutoff = 1e-3;
    // Draw each bounded object's terms over its footprint only (issue 15): the floor's
    // irradiance goes to a float target (the direct light and unbounded terms over the whole
    // floor, each bounded object added over its footprint), then is shaded and tone-mapped.
    // A scene with no bounded term draws the one-pass floor.
    // false: the one-pass floor (every term on every floor fragment).
    bool footprints = true;
    // The footprints' margin beyond the lit region, in pixels of the view (a filtered edge's reach).
    // Negative: every term over the full floor, through the same irradiance target (a reference).
    double footprint_margin_pixels = 1.0;
    // The direct light's shadows where some object may cast one on the visible floor
    // (draw/shadow_pairs.hpp); false: unshadowed direct light.
    bool shadows = true;
    // The exact spheres tabulated at n x n per light x sphere (gl/sphere_tables.hpp: one fetch a
    // fragment; filled again only when a light or a sphere moves); 0: solved per fragment.
    int sphere_table = 0;
    // Where a drawn light has a size and sphere_table is 0: the exact spheres' integral over the
    // light read from tables of this side (filled by the same integral), not solved per fragment
    // (its ~600x a PBR floor's cost by ACO's estimate; docs/physics.md "The sphere in one fetch").
    // 0: solved per fragment.
    int sized_sphere_table = kSizedSphereTable;
    // The flat mirrors' patch edges filtered over each pixel's footprint on the floor
    // (FloorVariant::filtered_edges, docs/physics.md "Filtered edges"); false: the staircase of one
    // evaluation at the pixel's center.
    bool filtered_edges = true;
    int shading_samples = 1;  // FloorVariant::view_samples: the floor's reflected term at N points a pixel
    // Linear radiance out (a pass made with linear = true: `render -o OUT.pfm`), not tone-mapped.
    bool linear = false;
};

// Every field equal (prepared_view.cpp; a new field must be added there).
bool operator==(const ViewSettings& a, const ViewSettings& b);
inline bool operator!=(const ViewSettings& a, const ViewSettings& b) { return !(a == b); }

}  // namespace srefl
