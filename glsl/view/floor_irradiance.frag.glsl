// The camera view's floor irradiance, per fragment, linear: E [W/m^2] of the terms
// compiled in (srefl_floor_reflected), plus the lights' direct irradiance where
// srefl_view_shading.z > 0. Written to a float target that the floor's full-screen draw and each
// bounded term's footprint draw add to (additive blending); view/floor_shade.frag.glsl then
// shades and tone-maps it. Host inputs: those of glsl/floor/reflected.glsl, SREFL_HOST_IN(location).
#include "lib/point_irradiance.glsl"
#include "view/view_block.glsl"

SREFL_HOST_IN(0) vec3 srefl_view_position;
SREFL_HOST_OUT(0) vec4 srefl_frag_irradiance;

void main() {
    vec3 F = vec3(srefl_view_position.x, 0.0, srefl_view_position.z);
    float E = srefl_floor_reflected(F);
    if (srefl_view_shading.z > 0.0) {
        for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k) {
            E += srefl_point_irradiance(F, srefl_light[k].xyz, srefl_light[k].w);
        }
    }
    srefl_frag_irradiance = vec4(E, 0.0, 0.0, 1.0);
}
