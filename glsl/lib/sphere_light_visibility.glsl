// srefl_sphere_light_visibility: the fraction of a light sphere seen from F that a blocking
// sphere leaves visible (a soft shadow of the direct light; docs/physics.md "Occlusion" and
// "Lights with a size").
//   F       the receiver point
//   L, rho  the light's center and radius (> 0)
//   C, r    the blocking sphere's center and radius
// Returns 1 - the overlap of the two discs the spheres subtend seen from F, in the plane across
// the light's direction (an orthographic view of the unit sphere of directions): radii
// rho/|L - F| and r/|C - F| (the caps' sines, exact for the light's), centers |u x w|/(|u| |w|)
// apart (the sine of the angle between the directions), by srefl_disc_overlap_fraction. Right to
// second order in the angles (the blocker's cap is foreshortened by the cosine of its offset).
// No trigonometry: GLSL leaves asin's and atan's precision open (Mesa llvmpipe's atan errs by
// 3.4e-6 rad, which cost an angle-based form 1e-2 of the fraction in float32). 1 where the
// blocker's center is farther from F than the light's, behind F, or F is inside it.
// The direct irradiance is then the point formula at L times this. Ignored besides: the cosine's
// variation over the light's disc. Error against a quadrature over the light's visible directions
// (tests/unit/test_light_visibility.cpp, LightVisibility.SphereErrorTable).
// Measured (LightVisibility.SphereErrorTable, floor points across the penumbra, light 2 over
// the floor, blocker halfway: mean |error| / max |error|; the max at 1e-2 is the quadrature grid's):
//   rho/|L - F|   1e-2            3e-2            0.1             0.3
//   r = rho       2.3e-5/1.1e-4   1.7e-4/7.8e-4   1.9e-3/7.3e-3   2.4e-2/4.0e-2
//   r = 3 rho     8.2e-5/6.5e-4   7.1e-4/4.9e-3   6.5e-3/2.1e-2
// The error grows as (angle)^2: the orthographic view's foreshortening of the blocker's cap and
// the cosine across the light. Float32 against this twin: <= 3.1e-6 (DirectShadows_GL).
// Error: float32 <= 1.1e-6 abs (of the fraction, 64^2 maps over the shadow, the light 2 over the
//   floor, rho/|L - F| 0.01 to 0.3, a sphere of radius rho and 3 rho halfway); model <= 4.6e-2 abs
//   (of the fraction against a quadrature over the light's directions, 20^2 maps and a line of 61
//   points across each through the blocker's foot, the same cases, worst at 0.3);
//   measured by HeaderErrors_GL.sphere_light_visibility
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_LIGHT_VISIBILITY
#define SREFL_SPHERE_LIGHT_VISIBILITY
#include "lib/disc_overlap_fraction.glsl"
float srefl_sphere_light_visibility(vec3 F, vec3 L, float rho, vec3 C, float r) {
    vec3 u = L - F, w = C - F;
    float du = length(u), dw = length(w);
    if (dw >= du || dw <= r || dot(u, w) <= 0.0) return 1.0;
    float g = length(cross(u, w)) / (du * dw);
    return 1.0 - srefl_disc_overlap_fraction(g, min(rho / du, 1.0), r / dw);
}
#endif
