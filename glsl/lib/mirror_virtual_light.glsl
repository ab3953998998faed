// srefl_mirror_virtual_light: the light mirrored in a planar mirror's plane (docs/physics.md: the disc's virtual light).
//   L  the light's position
//   P  a point of the mirror's plane (the disc's center)
//   n  the plane's unit normal (either orientation)
// Returns L' = L - 2((L - P).n) n. A planar mirror's reflection is the light of a point source at
// L' seen through the mirror as an aperture.
// Error: float32 <= 5.8e-7 of-scene (2e4 random planes, the light within 4); model 0 (exact);
//   measured by HeaderErrors_GL.mirror_virtual_light
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_MIRROR_VIRTUAL_LIGHT
#define SREFL_MIRROR_VIRTUAL_LIGHT
vec3 srefl_mirror_virtual_light(vec3 L, vec3 P, vec3 n) {
    return L - 2.0 * dot(L - P, n) * n;
}
#endif
