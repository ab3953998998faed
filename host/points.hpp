// The characteristic points of every object's reflection (contract: `srefl points`), as the JSON
// the command prints. A library function so the fuzz target (fuzz/fuzz_scene.cpp) runs it too.
#pragma once
#include "scene.hpp"

#include <nlohmann/json.hpp>

namespace srefl {

// {"objects": [...]}: per object the first light's points at the top level, every light's under
// "per_light" when there are several. Non-finite values (an infinite patch) dump as null.
nlohmann::json points_json(const Scene& scene);

}  // namespace srefl
