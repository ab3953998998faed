// The camera view's shadows of the direct light by mirror cylinders: 0 where the segment from F to
// the light's center crosses a cylinder's side surface, else 1 (docs/physics.md "Occlusion"). Hard
// for a light with a size too: no soft-shadow closed form for a cylinder yet. The block is
// floor/cylinders.glsl's. Host inputs: SREFL_HOST_CYLINDER_COUNT (>= 1).
#include "lib/segment_meets_cylinder.glsl"
float srefl_view_cylinders_visibility(vec3 F, vec3 L) {
    for (int k = 0; k < SREFL_HOST_CYLINDER_COUNT; ++k)
        if (srefl_segment_meets_cylinder(F, L, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz,
                                         srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w))
            return 0.0;
    return 1.0;
}
