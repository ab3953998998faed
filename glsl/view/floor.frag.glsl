// The camera view's floor, per fragment: a Lambertian floor's radiance albedo/pi * E, with E the
// direct irradiance of every light (I cos(theta)/d^2, docs/physics.md "Setting") plus the reflected
// irradiance of the same composed functions the floor map evaluates (srefl_floor_reflected, one
// evaluation at the fragment's center). Exposed, tone-mapped, sRGB-encoded. Where the host
// defines SREFL_HOST_DIRECT_VISIBILITY(F, L, light), each light's direct term is multiplied by it:
// the fraction of the light that the objects leave visible from F (its shadows; glsl/view/shadow_*.glsl).
// Host inputs: those of glsl/floor/reflected.glsl, SREFL_HOST_IN(location), SREFL_HOST_DIRECT_VISIBILITY.
#include "lib/point_irradiance.glsl"
#include "view/view_block.glsl"
#include "view/reinhard.glsl"
#include "view/srgb_encode.glsl"

SREFL_HOST_IN(0) vec3 srefl_view_position;
SREFL_HOST_OUT(0) vec4 srefl_frag_color;

void main() {
    vec3 F = vec3(srefl_view_position.x, 0.0, srefl_view_position.z);
    float E = srefl_floor_reflected(F);
    if (srefl_view_shading.z > 0.0) {
        for (int k = 0; k < SREFL_HOST_LIGHT_COUNT; ++k) {
#ifdef SREFL_HOST_DIRECT_VISIBILITY
            E += srefl_point_irradiance(F, srefl_light[k].xyz, srefl_light[k].w) *
                 SREFL_HOST_DIRECT_VISIBILITY(F, srefl_light[k].xyz, k);
#else
            E += srefl_point_irradiance(F, srefl_light[k].xyz, srefl_light[k].w);
#endif
        }
    }
    float radiance = srefl_view_shading.x * 0.31830988618 * E;  // albedo/pi * E
    srefl_frag_color = vec4(srefl_srgb_encode(srefl_reinhard(vec3(radiance * srefl_view_shading.y))), 1.0);
}
