// srefl_disc_rim_gnomonic: a mirror disc's rim seen from a receiver in the gnomonic chart of the
// light's cone (docs/physics.md, "Lights with a size"): a direction omega ~ w + xi, xi perpendicular
// to the cone's unit axis w (the chart is the cone's tangent plane at unit distance from F).
//   F  the receiver point, w the cone's unit axis (F -> L')
//   P  the disc's center, n its unit normal, r its radius
//   u  a unit vector in the disc's plane: the rim point is P - r u
// Returns mat3(xi, nu, vec3(kappa, k, 0)): where the rim point lands in the chart, the unit inward
// normal nu of the rim's image there, its curvature kappa (>= 0), and k = w.(P - r u - F) (> 0 where
// the chart holds the point). The chart is the projection from F, xi = Y/k - w for Y = X - F, so a
// line stays a line and kappa is the rim's own bend seen through it: from the first and second
// derivatives of xi along the rim X(phi) = P - r (u cos(phi) - (n x u) sin(phi)). No trigonometry.
// Float32 against the twin (tests/gl/test_disc_rim.cpp,
// llvmpipe): xi and nu 6.4e-7, kappa 2.2e-6 relative.
// Twin: srefl::ref::disc_rim_gnomonic (host/reference/sized_light.hpp).
// Error: float32 <= 1.5e-6 rel (xi and nu absolute, kappa and k over themselves; 5000 rims of
//   radius 0.3 to 1 seen from 2 below, the axis within 27 deg of the vertical); model 0 (exact);
//   measured by HeaderErrors_GL.disc_rim_gnomonic
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_DISC_RIM_GNOMONIC
#define SREFL_DISC_RIM_GNOMONIC
mat3 srefl_disc_rim_gnomonic(vec3 F, vec3 w, vec3 P, vec3 n, float r, vec3 u) {
    vec3 Y = P - r * u - F;
    vec3 Y1 = r * cross(n, u);
    vec3 Y2 = r * u;
    float k = dot(w, Y);
    float k1 = dot(w, Y1);
    float k2 = dot(w, Y2);
    vec3 xi = (Y - k * w) / k;
    vec3 xi1 = (Y1 - k1 * (xi + w)) / k;
    vec3 xi2 = (Y2 - 2.0 * k1 * xi1 - k2 * (xi + w)) / k;
    float sp2 = dot(xi1, xi1);
    vec3 inward = (u - dot(w, u) * (xi + w)) / k;  // the image of a step along u
    vec3 nu = normalize(inward - (dot(inward, xi1) / sp2) * xi1);
    return mat3(xi, nu, vec3(max(0.0, dot(xi2, nu) / sp2), k, 0.0));
}
#endif
