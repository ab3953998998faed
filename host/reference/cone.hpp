// Double-precision reference for the mirror cone: the outer side surface of a right circular
// frustum, unit axis `axis` through C, radius r0 at C - axis h/2 and r1 at C + axis h/2 (r0, r1 >= 0,
// not both 0; docs/physics.md "Cones"). The functions with a GLSL twin in glsl/lib/ (srefl_<name>)
// take the same parameters in the same order. Precondition: the light is outside the frustum
// (scene loading rejects a light within the radius at its axial coordinate, within the height).
#pragma once
#include <glm/vec3.hpp>

namespace srefl::ref {

// The generator at azimuth phi (u = cos phi e1 + sin phi e2, e1, e2 unit and perpendicular to the
// axis): P = C - (h/2) axis + r0 u its r0 end, d = h axis + (r1 - r0) u to its r1 end, and the outward
// unit normal n = (u - k axis)/sqrt(1 + k^2), k = (r1 - r0)/h = tan(beta), the same all along it.
// A reflection point on it is a flat mirror's in that tangent plane: with L' = L - 2((L - P).n) n,
// F -> L' meets the generator's line where the coplanarity (L' - P).((F - P) x d) = 0 holds,
// with a = (L - P).n > 0 and b = (F - P).n > 0 (L and F on the outer side). Solved as: at the point
// S = P + sigma e of the line (e = d/|d|) where the path L -> S -> F is shortest (the unfolding,
// sigma = l + (f - l) lp/(lp + fp), l and f the projections of L - P and F - P on e, lp and fp
// their distances from the line), the bisector of the unit directions to L and F has no part
// across the generator: g = (unit(L - S) + unit(F - S)).(n x e) = 0 (well conditioned at grazing
// incidence, in float32 too, where the plane crossing's ratio b/(a + b) of two small heights is
// not). S lies on the frustum where sigma/|d| is in [0, 1].
struct ConeReflection {
    bool found;
    glm::dvec3 S;
    glm::dvec3 n;   // the outward unit normal at S
    glm::dvec3 u1;  // the unit generator direction (the principal direction of curvature 0)
    double kappa;   // the other principal curvature, cos(beta)/r(S)
};

// The azimuth windows where L and F are both on the outer side of the tangent plane (each point's
// side is an arc of azimuths about its own, of half-width acos(rho/|w_perp|), rho the cone's radius
// at its axial level and |w_perp| its distance from the axis): their intersection, 0 to 3
// intervals [lo, hi] (2 at most in fact; one when either arc is the whole circle).
int cone_outer_windows(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                       double lo[3], double hi[3]);

// The exact reflection point for receiver point F: g(phi)'s sign changes over kConeScanSteps equal
// steps of each window (g is smooth; a window as narrow as a receiver next to the surface sees is
// scanned as finely as a wide one), bisected to double's resolution of phi; the first root whose
// point lies on the frustum (its other roots lie on the generators' lines beyond the rims or past
// the apex: docs/physics.md "Cones"). found = false where there is none.
constexpr int kConeScanSteps = 64;
ConeReflection cone_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1,
                                     double h);

// The ray tube's spread after a mirror with principal curvatures 0 (along u1) and kappa (across):
// with s = |S - L|, t = |F - S|, p = s + t, v the unit incident direction and cos_i = |v.n|, the
// reflected tube's cross-section grows as det(I + t Q), Q = I/s + 2 cos_i kappa w w^T (the
// wavefront's curvature after reflection, |w|^2 = (1 - (v.u1)^2)/cos_i^2), so
// E_perp = R I cos_i / (p (p cos_i + 2 s t kappa (1 - (v.u1)^2))) (docs/physics.md "Cones"; r0 = r1
// is the cylinder's E_perp). E = E_perp max(N.(S - F), 0)/t on a receiver at F with unit normal N.
// 0 where there is no reflection. Checked against a finite-difference Jacobian of the traced ray
// map (tests/unit/test_cone_reference.cpp).
double cone_irradiance_receiver(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                double r0, double r1, double h, double R);

// E at the receiver (F, unit normal N): cone_irradiance_receiver, and 0 where the light is at or
// under the floor (L.y <= 0), as every object's; the twin of srefl_cone_irradiance_exact_at.
double cone_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                double r0, double r1, double h, double R);

// E(F) on the floor (N = (0, 1, 0)): the twin of srefl_cone_irradiance_exact.
double cone_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis, double r0,
                             double r1, double h, double R);

// Whether the segment a-b meets the frustum's side surface (its blocking test, as the cylinder's:
// a path crossing the side). The side is |q_perp| = r0 + k (q.axis + h/2), |q.axis| <= h/2,
// q = x - C: a quadratic along the segment.
bool segment_meets_cone(glm::dvec3 a, glm::dvec3 b, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h);

// The line origin + t d against the side surface: its roots t within the height and on the
// frustum's nappe (0 to 2, unordered, any sign): segment_meets_cone's, cone_ray_roots' and the
// camera view's hits.
int cone_line_roots(glm::dvec3 origin, glm::dvec3 d, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                    double t[2]);
// The ray origin + t d, t > 0: the parameters t of its crossings of the side surface, ascending
// (0 to 2; the cone's quadratic |q_perp| = r0 + k (q.axis + h/2), the roots within the height
// and on the frustum's nappe). The photon tracer's and the tests' traced rays, written from the
// ray's roots (no GLSL twin).
int cone_ray_roots(glm::dvec3 origin, glm::dvec3 d, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                   double t[2]);
// The outward unit normal at a point X of the side surface.
glm::dvec3 cone_normal_at(glm::dvec3 X, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h);

// cone_reflection_point's residual at one azimuth, for the concave face's solver
// (cone_faces.hpp): the generator (its r0 end P, d to its r1 end, outward unit normal n),
// a = (L - P).n and b = (F - P).n, the shortest path's point S = P + along d on its line and g.
struct ConeResidual {
    glm::dvec3 P, d, n;
    double a, b, along, g;
};
// The azimuths' frame (e1, e2 as cone_reflection_point takes them), the slope k and cos(beta),
// made once for many azimuths.
struct ConeResidualFrame {
    glm::dvec3 e1, e2;
    double k, norm;
};
ConeResidualFrame cone_residual_frame(glm::dvec3 axis, double r0, double r1, double h);
ConeResidual cone_residual(double phi, const ConeResidualFrame& frame, glm::dvec3 F, glm::dvec3 L, glm::dvec3 C,
                           glm::dvec3 axis, double r0, double r1, double h);
// The azimuth windows where L and F are both on the inner side of the tangent plane ((X - P).n < 0):
// each point's inner arc is the complement of its outer one (cone_outer_windows), the whole circle
// for a point inside the cone's extension at its level. 0 to 2 intervals [lo, hi]; a single one
// of length 2 pi where both arcs are the whole circle (then g is periodic over it).
int cone_inner_windows(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                       double lo[3], double hi[3]);

}  // namespace srefl::ref
