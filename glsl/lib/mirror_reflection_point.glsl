// srefl_mirror_reflection_point: where the path of the light reflected by a flat mirror to F
// leaves the mirror's plane (docs/physics.md "Occlusion"): the crossing of the segment F -> L'
// with the plane, L' the virtual light (srefl_mirror_virtual_light).
//   F   the receiver point
//   L   the light
//   P   a point of the mirror's plane, n its unit normal (either side)
// Returns (S, 1); (0, 0) where F and L' are not strictly on opposite sides of the plane (there is
// no reflected path). Whether S lies inside the outline is the irradiance's business, not this
// one's: the caller asks only where the term is lit. sF / (sF - sL') has opposite signs above
// and below, so no cancellation. Twin: ref::mirror_reflection_point (reference/occlusion.hpp).
// Error: float32 <= 1.7e-6 of-scene (2e4 random planes, the light and the receiver within 4, both
//   1e-3 or more off the plane); model 0 (exact);
//   measured by HeaderErrors_GL.mirror_reflection_point
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_MIRROR_REFLECTION_POINT
#define SREFL_MIRROR_REFLECTION_POINT
#include "lib/mirror_virtual_light.glsl"
vec4 srefl_mirror_reflection_point(vec3 F, vec3 L, vec3 P, vec3 n) {
    vec3 Lv = srefl_mirror_virtual_light(L, P, n);
    float sF = dot(F - P, n), sL = dot(Lv - P, n);
    bool crosses = (sF > 0.0 && sL < 0.0) || (sF < 0.0 && sL > 0.0);
    return crosses ? vec4(F + (sF / (sF - sL)) * (Lv - F), 1.0) : vec4(0.0);
}
#endif
