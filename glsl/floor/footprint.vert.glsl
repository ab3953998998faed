// The footprint pass's vertex shader: one term's footprint polygon as a triangle fan
// (floor/footprint.glsl), its floor position handed on as the camera view's floor vertex
// shader hands it (view/floor.vert.glsl); the map pass's fragment shader ignores it.
// Host inputs: those of floor/footprint.glsl, SREFL_HOST_VERTEX_ID, SREFL_HOST_OUT(location).
#include "floor/footprint.glsl"

SREFL_HOST_OUT(0) vec3 srefl_view_position;

void main() {
    gl_Position = srefl_footprint_vertex(SREFL_HOST_VERTEX_ID, srefl_view_position);
}
