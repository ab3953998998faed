// The real-time floor pass's pixel footprint on the floor (docs/physics.md, "Filtered edges"):
// compiled in only where the pass filters the flat mirrors' edges. The pass's main computes the
// footprint where derivatives are defined (uniform control flow: the floor position's steps in
// the camera view, the grid cell in a map) and hands it here; the per-kind terms read it.
// Host inputs: none (the terms' macros name srefl_pixel_footprint_x, _y).

vec3 srefl_pixel_footprint_x;  // the floor-position step of one pixel along the screen's x [m]
vec3 srefl_pixel_footprint_y;  // ... along its y

float srefl_floor_reflected(vec3 F);

// srefl_floor_reflected(F) with the edges filtered over the pixel's footprint. The screen maps to
// the floor by a homography: the pixel offset s (in pixels, |s.x|, |s.y| <= 1/2) lands at
//   F(s) = F + (s.x Fx + s.y Fy) / D,   D = 1 + s.g,
// with Fx, Fy the exact steps at the pixel's center and g the relative change per pixel of the
// floor point's 1/depth (0 in a map, which is orthographic).
// SREFL_HOST_FOOTPRINT_MAX_STRIPS > 1 (a view that grazes the floor somewhere): a footprint longer
// than SREFL_HOST_FOOTPRINT_STRIP_ASPECT times its width is split along its longer step into K
// equal strips of the screen, K = ceil(aspect / SREFL_HOST_FOOTPRINT_STRIP_ASPECT), at most
// SREFL_HOST_FOOTPRINT_MAX_STRIPS, aspect = |longer step|^2 / |Fx x Fy|. One evaluation takes the
// field at the footprint's center and one edge profile across all of it; at grazing views the
// footprint is up to ~60 times longer than wide, the field changes along it by ~10 %, and an edge
// pixel's covered part sits off its center. Strip k is filtered at its center s_k, F(s_k), with
// the steps there, dF/ds = (Fx - (F(s) - F) g.x) / D and likewise for y, its own one shortened by
// K; the pixel's E is the strips' mean (equal shares of the screen). A degenerate footprint (a
// zero step, or two parallel ones) gets K = 1 or the cap, never a division by zero; D is held
// >= 1/8 for a pixel across the horizon, whose far part the floor's plane does not meet. The loop
// is a do-while: llvmpipe runs a loop's body once even where no lane enters it, so a first
// strip outside the loop (or a branch around it) would cost one more evaluation everywhere.
// SREFL_HOST_FOOTPRINT_MAX_STRIPS == 1: one evaluation at F (a map, a view from above).
// Host inputs: SREFL_HOST_FOOTPRINT_MAX_STRIPS (int), SREFL_HOST_FOOTPRINT_STRIP_ASPECT (float,
// where MAX_STRIPS > 1).
float srefl_floor_reflected_filtered(vec3 F, vec3 Fx, vec3 Fy, vec2 g) {
#if SREFL_HOST_FOOTPRINT_MAX_STRIPS > 1
    const float most = float(SREFL_HOST_FOOTPRINT_MAX_STRIPS);
    bool y_longer = dot(Fy, Fy) > dot(Fx, Fx);
    float length2 = y_longer ? dot(Fy, Fy) : dot(Fx, Fx);
    float area = length(cross(Fx, Fy));
    float strips = 1.0;
    if (length2 > SREFL_HOST_FOOTPRINT_STRIP_ASPECT * area)
        strips = min(ceil(length2 / max(SREFL_HOST_FOOTPRINT_STRIP_ASPECT * area, length2 / most)), most);
    float E = 0.0;
    int count = int(strips);
    int k = 0;
    do {
        float t = (float(k) + 0.5) / strips - 0.5;
        vec2 s = y_longer ? vec2(0.0, t) : vec2(t, 0.0);
        float D = max(1.0 + dot(s, g), 0.125);
        vec3 d = (s.x * Fx + s.y * Fy) / D;
        vec3 Jx = (Fx - d * g.x) / D;
        vec3 Jy = (Fy - d * g.y) / D;
        srefl_pixel_footprint_x = y_longer ? Jx : Jx / strips;
        srefl_pixel_footprint_y = y_longer ? Jy / strips : Jy;
        E += srefl_floor_reflected(F + d);
    } while (++k < count);
    return E / strips;
#else
    srefl_pixel_footprint_x = Fx;
    srefl_pixel_footprint_y = Fy;
    return srefl_floor_reflected(F);
#endif
}
