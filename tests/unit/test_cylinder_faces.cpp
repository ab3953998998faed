// The cylinder's concave face (docs/physics.md "Concave faces"): the reflection points against a
// ray traced through the law of reflection, the irradiance against a finite-difference Jacobian of
// the traced ray map (a route that shares nothing with the closed form but the geometry), the
// map against photons (chi^2), and the self-occlusion rule.
#include "reference/cylinder.hpp"
#include "reference/cylinder_faces.hpp"
#include "reference/floor_map.hpp"
#include "reference/photon_tracer.hpp"
#include "scene.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <optional>

namespace srefl {
namespace {

struct Ring {
    glm::dvec3 C{0.0, 0.25, 0.0}, axis{0.0, 1.0, 0.0};
    double r = 1.0, h = 0.5;
};

// The ray L + t d on its hit with the cylinder's face `inner`, reflected, to the floor: (x, z).
std::optional<glm::dvec2> traced_floor_point(const Ring& g, glm::dvec3 L, glm::dvec3 d, bool inner) {
    const glm::dvec3 oc = L - g.C;
    const glm::dvec3 op = oc - glm::dot(oc, g.axis) * g.axis, dp = d - glm::dot(d, g.axis) * g.axis;
    const double A = glm::dot(dp, dp), B = glm::dot(op, dp), c = glm::dot(op, op) - g.r * g.r;
    const double disc = B * B - A * c;
    if (disc < 0.0) return std::nullopt;
    const double t = (-B + (inner ? 1.0 : -1.0) * std::sqrt(disc)) / A;  // exit for the inner face
    const glm::dvec3 S = L + t * d;
    const glm::dvec3 m = (op + t * dp) / g.r;
    const glm::dvec3 out = d - 2.0 * glm::dot(d, m) * m;
    if (!(out.y < 0.0)) return std::nullopt;
    const glm::dvec3 F = S - (S.y / out.y) * out;
    return glm::dvec2(F.x, F.z);
}

// E of one path by the Jacobian of the map from the light's direction to the floor point:
// E = R I / |det d(F_x, F_z)/d(theta_1, theta_2)|, central differences.
double jacobian_irradiance(const Ring& g, glm::dvec3 L, glm::dvec3 S, bool inner, double I, double R) {
    const glm::dvec3 d0 = glm::normalize(S - L);
    const glm::dvec3 helper = std::abs(d0.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(d0, helper)), e2 = glm::cross(d0, e1);
    const double eps = 1e-6;
    auto at = [&](double a, double b) { return *traced_floor_point(g, L, glm::normalize(d0 + a * e1 + b * e2), inner); };
    const glm::dvec2 da = (at(eps, 0) - at(-eps, 0)) / (2 * eps), db = (at(0, eps) - at(0, -eps)) / (2 * eps);
    return R * I / std::abs(da.x * db.y - da.y * db.x);
}

TEST(CylinderFaces, PathsObeyTheLawOfReflectionAndLandOnF) {
    const Ring g;
    const glm::dvec3 L{2.5, 1.2, 0.7};
    int inner_paths = 0, max_paths = 0;
    for (int i = 0; i < 21; ++i)
        for (int j = 0; j < 21; ++j) {
            const glm::dvec3 F{-1.4 + 0.14 * i, 0.0, -1.4 + 0.14 * j};
            ref::CylinderPath p[4];
            const int n = ref::cylinder_paths(F, L, g.C, g.axis, g.r, g.h, p);
            max_paths = std::max(max_paths, n);
            for (int k = 0; k < n; ++k) {
                inner_paths += p[k].inner;
                const auto back = traced_floor_point(g, L, glm::normalize(p[k].S - L), p[k].inner);
                ASSERT_TRUE(back.has_value());
                // The traced ray lands on F to the solver's rounding (bisection to the last bit of phi).
                EXPECT_NEAR(back->x, F.x, 1e-9);
                EXPECT_NEAR(back->y, F.z, 1e-9);
            }
        }
    EXPECT_GT(inner_paths, 50);
    EXPECT_GE(max_paths, 2);
}

TEST(CylinderFaces, OuterRootIsTheConvexSolversPoint) {
    const Ring g;
    const glm::dvec3 L{2.5, 0.4, 0.7};  // under the rim: the outer face reflects to the floor
    int compared = 0;
    for (int i = 0; i < 15; ++i) {
        const glm::dvec3 F{1.2 + 0.1 * i, 0.0, -0.5 + 0.07 * i};
        const ref::CylinderReflection c = ref::cylinder_reflection_point(F, L, g.C, g.axis, g.r, g.h);
        ref::CylinderPath p[4];
        const int n = ref::cylinder_paths(F, L, g.C, g.axis, g.r, g.h, p);
        for (int k = 0; k < n; ++k)
            if (!p[k].inner && c.found) {
                EXPECT_NEAR(glm::length(p[k].S - c.S), 0.0, 1e-9);
                ++compared;
            }
    }
    EXPECT_GT(compared, 5);
}

TEST(CylinderFaces, InnerIrradianceMatchesTheFiniteDifferenceJacobian) {
    const Ring g;
    const glm::dvec3 L{2.5, 1.2, 0.7};
    const double I = 3.0, R = 0.9;
    int checked = 0;
    double worst = 0.0;
    for (int i = 0; i < 17; ++i)
        for (int j = 0; j < 17; ++j) {
            const glm::dvec3 F{-0.95 + 0.118 * i, 0.0, -0.95 + 0.118 * j};
            ref::CylinderPath p[4];
            const int n = ref::cylinder_paths(F, L, g.C, g.axis, g.r, g.h, p);
            for (int k = 0; k < n; ++k) {
                if (!p[k].inner) continue;
                // One path alone: a ring of this one path's S (the closed form sums paths).
                const double fd = jacobian_irradiance(g, L, p[k].S, true, I, R);
                double single = 0.0;
                {
                    const double st = p[k].s_perp + p[k].t_perp, kappa = glm::dot(F - L, g.axis) / st;
                    const double rc = g.r * p[k].cos_perp;
                    const glm::dvec3 dF = p[k].S - F;
                    single = R * I * rc / ((1 + kappa * kappa) * st * std::abs(rc * st - 2 * p[k].s_perp * p[k].t_perp)) *
                             dF.y / glm::length(dF);
                }
                if (!(fd < 1e4 * R * I)) continue;  // at a fold the difference quotient is not the limit
                worst = std::max(worst, std::abs(single - fd) / fd);
                ++checked;
            }
            // The sum is cylinder_inner_irradiance's (no occlusion: every inner path).
            double sum = 0.0;
            for (int k = 0; k < n; ++k)
                if (p[k].inner && F.y == 0.0) {
                    const glm::dvec3 dF = p[k].S - F;
                    const double st = p[k].s_perp + p[k].t_perp, kappa = glm::dot(F - L, g.axis) / st;
                    const double rc = g.r * p[k].cos_perp;
                    sum += R * I * rc / ((1 + kappa * kappa) * st * std::abs(rc * st - 2 * p[k].s_perp * p[k].t_perp)) *
                           dF.y / glm::length(dF);
                }
            EXPECT_DOUBLE_EQ(ref::cylinder_inner_irradiance(F, {0, 1, 0}, L, I, g.C, g.axis, g.r, g.h, R, false), sum);
        }
    EXPECT_GT(checked, 100);
    // Central differences at 1e-6: truncation ~1e-12 relative, rounding ~1e-16/1e-6 = 1e-10 of F's
    // size, amplified where the map nearly folds; 1e-5 leaves room for both.
    EXPECT_LT(worst, 1e-5);
}

Scene ring_scene(Side side, bool occlusion, glm::dvec3 L) {
    Scene s;
    Light l;
    l.position = L;
    l.intensity = 1.0;
    s.lights = {l};
    Object o;
    o.type = ObjectType::cylinder;
    o.center = {0.0, 0.25, 0.0};
    o.axis = {0.0, 1.0, 0.0};
    o.normal = o.axis;
    o.radius = 1.0;
    o.height = 0.5;
    o.side = side;
    s.objects = {o};
    s.occlusion = occlusion;
    return s;
}

TEST(CylinderFaces, BothIsOuterPlusInner) {
    const glm::dvec3 L{2.5, 1.2, 0.7};
    for (bool occ : {false, true})
        for (int i = 0; i < 40; ++i) {
            const glm::dvec3 F{-3.0 + 0.15 * i, 0.0, 0.9 - 0.05 * i};
            const double both = ref::floor_irradiance(ring_scene(Side::both, occ, L), Method::exact, F);
            const double outer = ref::floor_irradiance(ring_scene(Side::outer, occ, L), Method::exact, F);
            const double inner = ref::floor_irradiance(ring_scene(Side::inner, occ, L), Method::exact, F);
            EXPECT_DOUBLE_EQ(both, outer + inner) << F.x << " " << F.z;
        }
}

TEST(CylinderFaces, OwnWallBlocksALowRingsInside) {
    // A ring on the floor lit from outside and below its rim: every path into its inside crosses
    // the wall, so with occlusion the inside is dark; without, it is lit.
    const glm::dvec3 L{3.0, 0.3, 0.0};
    double lit_without = 0.0, lit_with = 0.0;
    for (int i = 0; i < 15; ++i)
        for (int j = 0; j < 15; ++j) {
            const glm::dvec3 F{-0.9 + 0.12 * i, 0.0, -0.6 + 0.085 * j};
            if (glm::length(F) > 0.95) continue;
            lit_without += ref::floor_irradiance(ring_scene(Side::inner, false, L), Method::exact, F);
            lit_with += ref::floor_irradiance(ring_scene(Side::inner, true, L), Method::exact, F);
        }
    EXPECT_GT(lit_without, 0.0);
    EXPECT_EQ(lit_with, 0.0);
}

// The floor map's pixel means against photons: chi^2 per pixel near 1 where photons are plenty.
void expect_photons_agree(const Scene& scene, const FloorGrid& grid, long long photons, double max_chi2) {
    const Image ref_map = ref::floor_map(scene, Method::exact, grid);
    const Image ph = ref::trace_photons(scene, grid, photons, 7);
    // Each pixel's photon count is Poisson: var(E) = E * (power per photon) / area.
    const glm::dvec3 L = scene.lights[0].position;
    (void)L;
    double chi2 = 0.0, sum_ref = 0.0, sum_ph = 0.0;
    int n = 0;
    // Per photon the weight is I Omega R / N / area; with the whole sphere of directions (the
    // light may sit inside the bounding sphere) Omega <= 4 pi: take the mean weight from the map.
    const double area = grid.dx() * grid.dz();
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i) {
            const double e = ref_map.at(i, j), p = ph.at(i, j);
            sum_ref += e * area, sum_ph += p * area;
        }
    // The photon weight w: every photon carries the same w (one pair, point light, constant R).
    const Object& o = scene.objects[0];
    const double D = glm::length(scene.lights[0].position - o.center), rb = std::hypot(o.radius, 0.5 * o.height);
    const double k = rb * rb / (D * D);
    const double omega = D > rb ? 2 * M_PI * k / (1 + std::sqrt(1 - k)) : 4 * M_PI;
    const double w = scene.lights[0].intensity * omega * o.reflectance / double(photons) / area;
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i) {
            const double e = ref_map.at(i, j), p = ph.at(i, j);
            const double expected_count = e / w;
            if (expected_count < 50) continue;
            chi2 += (p - e) * (p - e) / (e * w);
            ++n;
        }
    ASSERT_GT(n, 20);
    EXPECT_LT(chi2 / n, max_chi2) << n << " pixels";
    EXPECT_NEAR(sum_ph / sum_ref, 1.0, 5e-3);  // total power: ~1e6 photons on the floor, 1e-3 noise
}

TEST(CylinderFaces, MapMatchesPhotonsWithAndWithoutOcclusion) {
    // 24 x 24 pixels (their means near the folds integrated row by row, floor_map.hpp), 3e6
    // photons: >= 50 expected a pixel where compared. The chi^2 bound: its mean over ~400 pixels
    // has a standard deviation of ~0.07 at the photon noise alone; 1.5 leaves room for the fold
    // pixels' quadrature (at 12 x 12 one pixel by the cusp is 28 % off: chi^2 3.8).
    FloorGrid grid{-1.2, -1.2, 1.2, 1.2, 24, 24};
    for (bool occ : {false, true}) {
        SCOPED_TRACE(occ ? "occlusion" : "no occlusion");
        expect_photons_agree(ring_scene(Side::inner, occ, {1.6, 1.1, 0.3}), grid, 3'000'000, 1.5);
    }
}

}  // namespace
}  // namespace srefl
