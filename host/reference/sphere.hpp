// Double-precision reference for the mirror sphere (paper section III.B; docs/physics.md "Sphere").
// The functions with a GLSL twin in glsl/lib/ (srefl_<name>) take the same parameters in the same
// order. Precondition everywhere: the light is outside the sphere, D = |L - C| > r.
// Positions may be given relative to any origin that keeps y (the floor is y = 0); the exact
// solver works on the differences L - C and F - C, so large coordinates do not cancel.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace srefl::ref {

// Where the cone of tangent rays from L touches the sphere (docs/physics.md "Tangency circle"):
// with V = L - C, D = |V|: center C + (r^2/D^2) V, radius r sqrt(D^2 - r^2)/D, plane normal V/D.
struct TangencyCircle {
    glm::dvec3 center;
    double radius;
    glm::dvec3 normal;  // unit, pointing from C towards L
};
TangencyCircle sphere_tangency(glm::dvec3 L, glm::dvec3 C, double r);

// The two tangent points from L in the plane of L, C and the direction in_plane (docs/physics.md,
// vector form): T+- = C + (r^2/D^2) V +- (r sqrt(D^2 - r^2)/D^2) Vperp, Vperp being in_plane
// orthogonalised against V and scaled to length D. No singular case: if in_plane is parallel to
// V (the plane is undefined), some direction perpendicular to V is used.
void sphere_tangent_points(glm::dvec3 L, glm::dvec3 C, double r, glm::dvec3 in_plane,
                           glm::dvec3& t_plus, glm::dvec3& t_minus);

// The paper's eq. (8) AS PRINTED, in the plane z = 0 with the circle's center at (0, d) and r = 1
// assumed: k1,2 = +-sqrt(-4 (1 - xl^2)(1 - (yl - d)^2)) / (2 (1 - xl^2)). Returns (k1, k2) with
// k1 the + branch. It drops the X Y term of the correct form (see sphere_tangent_slopes) and is
// right only for xl = 0. Where its sqrt argument is negative (e.g. |xl| < 1 and |yl - d| < 1: the
// light beside the circle rather than below it) it has no value: both components are NaN.
// Kept only so tests can show where the printed formula breaks.
glm::dvec2 sphere_tangent_slopes_paper(double xl, double yl, double d);

// The corrected slope form (docs/physics.md errata): slopes k of the tangent lines y = k x + l from the
// light at (X, Y) relative to the center to the circle of radius r:
// k = (X Y +- r sqrt(X^2 + Y^2 - r^2)) / (X^2 - r^2); returns (+ branch, - branch).
// Singular at |X| = r, where one tangent is vertical: that branch is returned as +-inf (a
// vertical line has no slope) and the other, a 0/0 of this form, as NaN (its true value,
// (Y^2 - r^2)/(2 X Y), needs the conjugate form: this one cannot give it). Near |X| = r that
// branch loses digits to cancellation. NaN for a light inside the circle (no tangents).
// Use sphere_tangent_points; this exists for the tests.
glm::dvec2 sphere_tangent_slopes(double X, double Y, double r);

// The paper model's virtual light: L mirrored in the plane of the tangency circle,
// L'_paper = C - (1 - 2 r^2/D^2) V (docs/physics.md "The paper's model").
glm::dvec3 sphere_virtual_light_paper(glm::dvec3 L, glm::dvec3 C, double r);

// E(F) by the paper's model: the disc bounded by the tangency circle as a planar mirror
// (center Ct, normal V/D, radius rt), i.e. disc_coverage and point_irradiance of circle.hpp.
double sphere_irradiance_paper(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, double r,
                               double R);

// The same model at any receiver (F, unit normal N): the tangency disc is a flat mirror seen from
// anywhere, so its aperture test stands and only the cosine is N's (docs/physics.md, "Any
// receiver"). It does not test F inside the sphere (the disc lies inside it): receiver_irradiance
// does. sphere_irradiance_paper is this with N = (0, 1, 0).
double sphere_irradiance_paper_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, double r,
                                  double R);

// The floor points of the paper model's patch: the tangency circle (n_points around it) and its
// center projected from L'_paper onto y = 0. bounded: every ray from L'_paper through the
// tangency circle goes down to the floor from a point above it (decided analytically from the
// circle's lowest and highest points, not from the samples), so the patch is a closed conic
// (an ellipse). Otherwise boundary holds only the samples whose rays hit the floor, possibly
// none. center is the projection of the tangency circle's center when that ray hits the floor;
// when it does not, center is the floor point straight below the tangency circle's center.
struct SpherePatchPaper {
    bool bounded;
    glm::dvec3 center;
    std::vector<glm::dvec3> boundary;
};
SpherePatchPaper sphere_patch_paper(glm::dvec3 L, glm::dvec3 C, double r, int n_points);

// The exact reflection point S on the sphere for floor point F (docs/physics.md "Physically exact",
// Alhazen's problem), found as the bracketed root of f(alpha) by the Illinois method to ~1e-15
// in alpha. found = false where there is none: F in the sphere's geometric shadow, F inside the
// sphere, or no point of the sphere visible from both L and F (a cos(alpha) > r and
// b cos(phi - alpha) > r both needed). S is meaningless when found is false.
struct SphereReflection {
    bool found;
    glm::dvec3 S;
};
SphereReflection sphere_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, double r);

// The in-plane problem the sphere and the cylinder share (docs/physics.md "Physically exact",
// "Cylinder"): a circle of radius r around the origin, the light at (a, 0), the receiver at
// f = (fx, fy) with fy >= 0. Returns the unit normal m at the reflection point S = r m seen from
// both (a m.x > r and f.m > r), by the Illinois root of f(alpha) to ~1e-15; (0, 0) where there is
// none (shadow, a <= r or |f| <= r). Twin of glsl/lib/alhazen_reflection_normal.glsl (which takes
// Halley steps instead).
glm::dvec2 alhazen_reflection_normal(double a, glm::dvec2 f, double r);

// The same in 3-D vectors: V = L - C and w = F - C (for a cylinder, their parts perpendicular to
// its axis); S is returned relative to C, in the plane of V and w.
SphereReflection alhazen_reflection_point_relative(glm::dvec3 V, glm::dvec3 w, double r);

// E(F) [W/m^2] reflected by the mirror sphere, exact (Coddington's equations, docs/physics.md):
// 1/s_t = 1/s + 2/(r cos(thi)), 1/s_s = 1/s + 2 cos(thi)/r,
// E_perp = R I s_t s_s / (s^2 (s_t + t)(s_s + t)), E = E_perp (S.y - F.y)/t.
// 0 where there is no reflection, where S is not above F, or where the light is at or under the
// floor (L.y <= 0). Never NaN or Inf for finite input with D > r.
double sphere_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, double r,
                               double R);

// The same at any receiver (F, unit normal N): E = E_perp max(N.(S - F), 0)/t (docs/physics.md,
// "Any receiver"). The solver (the plane of L, C, F, the arcs seen from L and from F, the shadow)
// is the receiver's and never assumed F on the floor; the floor enters only through L.y > 0.
// sphere_irradiance_exact is this with N = (0, 1, 0) (bit for bit: N.(S - F) is S.y - F.y exactly).
double sphere_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, double r,
                                  double R);

}  // namespace srefl::ref
