// The camera view's objects: perfect mirrors (disc and polygon: both faces; sphere; cylinder) shaded with a simple
// environment: the view ray reflected about the normal, looked up in a sky/ground gradient, times
// the reflectance. The light's marker (srefl_mirror_kind 2) is plain emission. Display-linear
// colours. Host inputs: SREFL_HOST_IN(location), SREFL_HOST_OUT(location); mirror_block.glsl's.
#include "view/sky_gradient.glsl"
#include "view/srgb_encode.glsl"
#include "view/mirror_block.glsl"

SREFL_HOST_IN(0) vec3 v_position;
SREFL_HOST_IN(1) vec3 v_normal;
SREFL_HOST_OUT(0) vec4 frag_color;

void main() {
    vec3 colour;
    if (srefl_mirror_kind == 2) {
        colour = vec3(1.0, 0.92, 0.7);
    } else {
        vec3 view = normalize(v_position - srefl_mirror_eye.xyz);
        vec3 n = normalize(v_normal);
        n = dot(n, view) > 0.0 ? -n : n;  // the face the camera sees; both faces of a disc mirror
        colour = srefl_mirror_reflectance * srefl_sky_gradient(reflect(view, n)) + vec3(0.02);
    }
    frag_color = vec4(srefl_srgb_encode(colour), 1.0);
}
