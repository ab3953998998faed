// srefl_photon_floor_sphere: where a photon from the light, reflected once by a mirror sphere,
// meets the floor y = 0 (the brute force, docs/physics.md "Brute force").
//   L  the light; d the photon's unit direction
//   C  the sphere's center, r its radius (L outside the sphere)
// Returns (x, z, 1) on the floor, or (0, 0, 0) if the photon misses the sphere, meets it under
// the floor, or leaves it going up. Positions relative to an origin (ox, 0, oz) on the floor near C
// (y the height over the floor).
// Intersection as Ray Tracing Gems ch. 7: the discriminant as r^2 - |oc - b d|^2 (no b^2 - c
// cancellation), the near root as c/q (no -b - sqrt cancellation).
#ifndef SREFL_PHOTON_FLOOR_SPHERE
#define SREFL_PHOTON_FLOOR_SPHERE
vec3 srefl_photon_floor_sphere(vec3 L, vec3 d, vec3 C, float r) {
    vec3 oc = L - C;
    float b = dot(oc, d);
    vec3 h = oc - b * d;
    float disc = r * r - dot(h, h);
    float t = (dot(oc, oc) - r * r) / (sqrt(max(disc, 0.0)) - b);
    vec3 rel = oc + t * d;                  // S - C
    vec3 m = rel / r;
    vec3 o = d - 2.0 * dot(d, m) * m;       // law of reflection
    float y = C.y + rel.y;                  // S.y
    float s = -y / min(o.y, -1e-30);
    bool ok = disc >= 0.0 && b < 0.0 && L.y > 0.0 && y > 0.0 && o.y < 0.0;
    return ok ? vec3(C.x + rel.x + s * o.x, C.z + rel.z + s * o.z, 1.0) : vec3(0.0);
}
#endif
