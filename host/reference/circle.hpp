// Double-precision reference for the mirror disc (paper section III.A; docs/physics.md "Circle").
// Every function here has a GLSL twin of the same name in glsl/lib/ (srefl_<name>), with the
// same parameters in the same order. Positions may be given relative to any origin; pass them
// relative to the disc's center P where large coordinates would cancel.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace srefl::ref {

// L' = L - 2((L - P).n) n: the light mirrored in the plane through P with unit normal n
// (docs/physics.md, "Circle"). Shared by the disc and the paper's sphere model, hence no object name.
glm::dvec3 mirror_virtual_light(glm::dvec3 L, glm::dvec3 P, glm::dvec3 n);

// The paper's closed form for a horizontal disc (eq. 2-3, generalized to any xp, zp, zl):
// h = d - yl, xs = xp - d (xl - xp)/h, zs = zp - d (zl - zp)/h, r1 = r (2d - yl)/h.
// Returns (xs, zs, r1); r1 = -1 (the sentinel) where no reflection reaches the floor
// (yl >= d: light at or above the disc; yl <= 0: light at or under the floor).
glm::dvec3 circle_patch_paper(glm::dvec3 L, glm::dvec3 P, double r);

// The paper's per-fragment test (forward): is floor point F inside the patch circle?
// It divides by h through circle_patch_paper, so it loses precision as h -> 0+.
double circle_coverage_paper(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, double r);

// The exact per-fragment aperture test (inverse, docs/physics.md "Two ways to evaluate it per fragment", 2.): map F back to the
// plane of the mirror disc (center P, unit normal n, radius r) along the ray to L' and test
// |Q - P| <= r there. F must be on the light's side of the plane. It divides by
// |(L - P).n| + |(F - P).n|, never by h alone. Returns 1 (lit) or 0.
double disc_coverage(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, glm::dvec3 n, double r);

// Irradiance at the receiver (F, unit normal N) from a point source of intensity I at Lv
// (docs/physics.md, "Any receiver"): I max(N.(Lv - F), 0)/|Lv - F|^3.
double point_irradiance_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Lv, double I);

// Irradiance at F from a point source of intensity I at Lv, counted with the cosine to the
// floor's normal (+y): I cos(theta) / |F - Lv|^2, cos(theta) = (Lv.y - F.y)/|Lv - F|, 0 if <= 0.
// point_irradiance_at with N = (0, 1, 0) (the same value bit for bit: N.v is v.y exactly).
double point_irradiance(glm::dvec3 F, glm::dvec3 Lv, double I);

// E at the receiver (F, unit normal N) of the disc, exact: R I max(N.(L' - F), 0)/|L' - F|^3
// where disc_coverage, else 0 (docs/physics.md, "Any receiver").
double circle_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                  double r, double R);

// E(F) of the disc on the floor, exact: R I cos(theta)/|F - L'|^2 inside the aperture, else 0.
// circle_irradiance_exact_at with N = (0, 1, 0).
double circle_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                               double r, double R);

// E(F) of a horizontal disc from its characteristic points: spot = circle_patch_paper(L, P, r),
// Lv = mirror_virtual_light(L, P, n), RI = R I. R I cos(theta)/|F - L'|^2 inside the patch circle.
double circle_irradiance_patch(glm::dvec3 F, glm::dvec3 spot, glm::dvec3 Lv, double RI);

// E(F) of a horizontal disc by the paper's forward test: circle_irradiance_patch of the
// characteristic points computed here. No normal parameter on purpose: the paper's form holds for
// horizontal discs only (n = (0, -1, 0) implied), so a tilted disc cannot be passed to it by
// mistake; use circle_irradiance_exact for those.
// circle_irradiance_paper_at with F.y = 0 and N = (0, 1, 0) (the same arithmetic).
double circle_irradiance_paper(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, double r, double R);

// The paper's forward test at any receiver (F, unit normal N) under a horizontal disc: eq. 2-3 on
// the horizontal plane through F (heights measured from F.y: d' = P.y - F.y, yl' = L.y - F.y,
// h = d' - yl'), which the reflected cone cuts in that circle, so it is exact for any F under the
// disc; 0 for F at or above the disc's plane or a light at or under the floor (L.y <= 0). A
// receiver above the light (yl' < 0) is lit where the cone reaches it. A light above the disc
// reflects upwards: the same construction mirrored (heights measured downwards from F.y), for F
// above the disc (the floor form's "no reflection reaches the floor" is this cone). Inside
// the circle R I max(N.(L' - F), 0)/|L' - F|^3 (docs/physics.md, "Any receiver").
double circle_irradiance_paper_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, double r,
                                  double R);

}  // namespace srefl::ref
