// The camera view's per-object uniform block, shared by the mirror's vertex and fragment stages
// (host/gl/view_pass.cpp writes it once per draw, host/draw/pack_blocks.hpp's pack_mirror_block).
// Positions relative to the view's origin, as SreflView's.
// Host inputs: SREFL_HOST_BINDING_MIRROR (host/shader_interface.hpp), SREFL_HOST_UNIFORM_BLOCK(b).
#ifndef SREFL_GUARD_MIRROR_BLOCK
#define SREFL_GUARD_MIRROR_BLOCK
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_MIRROR) SreflMirror {
    vec4 srefl_mirror_center;       // xyz: center, w: radius
    vec4 srefl_mirror_normal;       // xyz: the disc's unit normal (kind 4: the axis)
    vec4 srefl_mirror_eye;          // xyz: the camera's position
    float srefl_mirror_reflectance; // R in [0, 1]
    int srefl_mirror_kind;          // 0 disc, 1 sphere, 2 the light's marker, 3 a flat fan, 4 a tube
    int srefl_mirror_count;         // kind 3: the fan's vertex count (3 to 16)
    float srefl_mirror_height;      // kind 4: the tube's height along srefl_mirror_normal
    vec4 srefl_mirror_vertex[16];   // kind 3: xyz the fan's vertices in order (the rest 0)
};
#endif
