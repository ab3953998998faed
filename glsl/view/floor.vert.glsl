// The camera view's floor: one quad on y = 0 drawn as a 4-vertex triangle strip, no vertex
// attributes. Hands its origin-relative world position to floor.frag.glsl.
// Host inputs: SREFL_HOST_VERTEX_ID, SREFL_HOST_OUT(location).
#include "view/view_block.glsl"

SREFL_HOST_OUT(0) vec3 srefl_view_position;

void main() {
    int i = SREFL_HOST_VERTEX_ID;  // strip order: (x0, z0), (x1, z0), (x0, z1), (x1, z1)
    vec3 p = vec3((i & 1) == 0 ? srefl_view_floor.x : srefl_view_floor.z, 0.0,
                  (i & 2) == 0 ? srefl_view_floor.y : srefl_view_floor.w);
    srefl_view_position = p;
    gl_Position = srefl_view_clip * vec4(p, 1.0);
}
