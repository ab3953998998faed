// The camera view's shadows of the direct light by mirror cones: 0 where the segment from F to
// the light's center crosses a cone's side surface, else 1 (docs/physics.md "Occlusion"). Hard
// for a light with a size too: no soft-shadow closed form for a cone yet. The block is
// floor/cones.glsl's. Host inputs: SREFL_HOST_CONE_COUNT (>= 1).
#include "lib/segment_meets_cone.glsl"
float srefl_view_cones_visibility(vec3 F, vec3 L) {
    for (int k = 0; k < SREFL_HOST_CONE_COUNT; ++k)
        if (srefl_segment_meets_cone(F, L, srefl_cone_center[k].xyz, srefl_cone_axis[k].xyz, srefl_cone_center[k].w,
                                     srefl_cone_material[k].y, srefl_cone_axis[k].w))
            return 0.0;
    return 1.0;
}
