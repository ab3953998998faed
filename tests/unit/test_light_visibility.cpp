// The soft-shadow closed forms (host/reference/light_visibility.hpp) against a quadrature over
// the light's visible directions: from F, directions in the cone to the light sphere on a grid
// uniform in solid angle (cos(theta) and phi midpoints), each weighted by its cosine on the floor
// receiver (N = (0, 1, 0)) and counted visible where its ray reaches the light sphere before the
// blocker (exact ray-sphere and ray-plane tests). The ratio to the unblocked integral is the
// direct irradiance's visible fraction. The grid (400 x 800) resolves the mean over the penumbra
// to ~1e-5 but a single point's fraction only to ~1e-3 (an indicator on a grid): the max column
// at rho/D = 1e-2 is the grid's. Bounds: the measured figures (printed) rounded up ~1.5x, at least
// 1.5e-3 (the grid).
// Receivers: 21 floor points across the penumbra, from the umbra's side to full light.
#include "reference/light_visibility.hpp"
#include "reference/polygon.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace {

using glm::dvec3;
using Blocked = std::function<double(dvec3 F, dvec3 dir)>;  // the blocker's hit distance along dir (inf: none)

double ray_sphere(dvec3 F, dvec3 d, dvec3 C, double r) {
    const dvec3 w = F - C;
    const double b = glm::dot(w, d), c = glm::dot(w, w) - r * r, disc = b * b - c;
    if (disc < 0.0) return INFINITY;
    const double t = -b - std::sqrt(disc);
    return t > 0.0 ? t : INFINITY;
}

