// The cone's exact reflection (docs/physics.md "Cones") checked by routes that do not share its
// derivation: the reflection point by building the configuration from a surface point S and the
// law of reflection there (the solver must find that S again), the closed-form irradiance (the
// principal curvatures 0 and cos(beta)/r) by a finite-difference Jacobian of the traced ray map
// E = R I |d omega / dA| (rays from L through a small patch of directions, reflected off the
// cone's side, intersected with the receiver's plane), and r0 = r1 against the cylinder's twin.
#include "reference/cone.hpp"
#include "reference/cylinder.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "reference/occlusion.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;
using srefl::ref::cone_irradiance_receiver;
using srefl::ref::cone_reflection_point;

struct Cone {
    dvec3 C, a;
    double r0, r1, h;
};

// The ray L + t d against the frustum's side (its own quadratic, written here independently of
// cone_ray_roots): q = X - C, |q_perp|^2 = (r0 + k (q.a + h/2))^2 within the height on the
// frustum's nappe, the near root met from outside. The reflected ray's receiver-plane hit X, or false.
bool trace(const Cone& c, dvec3 L, dvec3 d, dvec3 F, dvec3 N, dvec3& X) {
    const double k = (c.r1 - c.r0) / c.h;
    const dvec3 o = L - c.C;
    const double oz = glm::dot(o, c.a), dz = glm::dot(d, c.a);
    const dvec3 op = o - oz * c.a, dp = d - dz * c.a;
    const double e0 = c.r0 + k * (oz + 0.5 * c.h), e1 = k * dz;  // the radius along the ray: e0 + t e1
    const double qa = glm::dot(dp, dp) - e1 * e1, qb = 2.0 * (glm::dot(op, dp) - e0 * e1),
                 qc = glm::dot(op, op) - e0 * e0;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0 || qa == 0.0) return false;
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    double best = INFINITY;
    for (double t : {q / qa, qc / q}) {
        const double z = oz + t * dz;
        if (t > 0.0 && std::abs(z) <= 0.5 * c.h && e0 + t * e1 >= 0.0) best = std::min(best, t);
    }
    if (!std::isfinite(best)) return false;
    const dvec3 S = L + best * d;
    const dvec3 w = S - c.C;
    const dvec3 u = glm::normalize(w - glm::dot(w, c.a) * c.a);
    const dvec3 m = glm::normalize(u - k * c.a);
    if (!(glm::dot(d, m) < 0.0)) return false;
    const dvec3 out = d - 2.0 * glm::dot(d, m) * m;
    X = S + (glm::dot(F - S, N) / glm::dot(out, N)) * out;
    return true;
}

dvec3 unit(std::mt19937_64& g) {
    std::normal_distribution<double> n;
    return glm::normalize(dvec3(n(g), n(g), n(g)));
}

struct Config {
    Cone c;
    dvec3 L, F, N, S;
    double cos_i, kappa_r;  // the incidence cosine; the radius of curvature across, r/cos(beta)
};

