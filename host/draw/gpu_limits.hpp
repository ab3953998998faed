// The floor shader's limits that a scene which loads can still pass on the GPU (docs/usage.md
// "Limits"): the occlusion masks and block, and the light x disc and light x sphere pair blocks
// that the driver's GL_MAX_UNIFORM_BLOCK_SIZE bounds. The packers (draw/pack_blocks.cpp,
// gl/scene_uniforms.cpp) would throw only after the occlusion table and the shader are built
// (minutes for a large scene); the commands ask here first, from the scene's counts alone, and
// refuse with exit 2 before any work. `--cpu` has none of these limits. GL-free.
#pragma once
#include "method.hpp"
#include "scene.hpp"

#include <cstddef>
#include <string>

namespace srefl {

// "FIELD: what is wrong" for the first of these limits the scene passes when its floor shader
// draws with `method` (splat: the GPU splat, which has no floor shader: none), or "" where none.
// Counted over all the scene's lights and objects: an upper bound of what a pass draws after
// culling, so a scene that fits here fits every pass. max_block_bytes: the
// context's GL_MAX_UNIFORM_BLOCK_SIZE; 0 leaves the pair blocks unchecked (no context yet).
std::string gpu_limit_error(const Scene& scene, Method method, std::size_t max_block_bytes);
// Its two parts: the occlusion masks and block (every pair of objects counted), the pair blocks.
std::string occlusion_limit_error(const Scene& scene, Method method);
std::string pair_limit_error(const Scene& scene, Method method, std::size_t max_block_bytes);

}  // namespace srefl
