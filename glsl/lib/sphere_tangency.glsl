// srefl_sphere_tangency: where the cone of tangent rays from the light touches a sphere, the rim
// of the lit cap (docs/physics.md, "Sphere": the tangency disc).
//   L  the light's position, outside the sphere (|L - C| > r)
//   C  the sphere's center, r its radius [scene units]
// Returns (center, radius) of the tangency disc: center C + (r^2/D^2) V, radius
// r sqrt(D^2 - r^2)/D, with V = L - C, D = |V|. Its plane's unit normal is V/D.
// Error: float32 <= 5.2e-7 of-scene (over |L - C|; 2e4 lights 1.01 r to 20 r from the center);
//   model 0 (exact); measured by HeaderErrors_GL.sphere_tangency
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_TANGENCY
#define SREFL_SPHERE_TANGENCY
vec4 srefl_sphere_tangency(vec3 L, vec3 C, float r) {
    vec3 V = L - C;
    float k = r * r / dot(V, V);  // r^2/D^2 < 1
    return vec4(C + k * V, r * sqrt(max(1.0 - k, 0.0)));  // r sqrt(D^2 - r^2)/D = r sqrt(1 - k)
}
#endif
