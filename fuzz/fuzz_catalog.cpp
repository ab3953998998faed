// libFuzzer target (issue 16): arbitrary bytes through the stability catalog's reader, as
// `srefl stability --catalog DIR` reads DIR/catalog.json. Every input must be accepted or
// rejected with a SceneError (the tool's exit 2); an accepted case must hold a grid that
// run_case can map (1..kCatalogMaxSide pixels a side, a finite positive pixel size) and a bound
// in (0, 1]. Scenes named by a case are a fixed valid scene ("bad.json": a rejected one), so the
// fuzzer explores the catalog's own fields. Build and run: tools/fuzz.sh [SECONDS].
#include "scene_file.hpp"
#include "stability/catalog.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    static const srefl::Scene scene = srefl::parse_scene(
        R"({"light": {"position": [0.2, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    std::vector<srefl::stability::Case> cases;
    try {
        cases = srefl::stability::parse_catalog(text, "catalog.json", [](const std::string& name) {
            if (name == "bad.json") throw srefl::SceneError("objects[0].radius: must be > 0, is -1");
            return scene;
        });
    } catch (const srefl::SceneError&) {
        return 0;  // rejected: the tool's exit 2
    }
    for (const auto& c : cases) {
        const auto& g = c.grid;
        const bool ok = g.width >= 1 && g.height >= 1 && g.width <= srefl::stability::kCatalogMaxSide &&
                        g.height <= srefl::stability::kCatalogMaxSide && g.dx() > 0.0 && g.dz() > 0.0 &&
                        std::isfinite(g.dx()) && std::isfinite(g.dz()) && c.bound > 0.0 && c.bound <= 1.0 &&
                        !c.name.empty();
        if (!ok) {
            std::fprintf(stderr, "fuzz_catalog: accepted case %s with a %dx%d grid, bound %g\n", c.name.c_str(), g.width,
                         g.height, c.bound);
            std::abort();
        }
    }
    return 0;
}
