// The real-time floor pass's pixel footprint on the floor (docs/physics.md, "Filtered edges"):
// compiled in only where the pass filters the flat mirrors' edges. The pass's main computes the
// footprint where derivatives are defined (uniform control flow: the floor position's steps in
// the camera view, the grid cell in a map) and hands it here; the per-kind terms read it.
// Host inputs: none (the terms' macros name srefl_pixel_footprint_x, _y).

vec3 srefl_pixel_footprint_x;  // the floor-position step of one pixel along the screen's x [m]
vec3 srefl_pixel_footprint_y;  // ... along its y

float srefl_floor_reflected(vec3 F);

// A footprint longer than SREFL_FOOTPRINT_TAP_ASPECT times its width is split into taps, at most
// SREFL_FOOTPRINT_MAX_TAPS. One evaluation takes the field at the footprint's center and one edge
// profile across all of it; at grazing views the footprint is up to ~25 times longer than wide,
// the field changes along it by ~10 %, and an edge pixel's covered part sits off its center.
// Chosen on the camera view's grazing cases (tests/gl/test_filtered_edge.cpp): aspect 3 and 8
// taps reach what aspect 1 and 16 taps do at 3 degrees (1.0 %), at most 8 evaluations a pixel.
#define SREFL_FOOTPRINT_TAP_ASPECT 3.0
#define SREFL_FOOTPRINT_MAX_TAPS 8.0

// srefl_floor_reflected(F) with the edges filtered over the pixel's footprint. The screen maps to
// the floor by a homography: the pixel offset s (in pixels, |s.x|, |s.y| <= 1/2) lands at
//   F(s) = F + (s.x Fx + s.y Fy) / D,   D = 1 + s.g,
// with Fx, Fy the exact steps at the pixel's center and g the relative change per pixel of the
// floor point's 1/depth (0 in a map, which is orthographic). The pixel is split along its longer
// step into K equal strips of the screen, K = ceil(aspect / SREFL_FOOTPRINT_TAP_ASPECT) (capped),
// aspect = |longer step|^2 / |Fx x Fy|; strip k is filtered at its center s_k, F(s_k), with
// the steps there, dF/ds = (Fx - (F(s) - F) g.x) / D and likewise for y, its own one shortened
// by K; the pixel's E is the strips' mean (equal shares of the screen). A footprint of aspect
// <= SREFL_FOOTPRINT_TAP_ASPECT (a map's square cell, a view from above) is one evaluation at F,
// as without the split. A degenerate footprint (a zero step, or two parallel ones) gets K = 1 or
// the cap, never a division by zero; D is held >= 1/8 for a pixel across the horizon, whose far
// part the floor's plane does not meet.
float srefl_floor_reflected_filtered(vec3 F, vec3 Fx, vec3 Fy, vec2 g) {
    bool y_longer = dot(Fy, Fy) > dot(Fx, Fx);
    float length2 = y_longer ? dot(Fy, Fy) : dot(Fx, Fx);
    float area = length(cross(Fx, Fy));
    float taps = 1.0;
    if (length2 > SREFL_FOOTPRINT_TAP_ASPECT * area)
        taps = min(ceil(length2 / max(SREFL_FOOTPRINT_TAP_ASPECT * area, length2 / SREFL_FOOTPRINT_MAX_TAPS)),
                   SREFL_FOOTPRINT_MAX_TAPS);
    float E = 0.0;
    int count = int(taps);
    for (int k = 0; k < count; ++k) {
        float t = (float(k) + 0.5) / taps - 0.5;
        vec2 s = y_longer ? vec2(0.0, t) : vec2(t, 0.0);
        float D = max(1.0 + dot(s, g), 0.125);
        vec3 d = (s.x * Fx + s.y * Fy) / D;
        vec3 Jx = (Fx - d * g.x) / D;
        vec3 Jy = (Fy - d * g.y) / D;
        srefl_pixel_footprint_x = y_longer ? Jx : Jx / taps;
        srefl_pixel_footprint_y = y_longer ? Jy / taps : Jy;
        E += srefl_floor_reflected(F + d);
    }
    return E / taps;
}
