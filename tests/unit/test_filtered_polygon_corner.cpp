// polygon_irradiance_filtered at a corner: its coverage is the share of one ellipse (the light's
// trace and the pixel's footprint in quadrature) inside the outline. Checked against an
// independent route for a pixel's footprint alone (a light of radius 1e-5: its trace and weight
// are ~1e-7 of the blur): the ellipse rebuilt from its supports (mirror_footprint_width towards
// three directions fixes the 2x2 form S, h^2 = u^T S u), sampled on a 1400 x 1400 lattice of the
// unit disc mapped by a square root of S, each sample tested against the polygon's edges. The
// lattice's share is off by at most ~perimeter x cell / area ~ 1e-3, far less as its errors along
// the boundary cancel: measured 5.8e-6, bound 2e-4. Summing the per-edge losses, as the closed
// form did before, is off by up to the corner's share at the vertex (a quarter of the blur at a
// square's corner): it fails here. And without a footprint it is polygon_irradiance_sized.
#include "reference/circle.hpp"
#include "reference/filtered_edge.hpp"
#include "reference/polygon.hpp"
#include "reference/sized_light.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using glm::dvec3;

TEST(FilteredPolygonCorner, CoverageIsTheBlurEllipseClippedByTheOutline) {
    const dvec3 n = glm::normalize(dvec3(0.2, -1.0, 0.1)), P{0.0, 2.0, 0.0}, L{0.1, 1.0, 0.2};
    const dvec3 e1 = glm::normalize(glm::cross(n, dvec3(0, 0, 1))), e2 = glm::cross(n, e1);
    std::array<dvec3, 16> V{};
    const double corner[4][2] = {{-0.6, -0.5}, {0.7, -0.4}, {0.5, 0.6}, {-0.4, 0.5}};
    for (int i = 0; i < 4; ++i) V[i] = P + corner[i][0] * e1 + corner[i][1] * e2;
    const double rho = 1e-5;
    const dvec3 Fx{0.04, 0.0, 0.01}, Fy{-0.008, 0.0, 0.06};  // a coarse, skewed pixel
    const dvec3 Lv = srefl::ref::mirror_virtual_light(L, P, n);
    const double a = glm::dot(L - P, n);
    int tested = 0;
    double worst = 0.0;
    for (int vertex = 0; vertex < 4; ++vertex)
        for (int step = -3; step <= 3; ++step) {
            // Floor points whose Q0 runs through the vertex, along the corner's bisector.
            const dvec3 Vc = V[vertex], in = glm::normalize(0.5 * (V[(vertex + 1) % 4] + V[(vertex + 3) % 4]) - Vc);
            const dvec3 Q = Vc + 0.005 * step * in;
            const dvec3 F = Lv + (Lv.y / (Lv.y - Q.y)) * (Q - Lv);
            const dvec3 v = Lv - F;
            const double b = glm::dot(F - P, n);
            auto h2 = [&](dvec3 u) {
                const double w = srefl::ref::mirror_footprint_width(Fx, Fy, v, n, a, b, u);
                return w * w;
            };
            // S from the supports towards e1, e2 and (e1 + e2)/sqrt 2.
            const double S11 = h2(e1), S22 = h2(e2), S12 = h2(glm::normalize(e1 + e2)) - 0.5 * (S11 + S22);
            const double l11 = std::sqrt(S11), l21 = S12 / l11, l22 = std::sqrt(S22 - l21 * l21);
            const int N = 1400;
            long inside = 0, total = 0;
            for (int i = 0; i < N; ++i)
                for (int j = 0; j < N; ++j) {
                    const double zx = -1.0 + (2.0 * i + 1.0) / N, zy = -1.0 + (2.0 * j + 1.0) / N;
                    if (zx * zx + zy * zy > 1.0) continue;
                    ++total;
                    const dvec3 X = Q + (l11 * zx) * e1 + (l21 * zx + l22 * zy) * e2;
                    bool in_poly = true;
                    for (int e = 0; e < 4 && in_poly; ++e)
                        in_poly = glm::dot(glm::cross(V[(e + 1) % 4] - V[e], X - V[e]), n) * glm::dot(glm::cross(V[1] - V[0], V[2] - V[1]), n) >= 0.0;
                    inside += in_poly;
                }
            const double want = double(inside) / double(total);
            const double E = srefl::ref::polygon_irradiance_filtered(F, {0, 1, 0}, Fx, Fy, L, 1.0, rho, P, n, V, 4, 1.0);
            const double got = E / srefl::ref::point_irradiance(F, Lv, 1.0);
            EXPECT_NEAR(got, want, 2e-4) << "vertex " << vertex << " step " << step;
            worst = std::max(worst, std::abs(got - want));
            tested += want > 0.02 && want < 0.98;
        }
    std::printf("filtered polygon corner: worst |coverage - lattice| %.2e over %d partial points\n", worst, tested);
    EXPECT_GE(tested, 16);  // most points have the corner inside the blur
}

// No footprint: the sized closed form (the same trace, weight and overlap, by another frame).
TEST(FilteredPolygonCorner, NoFootprintIsTheSizedForm) {
    const dvec3 n = glm::normalize(dvec3(0.2, -1.0, 0.1)), P{0.0, 2.0, 0.0}, L{0.1, 1.0, 0.2};
    const dvec3 e1 = glm::normalize(glm::cross(n, dvec3(0, 0, 1))), e2 = glm::cross(n, e1);
    std::array<dvec3, 16> V{};
    for (int i = 0; i < 5; ++i) V[i] = P + 0.6 * std::cos(1.2566 * i) * e1 + 0.5 * std::sin(1.2566 * i) * e2;
    int partial = 0;
    for (double rho : {0.01, 0.1, 0.3})
        for (double x = -3.0; x <= 3.0; x += 0.0371)
            for (double z = -3.0; z <= 3.0; z += 0.0413) {
                const dvec3 F{x, 0.0, z};
                const double sized = srefl::ref::polygon_irradiance_sized(F, {0, 1, 0}, L, 1.0, rho, P, n, V, 5, 1.0);
                const double filtered =
                    srefl::ref::polygon_irradiance_filtered(F, {0, 1, 0}, dvec3(0.0), dvec3(0.0), L, 1.0, rho, P, n, V, 5, 1.0);
                EXPECT_NEAR(filtered, sized, 1e-12 * std::max(sized, 1e-3)) << rho << " " << x << " " << z;
                const double point = srefl::ref::point_irradiance(F, srefl::ref::mirror_virtual_light(L, P, n), 1.0);
                partial += sized > 1e-3 * point && sized < 0.999 * point;
            }
    EXPECT_GT(partial, 500);  // penumbrae, corners among them
}

}  // namespace
