// The characteristic points of every object's reflection (contract: `srefl points`), as the JSON
// the command prints. A library function so the fuzz target (fuzz/fuzz_scene.cpp) runs it too.
#pragma once
#include "scene.hpp"

#include <nlohmann/json.hpp>

namespace srefl {

// A JSON array, one entry per object in the scene's order (contract: "one entry per object"):
// the first light's points at the entry's top level, every light's under "per_light" when there
// are several. Non-finite values (an infinite patch) dump as null.
nlohmann::json points_json(const Scene& scene);

}  // namespace srefl