double quadrature_visibility(dvec3 F, dvec3 L, double rho, const Blocked& blocker, int nt = 400, int np = 800) {
    const dvec3 u = glm::normalize(L - F);
    const dvec3 e1 = glm::normalize(glm::cross(u, std::abs(u.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
    const dvec3 e2 = glm::cross(u, e1);
    const double cos_max = std::sqrt(1.0 - rho * rho / glm::dot(L - F, L - F));
    double all = 0.0, seen = 0.0;
    for (int i = 0; i < nt; ++i) {
        const double ct = 1.0 - (1.0 - cos_max) * (i + 0.5) / nt, st = std::sqrt(1.0 - ct * ct);
        for (int j = 0; j < np; ++j) {
            const double phi = 2.0 * M_PI * (j + 0.5) / np;
            const dvec3 d = ct * u + st * (std::cos(phi) * e1 + std::sin(phi) * e2);
            const double w = std::max(d.y, 0.0);
            all += w;
            if (blocker(F, d) >= ray_sphere(F, d, L, rho)) seen += w;
        }
    }
    return all > 0.0 ? seen / all : 1.0;
}

struct Stat {
    double mean = 0.0, max = 0.0;
};

// Floor points along x from x0 to x1 (z = 0).
Stat compare(const std::function<double(dvec3)>& model, const std::function<double(dvec3)>& quad, double x0, double x1) {
    Stat s;
    for (int i = 0; i <= 20; ++i) {
        const dvec3 F(x0 + (x1 - x0) * i / 20.0, 0.0, 0.0);
        const double e = std::abs(model(F) - quad(F));
        s.mean += e / 21.0, s.max = std::max(s.max, e);
    }
    return s;
}

// The light at height 1 over the floor's origin shifted so the blocker sits between; the blocker
// halfway, its shadow's penumbra on the floor spans about x in [x_c - w, x_c + w].
TEST(LightVisibility, SphereErrorTable) {
    std::printf("sphere blocker: mean |error| / max |error| of the visible fraction\n  rho/|L-F|");
    const double rhos[] = {1e-2, 3e-2, 0.1, 0.3};
    for (double q : rhos) std::printf("   %-13.0e", q);
    std::printf("\n");
    for (double ratio : {1.0, 3.0}) {
        std::printf("  r = %.0f rho ", ratio);
        for (double q : rhos) {
            if (ratio * q * 2.0 >= 0.9) continue;  // the blocker would reach the floor
            const dvec3 L(0.0, 2.0, 0.0);
            const double rho = q * 2.0, r = ratio * rho;
            const dvec3 C(0.0, 1.0, 0.0);
            // The penumbra on the floor: the shadow's edge at x ~ r' = 2 (r +- rho) ... spans [0, 2 (r + rho)].
            const double x1 = 2.0 * (r + rho) * 1.2;
            auto model = [&](dvec3 F) { return srefl::ref::sphere_light_visibility(F, L, rho, C, r); };
            auto quad = [&](dvec3 F) { return quadrature_visibility(F, L, rho, [&](dvec3 P, dvec3 d) { return ray_sphere(P, d, C, r); }); };
            const Stat s = compare(model, quad, 0.0, x1);
            std::printf("   %.1e/%.1e", s.mean, s.max);
            const double bound = q <= 0.01 ? 1.5e-3 : q <= 0.03 ? 7.5e-3 : q <= 0.1 ? 3.5e-2 : 6e-2;
            EXPECT_LE(s.max, bound) << "rho/D " << q << " r/rho " << ratio;
        }
        std::printf("\n");
    }
}

double ray_disc(dvec3 F, dvec3 d, dvec3 P, dvec3 n, double r) {
    const double dn = glm::dot(d, n);
    if (dn == 0.0) return INFINITY;
    const double t = glm::dot(P - F, n) / dn;
    if (t <= 0.0) return INFINITY;
    const dvec3 x = F + t * d - P;
    return glm::dot(x, x) < r * r ? t : INFINITY;
}

TEST(LightVisibility, DiscErrorTable) {
    std::printf("disc blocker: mean |error| / max |error| of the visible fraction\n  rho/|L-F|");
    const double rhos[] = {1e-2, 3e-2, 0.1, 0.3};
    for (double q : rhos) std::printf("   %-13.0e", q);
    std::printf("\n");
    for (double tilt : {0.0, 0.4}) {
        std::printf("  tilt %.1f   ", tilt);
        for (double q : rhos) {
            const dvec3 L(0.0, 2.0, 0.0);
            const double rho = q * 2.0, r = 0.3;
            const dvec3 P(0.0, 1.0, 0.0), n = glm::normalize(dvec3(tilt, 1.0, 0.0));
            auto model = [&](dvec3 F) { return srefl::ref::disc_light_visibility(F, L, rho, P, n, r); };
            auto quad = [&](dvec3 F) { return quadrature_visibility(F, L, rho, [&](dvec3 Q, dvec3 d) { return ray_disc(Q, d, P, n, r); }); };
            const Stat s = compare(model, quad, 0.0, 2.0 * (r + rho) * 1.3);
            std::printf("   %.1e/%.1e", s.mean, s.max);
            const double bound = q <= 0.01 ? 1.5e-3 : q <= 0.03 ? 9e-3 : q <= 0.1 ? 3.2e-2 : 0.12;
            EXPECT_LE(s.max, bound) << "rho/D " << q << " tilt " << tilt;
        }
        std::printf("\n");
    }
}

// 11 floor points from a to b (half compare's, for time).
Stat compare_along(const std::function<double(dvec3)>& model, const std::function<double(dvec3)>& quad, dvec3 a, dvec3 b) {
    Stat s;
    for (int i = 0; i <= 10; ++i) {
        const dvec3 F = a + (b - a) * (i / 10.0);
        const double e = std::abs(model(F) - quad(F));
        s.mean += e / 11.0, s.max = std::max(s.max, e);
    }
    return s;
}

// A square of side 0.6 halfway: along a line through an edge's middle, and along the diagonal
// through a corner's shadow, where the trace meets two edges (the exact corner clip,
// polygon_trace_overlap; the per-edge losses summed had counted the corner's overlap twice:
// before, 3.0e-2/0.26 along the diagonal at every rho/D from 1e-2 to 0.1, a quarter of the light
// at the corner itself).
TEST(LightVisibility, PolygonErrorTable) {
    std::printf("square blocker (side 0.6): mean |error| / max |error|\n");
    const std::vector<dvec3> square{{-0.3, 1.0, -0.3}, {0.3, 1.0, -0.3}, {0.3, 1.0, 0.3}, {-0.3, 1.0, 0.3}};
    const srefl::ref::PolygonVertices V = srefl::ref::polygon_vertices(square);
    for (bool corner : {false, true}) {
        std::printf(corner ? "  through a corner  " : "  through an edge   ");
        for (double q : {1e-2, 3e-2, 0.1}) {
            const dvec3 L(0.0, 2.0, 0.0), P(0.0, 1.0, 0.0), n(0.0, 1.0, 0.0);
            const double rho = q * 2.0;
            auto model = [&](dvec3 F) { return srefl::ref::polygon_light_visibility(F, L, rho, P, n, V, 4); };
            auto quad = [&](dvec3 F) {
                return quadrature_visibility(F, L, rho, [&](dvec3 Q, dvec3 d) {
                    const double t = ray_disc(Q, d, P, n, 1.0);
                    const dvec3 x = Q + t * d;
                    return std::isfinite(t) && std::abs(x.x) < 0.3 && std::abs(x.z) < 0.3 ? t : INFINITY;
                });
            };
            // The corner's shadow at (0.6, 0, 0.6): the diagonal across its penumbra.
            const double w = 2.0 * rho * 1.3;
            const Stat s = corner ? compare_along(model, quad, dvec3(0.6 - w, 0.0, 0.6 - w), dvec3(0.6 + w, 0.0, 0.6 + w))
                                  : compare(model, quad, 0.0, 2.0 * (0.3 + rho) * 1.3);
            std::printf("  rho/D %.0e: %.1e/%.1e", q, s.mean, s.max);
            // Measured: edge 7.9e-5, 1.8e-3, 6.1e-3; corner 6.7e-4, 1.8e-3, 5.0e-3 (the max at 1e-2 the grid's).
            EXPECT_LE(s.max, q <= 0.01 ? 1.5e-3 : q <= 0.03 ? 3.5e-3 : 1.1e-2) << q << (corner ? " corner" : " edge");
        }
        std::printf("\n");
    }
}

}  // namespace
