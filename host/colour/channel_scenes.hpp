// A colour scene as three grey ones (docs/physics.md, "Colour"): every formula is linear in the
// light's intensity and the mirror's reflectance, so channel c of a colour output is the grey
// pipeline's output for the scene whose lights have intensity I * color[c] and whose objects
// have channel c's reflectance and Fresnel values. A grey scene is its own single channel.
#pragma once
#include "floor_grid.hpp"
#include "scene.hpp"

#include <array>
#include <functional>
#include <vector>

namespace srefl {

// Channel c (0 red, 1 green, 2 blue) of `scene` as a grey scene (colour false).
Scene channel_scene(const Scene& scene, int c);

// The scenes the grey pipeline runs: one for a grey scene (the scene itself, unchanged), three
// for a colour one.
std::vector<Scene> channel_scenes(const Scene& scene);

// A map per channel: the grey map of each channel scene, in order.
std::vector<Image> channel_maps(const Scene& scene, const std::function<Image(const Scene&)>& grey_map);

}  // namespace srefl