// A random frustum (half-angle from 1e-3 to 89 degrees, widening or narrowing; in a quarter of the
// draws an apex at one end, with a half-angle of 5 degrees at least, so that the point's radius of
// curvature stays over a finite-difference step) and a configuration built from its reflection point S: the incident
// direction at a chosen cosine (a third below 0.2), L and F along the incoming and mirrored rays,
// a receiver normal facing S.
Config random_config(std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Config k;
    k.c.a = u(g) < 0.25 ? dvec3(0, 1, 0) : unit(g);
    k.c.C = dvec3(4 * u(g) - 2, 1 + 3 * u(g), 4 * u(g) - 2);
    k.c.h = 0.3 + 2 * u(g);
    const bool apex = u(g) < 0.25;
    const double beta_min = apex ? 5.0 : 1e-3;
    const double beta = beta_min * std::pow(89.0 / beta_min, u(g)) * M_PI / 180.0;  // log-uniform to 89 degrees
    const double k_slope = std::tan(beta) * (u(g) < 0.5 ? 1.0 : -1.0);
    const double dr = k_slope * k.c.h;
    const double rmin = apex ? 0.0 : 0.05 + 2 * u(g);
    k.c.r0 = dr > 0 ? rmin : rmin - dr, k.c.r1 = k.c.r0 + dr;
    const dvec3 e1 = glm::normalize(glm::cross(k.c.a, std::abs(k.c.a.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
    const dvec3 e2 = glm::cross(k.c.a, e1);
    const double th = 2 * M_PI * u(g), along = 0.05 + 0.9 * u(g);
    const dvec3 m = std::cos(th) * e1 + std::sin(th) * e2;
    const double r = k.c.r0 + dr * along;
    k.S = k.c.C + (along - 0.5) * k.c.h * k.c.a + r * m;
    const dvec3 n = glm::normalize(m - k_slope * k.c.a);
    const double c = u(g) < 0.33 ? 0.02 + 0.18 * u(g) : 0.02 + 0.98 * u(g);
    dvec3 t = unit(g);
    t = glm::normalize(t - glm::dot(t, n) * n);
    const dvec3 to_L = c * n + std::sqrt(1 - c * c) * t;
    const dvec3 to_F = 2.0 * c * n - to_L;
    k.L = k.S + (0.1 + 5 * u(g)) * to_L;
    k.F = k.S + (0.1 + 20 * u(g)) * to_F;
    do k.N = unit(g);
    while (glm::dot(k.N, k.S - k.F) < 0.05 * glm::length(k.S - k.F));
    k.cos_i = c;
    k.kappa_r = r * std::sqrt(1.0 + k_slope * k_slope);
    return k;
}

// A configuration the frustum itself does not shadow: L and F see S (the segments meet the side
// only at S), as the solver assumes of the outer face of a convex cone.
bool clear(const Config& k) {
    const dvec3 a = glm::mix(k.S, k.L, 1e-9), b = glm::mix(k.S, k.F, 1e-9);
    return !srefl::ref::segment_meets_cone(a, k.L, k.c.C, k.c.a, k.c.r0, k.c.r1, k.c.h) &&
           !srefl::ref::segment_meets_cone(b, k.F, k.c.C, k.c.a, k.c.r0, k.c.r1, k.c.h);
}

TEST(ConeReference, ReflectionPointIsFoundAgain) {
    std::mt19937_64 g(7);
    double worst = 0.0;
    int n = 0;
    for (int i = 0; i < 1500; ++i) {
        const Config k = random_config(g);
        if (!clear(k)) continue;
        const auto res = cone_reflection_point(k.F, k.L, k.c.C, k.c.a, k.c.r0, k.c.r1, k.c.h);
        ASSERT_TRUE(res.found) << i;
        worst = std::max(worst, glm::length(res.S - k.S) / glm::length(k.S - k.L));
        ++n;
    }
    std::printf("    reflection point: max |S - S_true| / |S - L| = %.3g over %d configurations\n", worst, n);
    EXPECT_GT(n, 1000);
    EXPECT_LT(worst, 1e-9);  // the bisection to double's resolution in phi, amplified near grazing
}

TEST(ConeReference, IrradianceMatchesFiniteDifferenceJacobian) {
    std::mt19937_64 g(11);
    double worst = 0.0, min_cos = 1.0;
    int n = 0;
    for (int i = 0; i < 1500; ++i) {
        const Config k = random_config(g);
        if (!clear(k)) continue;
        const auto res = cone_reflection_point(k.F, k.L, k.c.C, k.c.a, k.c.r0, k.c.r1, k.c.h);
        ASSERT_TRUE(res.found) << i;
        const double E = cone_irradiance_receiver(k.F, k.N, k.L, 1.0, k.c.C, k.c.a, k.c.r0, k.c.r1, k.c.h, 1.0);
        const dvec3 d0 = glm::normalize(res.S - k.L);
        const dvec3 e1 = glm::normalize(glm::cross(d0, std::abs(d0.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
        const dvec3 e2 = glm::cross(d0, e1);
        // The step: a fraction of the angular scale on which the map bends, (r/cos beta) cos_i / s
        // (as the cylinder's test), and of the angle to the nearer rim (the traced ray must stay
        // on the frustum). Central differences at eps and eps/2, Richardson-combined: O(eps^4),
        // rounding ~1e-16/eps. Measured max deviation at the factor 3e-5: 1.1e-5, 1e-4: 1.4e-6,
        // 3e-4: 8.7e-7, 1e-3: 1.9e-6, 3e-3: 1.6e-4; 3e-4 is the floor of the method.
        const double s = glm::length(res.S - k.L);
        const double eps = 3e-4 * std::min(1.0, k.kappa_r * k.cos_i / s);
        auto derivative = [&](dvec3 e, double step, bool& ok) {
            dvec3 plus, minus;
            ok = ok && trace(k.c, k.L, glm::normalize(d0 + step * e), k.F, k.N, plus);
            ok = ok && trace(k.c, k.L, glm::normalize(d0 - step * e), k.F, k.N, minus);
            return (plus - minus) / (2 * step);
        };
        bool ok = true;
        const dvec3 du = (4.0 * derivative(e1, 0.5 * eps, ok) - derivative(e1, eps, ok)) / 3.0;
        const dvec3 dv = (4.0 * derivative(e2, 0.5 * eps, ok) - derivative(e2, eps, ok)) / 3.0;
        if (!ok) continue;  // the patch of directions crosses a rim
        const double E_jac = 1.0 / std::abs(glm::dot(glm::cross(du, dv), k.N));
        const double dev = std::abs(E - E_jac) / E_jac;
        worst = std::max(worst, dev);
        min_cos = std::min(min_cos, k.cos_i);
        ++n;
    }
    std::printf("    Jacobian: max relative deviation %.3g over %d configurations (cos of incidence down to %.3f)\n",
                worst, n, min_cos);
    EXPECT_GT(n, 1000);
    EXPECT_LT(min_cos, 0.025);
    EXPECT_LT(worst, 2e-6);  // the finite differences' floor (above); a wrong curvature term errs by O(1)
}

// r0 = r1: the cylinder, term by term (the same path; the formulas agree to rounding) and on a
// whole floor map (rel-L1 of the reference maps, the contract's "gives the cylinder's light").
TEST(ConeReference, EqualRadiiGiveTheCylinder) {
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0.0;
    int lit = 0;
    for (int i = 0; i < 2000; ++i) {
        const dvec3 a = unit(g), C(4 * u(g) - 2, 1 + 3 * u(g), 4 * u(g) - 2);
        const double r = 0.05 + 2 * u(g), h = 0.3 + 3 * u(g);
        const dvec3 L = C + (r + 0.1 + 3 * u(g)) * unit(g), F(8 * u(g) - 4, 0, 8 * u(g) - 4), N(0, 1, 0);
        const dvec3 d = L - C;
        if (glm::length(d - glm::dot(d, a) * a) <= r) continue;
        const double cyl = srefl::ref::cylinder_irradiance_receiver(F, N, L, 1.0, C, a, r, h, 0.9);
        const double cone = cone_irradiance_receiver(F, N, L, 1.0, C, a, r, r, h, 0.9);
        if (cyl > 0.0) ++lit;
        worst = std::max(worst, std::abs(cone - cyl) / std::max(cyl, 1e-300));
        if (cyl == 0.0) {
            EXPECT_EQ(cone, 0.0) << i;
        }
    }
    std::printf("    r0 = r1: max relative difference from the cylinder %.3g over %d lit points\n", worst, lit);
    EXPECT_GT(lit, 300);
    EXPECT_LT(worst, 1e-8);  // both solve to double's resolution; their rounding differs

    const char* cylinder = R"({"light": {"position": [0.3, 1.2, 0.2]}, "objects": [{"type": "cylinder",
        "center": [0, 2, 0], "axis": [1, 0.3, 0], "radius": 0.5, "height": 2.5, "reflectance": 0.9}]})";
    const char* cone = R"({"light": {"position": [0.3, 1.2, 0.2]}, "objects": [{"type": "cone",
        "center": [0, 2, 0], "axis": [1, 0.3, 0], "radii": [0.5, 0.5], "height": 2.5, "reflectance": 0.9}]})";
    const srefl::FloorGrid grid{-6, -6, 6, 6, 32, 32};
    const srefl::Image a = srefl::ref::floor_map(srefl::parse_scene(cone), srefl::Method::exact, grid);
    const srefl::Image b = srefl::ref::floor_map(srefl::parse_scene(cylinder), srefl::Method::exact, grid);
    const double rel = srefl::compare_maps(a, b).rel_l1;
    double lit_pixels = 0;
    for (float e : b.pixels) lit_pixels += e > 0.0f;
    std::printf("    r0 = r1: floor map rel-L1 against the cylinder's %.3g (%g pixels lit)\n", rel, lit_pixels);
    EXPECT_GT(lit_pixels, 100);
    EXPECT_LT(rel, 1e-6);
}

