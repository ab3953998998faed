// The stability catalog (issue 5): extreme and stiff scenes under tests/stability/, each with the
// floor extent to map and the error bound the GPU's exact map must meet against the double
// reference. tests/stability/catalog.json lists them; the scene files sit beside it.
#pragma once
#include "floor_grid.hpp"
#include "scene.hpp"

#include <functional>
#include <string>
#include <vector>

namespace srefl::stability {

struct Case {
    std::string name;       // the scene file's stem
    std::string what;       // one line: what is extreme about it
    Scene scene;
    FloorGrid grid;
    double bound = 1e-3;    // allowed rel-L1 of the GPU's exact map against the double reference
    std::string bound_why;  // why the bound is what it is (float32 rounding only, or the cause)
    // Optional ("point_bound"; 0: none): a scene whose lights have a size must give the map of the
    // same scene with point lights within this rel-L1 (the double exact maps; radius 1e-7, say).
    double point_bound = 0.0;
    // Optional ("filter"; false: none): the case measures the real-time pass with filtered edges
    // (MapPassOptions{subsamples = 1, filtered_edges}) against its double twin
    // (stability/filtered_map.hpp), instead of the floor command's pixel means against
    // ref::floor_map; vs point then compares the twin's maps.
    bool filter = false;
};

// A case's map is at most this many pixels a side (the catalog runs at 128).
constexpr int kCatalogMaxSide = 2048;

// Reads DIR/catalog.json (at most kSceneMaxBytes) and every scene it names; SceneError on bad
// input, naming the file and the field ("DIR/catalog.json: cases[3].size[0]: ...").
std::vector<Case> load_catalog(const std::string& dir);
// The catalog's text; `file` names it in messages, `load` reads the scene a case names.
std::vector<Case> parse_catalog(const std::string& text, const std::string& file,
                                const std::function<Scene(const std::string& scene_name)>& load);

// The catalog's directory: DIR itself if given, else tests/stability under the working directory,
// else ../tests/stability beside the running executable (build/srefl in a checkout). Empty if none.
std::string find_catalog(const std::string& dir = "");

}  // namespace srefl::stability
