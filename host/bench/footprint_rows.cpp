#include "bench/footprint_rows.hpp"
#include "constants.hpp"

#include "floor_grid.hpp"
#include "gl/map_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace srefl::bench {
namespace {

struct FootprintScene {
    std::string name, note;
    Scene scene;
    double patch_area;  // the patch's floor area, to size the map for a share
};

// Fig. 3a's disc (r 0.5 at height 2, light straight below at 1: the patch is the circle of
// radius 1.5) and a square plate lit from (0.2, 1, 0.1) (its patch: the square's image, 3 times
// its size, area 2 (3 a)^2 for half-diagonal a).
std::vector<FootprintScene> footprint_scenes() {
    Scene disc;
    disc.lights = {Light{{0.0, 1.0, 0.0}, 1.0}};
    Object o;
    o.center = {0.0, 2.0, 0.0}, o.radius = 0.5;
    disc.objects = {o};
    Scene plate;
    plate.lights = {Light{{0.2, 1.0, 0.1}, 1.0}};
    Object p;
    p.type = ObjectType::polygon;
    p.vertices = {{0.5, 2, 0}, {0, 2, -0.5}, {-0.5, 2, 0}, {0, 2, 0.5}};
    p.center = {0, 2, 0}, p.normal = {0, 1, 0}, p.radius = 0.5;
    plate.objects = {p};
    return {{"disc", "Fig. 3a disc (patch r 1.5)", disc, kPi * 1.5 * 1.5},
            {"plate", "square plate (diagonal 1) at height 2, light (0.2, 1, 0.1)", plate, 2.0 * 1.5 * 1.5}};
}

MapPassOptions lit_floor(bool footprints) {
    MapPassOptions o;
    o.subsamples = 1, o.direct_light = true, o.footprints = footprints;
    return o;
}

}  // namespace

std::vector<FootprintRow> footprint_rows(int width, int height, int warmup, int min_reps, int max_reps, double budget_s) {
    std::vector<FootprintRow> rows;
    for (const FootprintScene& s : footprint_scenes())
        for (double share : {0.40, 0.15, 0.05, 0.01}) {
            if (s.name == "plate" && share != 0.15) continue;  // the plate at the 15 % only
            // The map of this share: its area patch_area / share at the timed aspect, about the patch.
            const double area = s.patch_area / share, half_z = 0.5 * std::sqrt(area * height / width);
            const double half_x = half_z * width / height;
            const glm::dvec3 c = s.name == "plate" ? glm::dvec3(-0.2, 0, -0.1) * 2.0 : glm::dvec3(0.0);
            const FloorGrid grid{c.x - half_x, c.z - half_z, c.x + half_x, c.z + half_z, width, height};
            Scene empty = s.scene;
            empty.objects.clear();
            MapPass floor(empty, Method::exact, grid, lit_floor(false));
            MapPass full(s.scene, Method::exact, grid, lit_floor(false)), drawn(s.scene, Method::exact, grid, lit_floor(true));
            const std::vector<FrameTime> t = time_interleaved({[&] { floor.draw(); }, [&] { full.draw(); }, [&] { drawn.draw(); }},
                                                              warmup, std::max(min_reps, 15), std::max(max_reps, 15), budget_s);
            FootprintRow r;
            r.scene = "footprint_" + s.name + "_" + std::to_string(int(std::lround(share * 100)));
            r.note = s.note;
            r.width = width, r.height = height;
            r.floor = t[0], r.full_screen = t[1], r.footprint = t[2];
            const Image a = full.render(), b = drawn.render(), base = floor.render();
            long long lit = 0;
            for (size_t i = 0; i < a.pixels.size(); ++i) lit += a.pixels[i] > base.pixels[i];
            r.patch_share = double(lit) / double(a.pixels.size());
            r.footprint_share = drawn.footprint_share();
            r.equal = compare_maps(b, a);
            std::fprintf(stderr,
                         "[bench] footprint %-20s patch %5.1f %% of the floor (footprint %5.1f %%): floor %.2f ms, "
                         "full-screen x%.3f, footprint x%.3f of the floor  (rel-L1 %.2g to the full-screen map)\n",
                         r.scene.c_str(), 100.0 * r.patch_share, 100.0 * r.footprint_share, r.floor.median_ms,
                         r.full_screen_ratio(), r.footprint_ratio(), r.equal.rel_l1);
            rows.push_back(r);
        }
    return rows;
}

}  // namespace srefl::bench
