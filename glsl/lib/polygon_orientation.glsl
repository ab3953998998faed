// srefl_polygon_orientation: the winding of a convex polygon about its plane's normal, +1 or -1,
// so that orientation * cross(n, V[i+1] - V[i]) points into the polygon for every edge (the sign of
// its area vector along n; the closed forms of lights with a size, the filtered edge and the light's
// visibility clip a disc against each edge's half-plane).
//   P  a point of the plane, n its unit normal (either sign)
//   V  the vertices V[0..count) in order, either winding (.xyz), 3 <= count <= 16
// Twin: srefl::ref::polygon_orientation.
// Error: float32 0 (wrong 0 over 200 random convex polygons of 3 to 16 vertices, 1e-3 to 1e3
//   across, planes of any tilt, either winding); model 0 (exact);
//   measured by HeaderErrors_GL.polygon_orientation
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_ORIENTATION
#define SREFL_POLYGON_ORIENTATION
float srefl_polygon_orientation(vec3 P, vec3 n, vec4 V[16], int count) {
    vec3 area = vec3(0.0);
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        area += cross(V[i].xyz - P, V[j].xyz - P);
    }
    return dot(area, n) > 0.0 ? 1.0 : -1.0;
}
#endif