TEST(ConeReference, RimsAndFaces) {
    // A vertical cone widening upwards (a lamp shade's outside), light beside it under the lower
    // rim: F lit where S lies on the frustum only.
    const dvec3 C{0, 2, 0}, a{0, 1, 0}, L{1.5, 1.0, 0.0}, F{3, 0, 0.4};
    const double r0 = 0.3, r1 = 0.8, h = 1.5, k = (r1 - r0) / h;
    const auto res = cone_reflection_point(F, L, C, a, r0, r1, h);
    ASSERT_TRUE(res.found);
    const double Sa = res.S.y - C.y;
    // The same surface with its lower rim moved to the axial coordinate z0 (relative to C).
    auto cut = [&](double z0) {
        return cone_irradiance_receiver(F, {0, 1, 0}, L, 1, C + dvec3(0, 0.5 * (z0 + 0.5 * h), 0), a,
                                        r0 + k * (z0 + 0.5 * h), r1, 0.5 * h - z0, 1);
    };
    EXPECT_GT(cut(Sa - 1e-7), 0.0);
    EXPECT_EQ(cut(Sa + 1e-7), 0.0);
    EXPECT_NEAR(cut(Sa - 1e-7) / cone_irradiance_receiver(F, {0, 1, 0}, L, 1, C, a, r0, r1, h, 1), 1.0, 1e-12);
    // Narrowing upwards instead, its normals point up: nothing from a light under it reaches the floor.
    EXPECT_EQ(cone_irradiance_receiver(F, {0, 1, 0}, L, 1, C, a, r1, r0, h, 1), 0.0);
    // A light inside the extension of a cone past its narrow end sees none of its outer face.
    EXPECT_EQ(cone_irradiance_receiver({0.9, 0, 0.1}, {0, -1, 0}, {0, 0.2, 0}, 1, C, a, 0.3, 1.0, 1.0, 1), 0.0);
}

