// The footprint of one light x object term: the convex polygon on the floor outside
// which the term is zero (the host's ref::patch_footprint), drawn as a triangle fan of its
// corners with additive blending, so only the fragments that may be lit run the term. A
// drop-in vertex function: include it in a vertex shader, fill SreflFootprint, and draw
// GL_TRIANGLE_FAN with `corner count` vertices and no vertex attributes (docs/interface.md).
// Host inputs:
//   SREFL_HOST_FOOTPRINT_CORNERS    the corner array's length (host/shader_interface.hpp)
//   SREFL_HOST_BINDING_FOOTPRINT    SreflFootprint's binding
#ifndef SREFL_GUARD_FOOTPRINT
#define SREFL_GUARD_FOOTPRINT
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_FOOTPRINT) SreflFootprint {
    mat4 srefl_footprint_clip;  // clip coordinates from floor points relative to the pass's origin
    vec4 srefl_footprint_corner[SREFL_HOST_FOOTPRINT_CORNERS];  // xy: corner (x, z) [scene units], relative to the origin
};

// vertex: the fan's vertex index, 0 to the corner count - 1 (gl_VertexID). Returns its clip
// position; F: its floor point (x, 0, z) relative to the origin [scene units], for the
// fragment stage's interpolated floor position (a map pass, which finds F from gl_FragCoord,
// ignores it).
vec4 srefl_footprint_vertex(int vertex, out vec3 F) {
    F = vec3(srefl_footprint_corner[vertex].x, 0.0, srefl_footprint_corner[vertex].y);
    return srefl_footprint_clip * vec4(F, 1.0);
}
#endif
