// The bytes of the floor shader's scene blocks for a draw list: what every host uploads, GL,
// Vulkan or WebGL alike (layouts in shader_interface.hpp, described in docs/interface.md). GL-free.
#pragma once
#include "draw/draw_list.hpp"
#include "shader_interface.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <vector>

namespace srefl {

struct PackedBlock {
    int binding;       // shader_interface.hpp's Binding
    const char* name;  // the GLSL block name
    std::vector<unsigned char> bytes;  // std140, exactly the block's size for the draw list's variant
};

// Past the arrays' limits (kMaxObjectsPerKind of a kind, kMaxLights lights).
struct BlockLimitError : std::length_error {
    using std::length_error::length_error;
};

// The scene blocks a variant of `drawn` declares (floor_block_layouts(block_counts(drawn)), same
// order), positions relative to `origin` (y = 0, so the floor stays y = 0), subtracted in double
// before the cast to float: float32 then keeps the scene's detail however far from the world
// origin it sits. The float values of positions the shader must not see cross a disc's or a
// polygon's plane or enter a sphere or a cylinder are guarded (draw/float_guard.hpp). sphere_cutoff: the epsilon of
// ref::sphere_cutoff_radius for the spheres' per-fragment early-out; 0: none (kNoCutoff).
// Throws BlockLimitError past the limits.
std::vector<PackedBlock> pack_floor_blocks(const DrawList& drawn, glm::dvec3 origin, double sphere_cutoff = 0.0);

// SreflLightSizes (the drawn lights' radii, one element at least): part of pack_floor_blocks
// where discs, polygons or spheres read it; the view pass adds it alone where only its direct
// shadows do.
PackedBlock pack_light_sizes_block(const DrawList& drawn);

// SreflGrid for a map of this grid, relative to `origin`.
PackedBlock pack_grid_block(const FloorGrid& grid, glm::dvec3 origin);

// SreflFootprint for one term's footprint (world (x, z) corners, at most kMaxFootprintCorners;
// unused ones zero), corners relative to `origin`, with the pass's clip matrix (clip from
// origin-relative world coordinates). Throws BlockLimitError past the limit.
PackedBlock pack_footprint_block(const std::vector<glm::dvec2>& corners, const glm::dmat4& clip, glm::dvec3 origin);

// SreflTrace for the camera view's rays at width x height pixels: the camera's frame
// (ref::camera_frame) with the eye relative to `origin` (subtracted in double, as the scene
// blocks), a reflected ray's start kTraceRayStart of the scene's size, the environment.
constexpr double kTraceRayStart = 1e-5;  // float32 rounds a hit point by ~6e-8 of the scene's size
PackedBlock pack_trace_block(const Scene& scene, glm::dvec3 origin, int width, int height);

// The counts the draw list's variant sizes its arrays by.
BlockCounts block_counts(const DrawList& drawn);

}  // namespace srefl
