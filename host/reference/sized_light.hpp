// Closed forms for lights with a size (docs/physics.md, "Lights with a size"). Each has a GLSL
// twin in glsl/lib/ (srefl_<name>) with the same parameters in the same order. Their error
// against the exact integral (sized_light_exact.hpp) is measured in
// tests/unit/test_sized_light_closed.cpp, which prints the table.
#pragma once
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>

namespace srefl::ref {

// theta - sin(theta) cos(theta) (a circular segment's area over r^2) for the half-angle theta in
// [0, pi], from s = sin(theta) >= 0 and the signed c = cos(theta): for s <= 0.01 and c > 0 the
// series s^3 (2/3 + s^2/5 + 3 s^4/28 + 5 s^6/72 + 35 s^8/704), else atan2(s, c) - s c; to ~1e-12
// relative. The GLSL twin takes the series up to s = 0.3 (truncation <= 4e-7) and its own atan
// (half-angle steps): float32 acos(c) - c s cancels, and GLSL's trigonometry has no stated precision.
double circular_segment(double s, double c);

// (d^2 + ri^2 - rj^2)/(2 d): the signed distance from circle i's center to the common chord of
// two crossing circles d > 0 apart, with the two largest of d, ri, rj subtracted first (exact in
// floating point), so nearly coincident circles and a small circle on a large rim do not cancel.
double disc_overlap_chord_offset(double d, double ri, double rj);

// The fraction of circle 1 (radius r1, its center at distance d from circle 2's) that lies
// inside circle 2 (radius r2): the two-circle lens area over pi r1^2. Fast paths without
// trigonometry: wholly inside (1), wholly outside (0), circle 2 inside circle 1 (r2^2/r1^2);
// a partial overlap is two circular_segment calls (the half-chord from the triangle's area by
// the stable Heron form; no cosine near 1 is formed). r1 = 0: a point test (1 if d <= r2).
double disc_overlap_fraction(double d, double r1, double r2);

// The weighted fraction of a circle (radius h > 0, its center at the origin) that lies in a disc
// of radius rc whose rim passes at signed distance t from the origin (t > 0: the origin inside),
// the disc's center along +x: Integral over the lens of (1 + slope x - curv |xi|^2) over the same
// over the circle, clamped to [0, 1]. The lens is two circular segments on the common chord (its
// offset from t, (h^2 - t (2 rc - t))/(2 d), d = rc - t: no d - rc is formed, so a small circle on
// a huge disc keeps its digits); its first moment is d A2 (A2: the disc's segment), its polar
// moment h^2 A1/2 + y^3 x1/3 + (rc^2/2 + d^2) A2 + y^3 x2/3 - 4 d y^3/3 (y the half-chord; past rc =
// 30 h the disc's sliver as A2 (x1^2 + y^2/5)). Fast paths, exact: t >= h gives 1, t <= -h gives 0.
// slope = curv = 0 is the lens's area fraction (disc_overlap_fraction at d = rc - t).
double disc_rim_fraction(double t, double h, double rc, double slope, double curv);

// A mirror disc's rim seen from F in the chart of the cone's tangent plane (the gnomonic chart
// about the unit axis w: a direction omega ~ w + xi, xi perpendicular to w): where the rim point
// P - r u lands (xi), the unit inward normal nu of the rim's image there and its curvature kappa
// (>= 0; the image of a line is a line, so kappa is the rim's own bend seen through the
// projection), and k = w.(P - r u - F) (> 0 where the chart holds the point). u: a unit vector in
// the disc's plane (unit normal n, center P, radius r). From the chart's first and second
// derivatives along the rim; no trigonometry. GLSL returns mat3(xi, nu, vec3(kappa, k, 0)).
struct DiscRimGnomonic {
    glm::dvec3 xi, nu;
    double kappa, k;
};
DiscRimGnomonic disc_rim_gnomonic(glm::dvec3 F, glm::dvec3 w, glm::dvec3 P, glm::dvec3 n, double r, glm::dvec3 u);

// E(F) at the receiver (F, N) from a light of radius rho by the disc (center P, unit normal n,
// radius r, reflectance R): the point formula at L' times the share of the light's cone that
// passes the aperture, Integral over cone and aperture of N.omega d omega over the same over the
// cone (exact: the cone wholly above N's horizon gives the point formula at L'). Fast paths, exact:
// the cone's trace on the plane (cone_trace_ellipse) lies within its semi-major axis A of its
// center C, so |C - P| + A <= r gives the point formula, |C - P| - A >= r gives 0. Else, in the
// cone's gnomonic chart (disc_rim_gnomonic, taken at the rim point nearest C) the cone is the
// circle of radius tan(beta) about the origin, exactly, and the integrand N.omega d omega is
// (N.w)(1 + N.xi/(N.w))(1 + |xi|^2)^-2 d xi: linear but for a radial term 2 |xi|^2 <= 2 tan^2(beta);
// the rim's image is taken as its osculating circle there; disc_rim_fraction integrates the
// weight (1 + slope x)(1 - 2 |xi|^2) over the lens. A rim point behind the chart (k <= 0) or a light far
// larger than the disc (|C - P| + r <= B, the disc inside the trace's inscribed circle, or a cap
// wider than 1.75 osculating radii, kappa tan(beta) > 1.75) falls back to the lens of the trace's support circle in the mirror's plane (the stability
// catalog's sized_huge_under, rho/D = 1). rho = 0 is
// circle_irradiance_exact_at (up to the aperture test's rounding at the rim).
// Ignored: the osculating circle's departure from the rim's image over the cap (third order),
// the weight's cubic terms, N's horizon cutting the cone (grazing receivers).
double circle_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                               glm::dvec3 P, glm::dvec3 n, double r, double R);

