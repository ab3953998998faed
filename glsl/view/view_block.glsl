// The camera view's own uniform block, shared by its floor's vertex and fragment stages
// (host/gl/view_pass.cpp writes it). Positions relative to the same origin as the scene's blocks.
// Host inputs: SREFL_HOST_BINDING_VIEW (host/shader_interface.hpp), SREFL_HOST_UNIFORM_BLOCK(b).
#ifndef SREFL_GUARD_VIEW_BLOCK
#define SREFL_GUARD_VIEW_BLOCK
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_VIEW) SreflView {
    mat4 srefl_view_clip;     // clip coordinates from origin-relative world coordinates
    vec4 srefl_view_floor;    // the floor quad on y = 0: x0, z0, x1, z1
    vec4 srefl_view_shading;  // x: floor albedo, y: exposure, z: 1 with the direct light, 0 without,
                              // w: 1 linear radiance out (a float target), 0 tone-mapped
};
#endif
