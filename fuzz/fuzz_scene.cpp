// libFuzzer target (issue 5): arbitrary bytes through the scene loader and `srefl points`, as
// `srefl points FILE` runs them. Every input must be either accepted (then points_json and its
// dump succeed) or rejected with a SceneError (the tool's exit 2). Anything else (a crash, a
// sanitizer report, another exception: the tool's exit 1) is a finding. For accepted scenes of
// moderate size (the catalog's range, tests/stability/), E at a few floor points must be finite.
// Build and run: tools/fuzz.sh [SECONDS].
#include "points.hpp"
#include "reference/floor_map.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

bool moderate(const srefl::Scene& s) {
    auto ok = [](glm::dvec3 p) { return std::abs(p.x) <= 1e6 && std::abs(p.y) <= 1e6 && std::abs(p.z) <= 1e6; };
    for (const auto& l : s.lights)
        if (!ok(l.position) || l.intensity > 1e6) return false;
    for (const auto& o : s.objects)
        if (!ok(o.center) || o.radius < 1e-4 || o.radius > 1e4) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    srefl::Scene scene;
    try {
        scene = srefl::parse_scene(text);
    } catch (const srefl::SceneError&) {
        return 0;  // rejected: the tool's exit 2
    }
    (void)srefl::points_json(scene).dump(2);  // must not throw (the tool would exit 1)
    if (moderate(scene) && scene.objects.size() <= 8 && scene.lights.size() <= 8) {
        for (double x : {-3.0, 0.0, 0.7, 5.0})
            for (srefl::Method m : {srefl::Method::exact, srefl::Method::paper}) {
                const double E = srefl::ref::floor_irradiance(scene, m, {x, 0.0, 0.3 * x});
                if (!std::isfinite(E) || E < 0.0) {
                    std::fprintf(stderr, "fuzz_scene: E = %g at x = %g (%s) for an accepted scene\n", E, x,
                                 srefl::to_string(m));
                    std::abort();
                }
            }
    }
    return 0;
}