// The fraction of a disc of radius h whose center is at signed distance t from a line (t > 0:
// inside the half-plane) that lies in the half-plane: 1/2 + (x sqrt(1 - x^2) + asin x)/pi,
// x = t/h; computed as the circular_segment beyond the line (sine sqrt(1 - x^2), cosine |x|) over
// pi, from 1 where x > 0. 1 or 0 without trigonometry when |t| >= h. h = 0: a step.
double halfplane_disc_fraction(double t, double h);

// E(F) at the receiver (F, N) from a light of radius rho by a flat convex polygon (vertices
// V[0..count) in order, either winding, on the plane through P with unit normal n; the
// polygon's PolygonVertices): the point formula at L' times the weighted share of the cone's
// trace inside the outline. The trace is cone_trace_ellipse's (center X_c, semi-axes major,
// minor); h = sqrt((u.major)^2 + (u.minor)^2) its support towards an edge's inward normal u, t
// X_c's distance inside the edge. An edge with t <= -h gives 0; none with |t| < h gives 1; one
// gives halfplane_disc_fraction(t, h) (exact); two or more (a corner, a sliver) map the ellipse
// to the unit disc (X_c + major z1 + minor z2 -> z: the outline stays convex, areas keep their
// ratio) and disc_polygon_overlap gives the share and its first moment. The weight per unit area,
// (N.D)|n.D|/|D|^4 (D = X - F), is taken linear about X_c with gradient g = N/(N.D) - 4 D/|D|^2:
// the fraction is the share plus g's pull on the moment. Under 1e-6 it is 0 (a grazing trace).
// No trigonometry. Measured (SizedLightClosed.PolygonErrorTable: rel-L1 along a line across the
// patch, and along one from its center out through a vertex's image, against
// polygon_irradiance_sized_cone / max |error| over the peak):
//   rho/|L - P|            1e-3            1e-2            0.03            0.1             0.3
//   square, horizontal     1.2e-11/6.8e-9  1.2e-8/6.8e-7   3.3e-7/6.2e-6   1.2e-5/7.3e-5   3.5e-4/8.6e-4
//   square, at a corner    3.4e-9/4.1e-5   7.2e-8/7.6e-5   7.3e-7/1.9e-4   1.0e-5/9.3e-5   3.5e-4/9.0e-4
//   triangle, tilted       2.0e-11/1.4e-8  2.0e-8/1.4e-6   5.5e-7/1.3e-5   2.1e-5/1.7e-4   5.9e-4/2.2e-3
//   triangle, at a corner  1.3e-11/1.9e-8  1.3e-8/1.9e-6   3.5e-7/1.7e-5   1.5e-5/1.9e-4   6.1e-4/2.0e-3
// (the corner's max at 1e-3 and 1e-2 is the cone quadrature's: where the trace barely reaches
// past a vertex its azimuth samples miss the thin wedge, 0 where a Monte Carlo of the cone finds
// the closed form's share, 8.6e-5 against 8.4e-5.) Before: the per-edge losses summed about Q0
// (a corner's overlap counted twice) 1.1e-3/0.13 at a corner at 1e-2; the trace as its support
// circle about Q0 with a uniform weight 6.4e-4 at 0.1, 5.7e-3 at 0.3. What is left is the weight's
// curvature over the trace, growing as (rho/|L - P|)^3. Over a whole floor map
// (tests/gl/test_floor_sized_polygons.cpp, rel-L1): square 1.7e-7 at rho/D = 0.01, 1.5e-5 at 0.1,
// 7.8e-4 at 0.3; triangle tilted 1.0e-5 at 0.1; hexagon tilted 1.9e-7 at 0.03, 8.4e-6 at 0.1,
// 7.0e-4 at 0.3 (issue 11's 2e-3 to rho/D = 0.3).
double polygon_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                glm::dvec3 P, glm::dvec3 n, const std::array<glm::dvec3, 16>& V, int count,
                                double R);

// The paper's sphere model (its tangency disc as a flat mirror, sphere_irradiance_paper_at) with a
// light of a size: circle_irradiance_sized on the tangency disc (center C + (r^2/D^2)(L - C),
// unit normal (L - C)/D, radius r sqrt(D^2 - r^2)/D). Its error is the paper model's plus the disc
// closed form's on that disc (the table above). No test of F inside the sphere.
double sphere_irradiance_paper_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                     double r, double R);

// The exact sphere has no function of its own: its closed form is the point formula at the light's
// center (sphere_irradiance_exact on the floor, sphere_irradiance_exact_at for any receiver). The
// light's image in a convex mirror is small and the field smooth, so the error is the
// convolution's second-order term, growing as (rho/D)^2 (D = |L - C|); measured by
// SizedLightClosed.SpherePointAtCenterErrorTable against the surface integral (rel-L1 / max over peak):
//   rho/D     1e-3            1e-2            0.1             0.3
//   below     2.1e-7/2.2e-7   6.2e-5/6.6e-5   5.5e-3/5.8e-3   5.2e-2/5.6e-2
//   beside    2.4e-7/2.5e-7   3.4e-5/3.5e-5   3.4e-3/3.5e-3   3.2e-2/3.4e-2
// Past 1e-3 from rho/D ~ 0.04: the peak is flattened and the shadow's edge softened by the
// light's size, which the point formula cannot show.

}  // namespace srefl::ref