TEST(ConeReference, SegmentMeetsTheSide) {
    const dvec3 C{0, 2, 0}, a{0, 1, 0};
    using srefl::ref::segment_meets_cone;
    EXPECT_TRUE(segment_meets_cone({-2, 2, 0}, {2, 2, 0}, C, a, 1.0, 0.5, 1.0));    // through the side
    EXPECT_FALSE(segment_meets_cone({0, 0, 0}, {0, 4, 0}, C, a, 1.0, 0.5, 1.0));    // along the axis, through both ends
    EXPECT_FALSE(segment_meets_cone({-2, 2, 0}, {-0.8, 2, 0}, C, a, 1.0, 0.5, 1.0));  // stops short (r = 0.75 there)
    EXPECT_TRUE(segment_meets_cone({-2, 2, 0}, {-0.7, 2, 0}, C, a, 1.0, 0.5, 1.0));
    EXPECT_FALSE(segment_meets_cone({-2, 3.1, 0}, {2, 3.1, 0}, C, a, 1.0, 0.5, 1.0));  // past the top
}

}  // namespace

namespace {

// A light with a size: the cone takes the point formula at the light's center (the centre path).
// Its error, against the mean of the point formula over the light's disc facing the reflection
// point (each point of a uniform disc of radiance a point light of its share: the disc's 8 x 16
// polar rule, the rims sampled), at 16 x 16 floor points over the patch, for rho/D = 0.03 and 0.3.
double sized_error(double rho) {
    const dvec3 C{0, 2, 0}, a{0, 1, 0}, L0{1.5, 1.0, 0.0};
    const double r0 = 0.3, r1 = 0.8, h = 1.5;
    const double D = glm::length(L0 - C), rad = rho * D;
    double diff = 0.0, sum = 0.0;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
            const dvec3 F{-4.0 + 0.5 * i + 0.25, 0.0, -4.0 + 0.5 * j + 0.25};
            const auto s0 = cone_reflection_point(F, L0, C, a, r0, r1, h);
            const dvec3 w = glm::normalize((s0.found ? s0.S : C) - L0);
            const dvec3 e1 = glm::normalize(glm::cross(w, std::abs(w.x) < 0.5 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
            const dvec3 e2 = glm::cross(w, e1);
            double mean = 0.0;
            constexpr int kRings = 8, kSpokes = 16;
            for (int ri = 0; ri < kRings; ++ri)
                for (int si = 0; si < kSpokes; ++si) {
                    const double q = (ri + 0.5) / kRings, t = 2 * M_PI * (si + 0.5) / kSpokes;
                    const dvec3 x = L0 + rad * std::sqrt(q) * (std::cos(t) * e1 + std::sin(t) * e2);
                    mean += cone_irradiance_receiver(F, {0, 1, 0}, x, 1.0, C, a, r0, r1, h, 1.0) / (kRings * kSpokes);
                }
            const double centre = cone_irradiance_receiver(F, {0, 1, 0}, L0, 1.0, C, a, r0, r1, h, 1.0);
            diff += std::abs(centre - mean), sum += mean;
        }
    return diff / sum;
}

TEST(ConeReference, SizedLightTakesTheCentrePath) {
    const double e003 = sized_error(0.03), e03 = sized_error(0.3);
    std::printf("    a light with a size, the centre path against the disc's mean: rel-L1 %.2e at rho/D 0.03, "
                "%.2e at 0.3\n", e003, e03);
    // Measured 1.26e-1 and 6.96e-1 (the patch's rims are sharp under the point formula; the
    // light's disc blurs them over a band of its width, and this patch is narrow): the model's
    // cost, stated in docs/physics.md "Cones", held here so that it cannot grow unseen; and the
    // disc's mean must differ (a rule that returned the centre's value would pass nothing).
    EXPECT_LT(e003, 1.2 * 1.26e-1);
    EXPECT_LT(e03, 1.2 * 6.96e-1);
    EXPECT_GT(e003, 0.5 * 1.26e-1);
}

}  // namespace

namespace {

double E_at(const std::string& json, dvec3 F) {
    return srefl::ref::receiver_irradiance(srefl::parse_scene(json), srefl::Method::exact, F, {0, 1, 0});
}

// Occlusion both ways in the double reference (docs/physics.md "Occlusion"): a cone across a
// disc's reflected path drops the disc's term, and a disc across a cone's drops the cone's; the
// terms are the objects' alone, and with occlusion off they add.
TEST(ConeReference, OccludesBothWays) {
    const std::string light = R"({"light": {"position": [0, 1, 0]}, "occlusion": %s, "objects": [%s]})";
    auto scene = [&](const char* occ, const std::string& objects) {
        char buf[1024];
        std::snprintf(buf, sizeof buf, light.c_str(), occ, objects.c_str());
        return std::string(buf);
    };
    const std::string disc = R"({"type": "circle", "center": [0, 2, 0], "radius": 0.5})";
    // S = (0.467, 2, 0) on the disc for F = (1.4, 0, 0); S -> F passes x = 1.12 at y = 0.6, inside
    // the cone's radius there (0.2 about x = 1).
    const std::string cone = R"({"type": "cone", "center": [1, 0.6, 0], "axis": [0, 1, 0], "height": 1, "radii": [0.1, 0.3]})";
    const dvec3 F{1.4, 0, 0};
    const double e_disc = E_at(scene("true", disc), F), e_cone = E_at(scene("true", cone), F);
    EXPECT_GT(e_disc, 0.0);
    EXPECT_NEAR(E_at(scene("false", disc + ", " + cone), F), e_disc + e_cone, 1e-12 * (e_disc + e_cone));
    EXPECT_NEAR(E_at(scene("true", disc + ", " + cone), F), e_cone, 1e-12 * e_disc);  // the disc's term blocked

    // A cone's term (the first lit floor point along z = 0.1), then a dark disc across its path
    // S -> F at the middle.
    dvec3 G{-3, 0, 0.1};
    while (G.x < 1.0 && !(E_at(scene("true", cone), G) > 0.0)) G.x += 0.05;
    const auto s = cone_reflection_point(G, {0, 1, 0}, {1, 0.6, 0}, {0, 1, 0}, 0.1, 0.3, 1.0);
    ASSERT_TRUE(s.found);
    const double e = E_at(scene("true", cone), G);
    EXPECT_GT(e, 0.0);
    const dvec3 M = 0.5 * (s.S + G);
    char blocker[256];
    std::snprintf(blocker, sizeof blocker, R"({"type": "circle", "center": [%.17g, %.17g, %.17g], "radius": 0.05, "reflectance": 0})",
                  M.x, M.y, M.z);
    EXPECT_EQ(E_at(scene("true", cone + ", " + blocker), G), 0.0);
    EXPECT_NEAR(E_at(scene("false", cone + ", " + blocker), G), e, 1e-12 * e);
}

}  // namespace
