// srefl_mirror_footprint_width: the width, along an in-plane unit direction u of a flat mirror's
// plane, of a pixel's footprint on the floor carried onto that plane by the projection from the
// virtual light (docs/physics.md, "Filtered edges"): the half-width of the uniform disc of the
// same variance, which the closed forms of lights with a size take as their trace's radius.
//   Fx, Fy  the pixel's footprint on the floor: the floor-position steps of one pixel along the
//           screen's x and y (dFdx, dFdy of F; a map's grid cell: (dx, 0, 0) and (0, 0, dz))
//   v       L' - F, from the floor point to the virtual light
//   n       the plane's unit normal; a = (L - P).n, b = (F - P).n (a b > 0: both on one side)
//   u       the in-plane unit direction across the edge
// Returns h [m] with h^2 = ((dQx.u)^2 + (dQy.u)^2)/3. The line from L' through F meets the plane
// at Q0 = F + s v, s = b/(a + b); moving F by dF moves Q0 by dQ = (1 - s) dF + v a (dF.n)/(a + b)^2
// (the homothety about L' along F -> L', with the plane's tilt). A pixel's box, projected on u, is
// uniform with variance (dQx.u^2 + dQy.u^2)/12; a uniform disc of radius h projects to a
// semicircle of variance h^2/4. Matching the variances lets the pixel's blur and the light's trace
// add in quadrature (variances of independent blurs add). Twin: srefl::ref::mirror_footprint_width.
// Error: float32 <= 2.3e-5 rel (2e4 random footprints 1e-4 to 1 wide, planes within 60 deg of
//   horizontal, a and b 0.01 to 3); model 0 (exact: the footprint's first-order image);
//   measured by HeaderErrors_GL.mirror_footprint_width
#ifndef SREFL_MIRROR_FOOTPRINT_WIDTH
#define SREFL_MIRROR_FOOTPRINT_WIDTH
float srefl_mirror_footprint_width(vec3 Fx, vec3 Fy, vec3 v, vec3 n, float a, float b, vec3 u) {
    float s = b / (a + b);
    float g = a / ((a + b) * (a + b)) * dot(v, u);
    float wx = (1.0 - s) * dot(Fx, u) + g * dot(Fx, n);
    float wy = (1.0 - s) * dot(Fy, u) + g * dot(Fy, n);
    return sqrt((wx * wx + wy * wy) / 3.0);
}
#endif
