// The real-time floor pass's pixel footprint on the floor (docs/physics.md, "Filtered edges"):
// compiled in only where the pass filters the flat mirrors' edges. The pass's main computes the
// footprint where derivatives are defined (uniform control flow: dFdx, dFdy of the floor position
// in the camera view, the grid cell in a map) and hands it here; the per-kind terms read it.
// Host inputs: none (the terms' macros name srefl_pixel_footprint_x, _y).

vec3 srefl_pixel_footprint_x;  // the floor-position step of one pixel along the screen's x [m]
vec3 srefl_pixel_footprint_y;  // ... along its y

float srefl_floor_reflected(vec3 F);

// srefl_floor_reflected(F) with the edges filtered over the footprint Fx, Fy.
float srefl_floor_reflected_filtered(vec3 F, vec3 Fx, vec3 Fy) {
    srefl_pixel_footprint_x = Fx;
    srefl_pixel_footprint_y = Fy;
    return srefl_floor_reflected(F);
}
