// srefl_photon_floor_disc: where a photon from the light, reflected once by a mirror disc (both
// faces), meets the floor y = 0 (the brute force, docs/physics.md "Brute force").
//   L  the light; d the photon's unit direction
//   P  the disc's center, n its unit normal, r its radius
// Returns (x, z, 1) on the floor, or (0, 0, 0) if the photon misses the disc, meets it under the
// floor, or leaves it going up. Positions relative to an origin (ox, 0, oz) on the floor near P
// (y the height over the floor).
#ifndef SREFL_PHOTON_FLOOR_DISC
#define SREFL_PHOTON_FLOOR_DISC
vec3 srefl_photon_floor_disc(vec3 L, vec3 d, vec3 P, vec3 n, float r) {
    vec3 oc = L - P;
    float dn = dot(d, n);
    float t = -dot(oc, n) / (dn == 0.0 ? 1.0 : dn);  // the guard only keeps dn = 0 finite
    vec3 q = oc + t * d;                              // Q - P
    vec3 o = d - 2.0 * dn * n;                        // law of reflection
    float y = P.y + q.y;
    float s = -y / min(o.y, -1e-30);
    bool ok = dn != 0.0 && t > 0.0 && dot(q, q) <= r * r && L.y > 0.0 && y > 0.0 && o.y < 0.0;
    return ok ? vec3(P.x + q.x + s * o.x, P.z + q.z + s * o.z, 1.0) : vec3(0.0);
}
#endif
