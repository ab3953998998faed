// srefl_sphere_virtual_light_paper: the paper model's virtual light, the light mirrored in the
// plane of the tangency disc (docs/physics.md, "The paper's model").
//   L  the light's position, outside the sphere
//   C  the sphere's center, r its radius
// Returns L'_paper = C - (1 - 2 r^2/D^2) V, V = L - C, D = |V|.
// Error: float32 <= 4.6e-7 of-scene (over |L - C|; 2e4 lights 1.01 r to 20 r from the center);
//   model 0 (exact); measured by HeaderErrors_GL.sphere_virtual_light_paper
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_VIRTUAL_LIGHT_PAPER
#define SREFL_SPHERE_VIRTUAL_LIGHT_PAPER
vec3 srefl_sphere_virtual_light_paper(vec3 L, vec3 C, float r) {
    vec3 V = L - C;
    return C - (1.0 - 2.0 * r * r / dot(V, V)) * V;
}
#endif
