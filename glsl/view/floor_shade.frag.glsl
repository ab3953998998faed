// The camera view's floor from its irradiance target (view/floor_irradiance.frag.glsl):
// radiance albedo/pi * E at the fragment's pixel, exposed, tone-mapped, sRGB-encoded, as
// view/floor.frag.glsl shades it (linear where srefl_view_shading.w > 0). GL 3.3 (the view pass's target): the sampler's unit is set by
// the host.
#include "view/view_block.glsl"
#include "view/reinhard.glsl"
#include "view/srgb_encode.glsl"
#include "lib/constants.glsl"

uniform sampler2D srefl_view_irradiance;  // R: E [W/m^2], one texel a pixel
SREFL_HOST_IN(0) vec3 srefl_view_position;
SREFL_HOST_OUT(0) vec4 srefl_frag_color;

void main() {
    float E = texelFetch(srefl_view_irradiance, ivec2(gl_FragCoord.xy), 0).x;
    float radiance = srefl_view_shading.x * SREFL_INV_PI * E;  // albedo/pi * E
    srefl_frag_color = srefl_view_shading.w > 0.0
                           ? vec4(vec3(radiance), 1.0)
                           : vec4(srefl_srgb_encode(srefl_reinhard(vec3(radiance * srefl_view_shading.y))), 1.0);
}
