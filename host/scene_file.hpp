#pragma once
// The scene file (docs/usage.md "Scene file"): its JSON read and checked against the contract.
// Above the truth (host/reference): a light whose reflection cannot reach the floor is left out
// of the peak-irradiance check, and only the reflection's reach says which.

#include "scene.hpp"

#include <string>

namespace srefl {

// Parses and validates a scene's JSON text; throws SceneError on any violation of the contract.
Scene parse_scene(const std::string& json_text);
// Reads the file, then parse_scene; a missing or unreadable file is a SceneError too.
Scene load_scene(const std::string& path);
// A scene file's text, at most `limit` bytes (SceneError past it, or if it cannot be read).
std::string read_scene_text(const std::string& path, size_t limit = kSceneMaxBytes);

}  // namespace srefl
