// Rough mirrors (docs/physics.md "Rough mirrors"): the exact reference's two routes, the surface
// quadrature (reference/rough_mirror.hpp) and the photon tracer's GGX visible-normal sampling
// (reference/photon_tracer.hpp), against each other on every kind at alpha = 0.05, 0.2, 0.5; the
// GGX pieces against their definitions; the quadrature against itself at twice the nodes; and
// alpha -> 0 against the perfect mirror.
#include "reference/circle.hpp"
#include "reference/cylinder.hpp"
#include "reference/floor_map.hpp"
#include "reference/photon_tracer.hpp"
#include "reference/polygon.hpp"
#include "reference/quadrature.hpp"
#include "reference/reach.hpp"
#include "reference/rough_closed.hpp"
#include "reference/rough_mirror.hpp"
#include "reference/sphere.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using glm::dvec3;
using srefl::FloorGrid;
using srefl::Image;
using srefl::Method;
using srefl::Object;
using srefl::ObjectType;
using srefl::Scene;
namespace ref = srefl::ref;

Object disc(double alpha) {
    Object o;
    o.type = ObjectType::circle;
    o.center = {0.1, 2.0, -0.1};
    o.radius = 0.5;
    o.normal = glm::normalize(dvec3(0.25, -1.0, 0.1));
    o.reflectance = 0.9;
    o.roughness = alpha;
    return o;
}

Object pentagon(double alpha) {
    Object o;
    o.type = ObjectType::polygon;
    const double tilt = 0.25, turn = 0.3;
    for (int k = 0; k < 5; ++k) {
        const double t = turn + 2 * M_PI * k / 5, x = 0.6 * std::cos(t), z = 0.6 * std::sin(t);
        o.vertices.push_back(dvec3(0.0, 2.0, 0.0) + dvec3(x, z * std::sin(tilt), z * std::cos(tilt)));
    }
    o.center = dvec3(0.0);
    for (const dvec3& p : o.vertices) o.center += p / 5.0;
    dvec3 area(0.0);
    for (int i = 0; i < 5; ++i) area += glm::cross(o.vertices[i] - o.center, o.vertices[(i + 1) % 5] - o.center);
    o.normal = glm::normalize(area);
    o.radius = 0.0;
    for (const dvec3& p : o.vertices) o.radius = std::max(o.radius, glm::length(p - o.center));
    o.roughness = alpha;
    return o;
}

Object ball(double alpha) {
    Object o;
    o.type = ObjectType::sphere;
    o.center = {0.0, 1.5, 0.0};
    o.radius = 0.5;
    o.roughness = alpha;
    return o;
}

Object drum(double alpha) {
    Object o;
    o.type = ObjectType::cylinder;
    o.center = {0.0, 1.2, 0.0};
    o.axis = glm::normalize(dvec3(1.0, 0.0, 0.3));
    o.normal = o.axis;
    o.radius = 0.3;
    o.height = 1.5;
    o.roughness = alpha;
    return o;
}

// A lamp shade, its axis tilted: the cone's outer face (wider above, so it faces the floor).
Object frustum(double alpha) {
    Object o;
    o.type = ObjectType::cone;
    o.center = {0.0, 2.0, 0.0};
    o.axis = glm::normalize(dvec3(0.15, 1.0, 0.0));
    o.normal = o.axis;
    o.radius = 0.3;
    o.radius1 = 0.7;
    o.height = 1.2;
    o.roughness = alpha;
    return o;
}

struct Case {
    const char* name;
    Object (*make)(double);
    dvec3 light;
    FloorGrid grid;
};

FloorGrid grid(double x0, double z0, double x1, double z1, int n) {
    FloorGrid g;
    g.x0 = x0, g.z0 = z0, g.x1 = x1, g.z1 = z1, g.width = n, g.height = n;
    return g;
}

const Case kCases[] = {
    {"disc", disc, {0.3, 1.2, 0.2}, grid(-3.5, -2.5, 2.5, 3.5, 16)},
    {"polygon", pentagon, {0.4, 1.0, -0.2}, grid(-3.0, -3.0, 3.0, 3.0, 16)},
    {"sphere", ball, {1.5, 2.5, 0.3}, grid(-4.0, -4.0, 2.0, 2.0, 16)},
    {"cylinder", drum, {0.3, 2.5, 0.8}, grid(-3.0, -4.0, 3.0, 2.0, 16)},
    {"cone", frustum, {1.2, 1.0, 0.2}, grid(-1.0, -4.0, 7.0, 4.0, 16)},
};

// Pixel means of the quadrature by a 3 x 3 Gauss rule over the pixel: at alpha >= 0.05 the
// field is smooth over these pixels (the blur is wider than a pixel), so the rule errs by far
// less than the photon noise it is compared with.
Image quadrature_map(const Object& o, dvec3 L, const FloorGrid& g, int nodes) {
    const ref::GaussLegendre gl = ref::gauss_legendre(3);
    Image img(g.width, g.height);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            double sum = 0.0;
            for (int b = 0; b < 3; ++b)
                for (int a = 0; a < 3; ++a) {
                    const glm::dvec2 p = g.at(i + 0.5 + 0.5 * gl.nodes[a], j + 0.5 + 0.5 * gl.nodes[b]);
                    sum += 0.25 * gl.weights[a] * gl.weights[b] *
                           ref::rough_irradiance(o, L, 1.0, {p.x, 0.0, p.y}, {0.0, 1.0, 0.0}, nodes);
                }
            img.at(i, j) = float(sum);
        }
    return img;
}

double cone_omega(dvec3 L, const Object& o) {
    const double r = o.type == ObjectType::cylinder ? std::hypot(o.radius, 0.5 * o.height)
                     : o.type == ObjectType::cone   ? std::hypot(std::max(o.radius, o.radius1), 0.5 * o.height)
                                                    : o.radius;  // the photon tracer's bounding sphere
    const double D = glm::length(L - o.center);
    return D > r ? 2.0 * M_PI * (1.0 - std::sqrt(1.0 - r * r / (D * D))) : 4.0 * M_PI;
}

TEST(RoughMirror, GgxPiecesMatchTheirDefinitions) {
    const ref::GaussLegendre g = ref::gauss_legendre(200);
    for (double alpha : {0.05, 0.2, 0.5}) {
        // D is a projected density: the integral of D cos(theta_h) over the hemisphere is 1. In
        // t = atan(tan(theta)/alpha)-like variables the peak is resolved: theta = atan(alpha tan u).
        double sum = 0.0;
        for (size_t k = 0; k < g.nodes.size(); ++k) {
            const double u = M_PI / 4 * (g.nodes[k] + 1.0), du = M_PI / 4 * g.weights[k];
            const double th = std::atan(alpha * std::tan(u));
            const double dth = alpha / (std::cos(u) * std::cos(u)) / (1.0 + alpha * alpha * std::tan(u) * std::tan(u));
            const double c = std::cos(th), s = std::sin(th);
            sum += ref::ggx_distribution(alpha, c, s * s) * c * s * 2.0 * M_PI * dth * du;
        }
        EXPECT_NEAR(sum, 1.0, 1e-9) << alpha;
        // Lambda against the textbook form, where it does not cancel.
        const double c = 0.6, t2 = (1 - c * c) / (c * c);
        EXPECT_NEAR(ref::ggx_lambda(alpha, c), 0.5 * (-1.0 + std::sqrt(1.0 + alpha * alpha * t2)), 1e-14);
        EXPECT_DOUBLE_EQ(ref::ggx_g2(alpha, 1.0, 1.0), 1.0);
        EXPECT_LT(ref::ggx_g2(alpha, 0.3, 0.4), ref::ggx_g1(alpha, 0.3));
    }
}

// The quadrature at kRoughNodes against twice the nodes, at points across each case's map (the
// centre of the patch, its edge, the far tail): the tolerance the docs state.
TEST(RoughMirror, QuadratureConverges) {
    double worst = 0.0;
    for (const Case& c : kCases)
        for (double alpha : {1e-6, 0.05, 0.2, 0.5}) {
            const Object o = c.make(alpha);
            double peak = 0.0, err = 0.0;
            for (int j = 0; j < 6; ++j)
                for (int i = 0; i < 6; ++i) {
                    const glm::dvec2 p = c.grid.at(2.7 * i + 0.37 * j, 2.7 * j + 0.21 * i);
                    const dvec3 x(p.x, 0.0, p.y);
                    const double e1 = ref::rough_irradiance(o, c.light, 1.0, x, {0, 1, 0});
                    const double e2 = ref::rough_irradiance(o, c.light, 1.0, x, {0, 1, 0}, 2 * ref::kRoughNodes);
                    peak = std::max(peak, e2);
                    err = std::max(err, std::abs(e1 - e2));
                }
            ASSERT_GT(peak, 0.0) << c.name;
            worst = std::max(worst, err / peak);
            EXPECT_LT(err / peak, 2e-4) << c.name << " alpha " << alpha;
        }
    std::printf("rough quadrature: %d nodes against %d, worst error %.2e of the peak\n", ref::kRoughNodes,
                2 * ref::kRoughNodes, worst);
}

// alpha -> 0: the integral tends to the perfect mirror's E (the lobe's mass 1, its width 0).
// At alpha = 1e-6 the two differ by O(alpha) away from the patch's edge: what is left is the
// quadrature's own error.
TEST(RoughMirror, TendsToThePerfectMirror) {
    double worst = 0.0;
    for (const Case& c : kCases) {
        const Object o = c.make(1e-6);
        Object perfect = o;
        perfect.roughness = 0.0;
        Scene sc;
        sc.lights.push_back({c.light, 1.0});
        sc.objects.push_back(perfect);
        int lit = 0;
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i) {
                const glm::dvec2 p = c.grid.at(i + 0.5, j + 0.5);
                const dvec3 x(p.x, 0.0, p.y);
                const double e0 = ref::receiver_irradiance(sc, Method::exact, x, {0, 1, 0});
                const double e = ref::rough_irradiance(o, c.light, 1.0, x, {0, 1, 0});
                // A pixel centre within a few lobe widths of the edge would differ by O(1): none is.
                if (e0 > 0.0) ++lit;
                worst = std::max(worst, std::abs(e - e0) / std::max(e0, 1e-300) * (e0 > 0.0));
                if (e0 == 0.0) {
                    EXPECT_LT(e, 1e-6) << c.name;
                }
            }
        EXPECT_GT(lit, 5) << c.name;
    }
    std::printf("rough alpha = 1e-6 against the perfect mirror: worst relative difference %.2e\n", worst);
    EXPECT_LT(worst, 1e-4);  // the quadrature's tolerance at kRoughNodes (measured 3.7e-5)
}

// The two routes at the photon noise: chi^2 per pixel near 1 over the pixels expecting at least
// 100 photons. A photon's weight is G2/G1 <= 1 times its power w, so the variance of a pixel is
// at most E w / A: chi^2 computed with that is <= 1 in expectation, and >= 0.6 (the weights are
// mostly near 1). 16 x 16 pixels, 3e5 photons a case; the quadrature at 16 nodes (to ~2e-4 of
// the peak, far under the photons' few per cent a pixel).
TEST(RoughMirror, QuadratureAgreesWithPhotons) {
    for (const Case& c : kCases)
        for (double alpha : {0.05, 0.2, 0.5}) {
            const Object o = c.make(alpha);
            Scene sc;
            sc.lights.push_back({c.light, 1.0});
            sc.objects.push_back(o);
            const long long n = 300000;
            const Image photons = ref::trace_photons(sc, c.grid, n, 77);
            const Image quad = quadrature_map(o, c.light, c.grid, 16);
            const double area = c.grid.dx() * c.grid.dz();
            const double w = cone_omega(c.light, o) * o.reflectance / double(n);
            double chi2 = 0.0, sum_p = 0.0, sum_q = 0.0;
            int used = 0;
            for (size_t i = 0; i < quad.pixels.size(); ++i) {
                ASSERT_TRUE(std::isfinite(photons.pixels[i]));
                sum_p += photons.pixels[i], sum_q += quad.pixels[i];
                const double expected_photons = quad.pixels[i] * area / w;
                if (expected_photons < 100.0) continue;
                const double var = quad.pixels[i] * w / area, d = photons.pixels[i] - quad.pixels[i];
                chi2 += d * d / var;
                ++used;
            }
            ASSERT_GT(used, 15) << c.name << " alpha " << alpha;
            chi2 /= used;
            std::printf("rough %-8s alpha %.2f: chi^2 per pixel %.3f over %d pixels, totals %.4f / %.4f\n", c.name,
                        alpha, chi2, used, sum_p, sum_q);
            EXPECT_LT(chi2, 1.35) << c.name << " alpha " << alpha;
            EXPECT_GT(chi2, 0.5) << c.name << " alpha " << alpha;
        }
}

// The closed forms (reference/rough_closed.hpp, the GPU's model) against the surface integral on
// whole maps: rel-L1 = sum |closed - exact| / sum exact over a 16 x 16 map sampled at 2 x 2 Gauss
// points a pixel (the same points for both; the quadrature at 16 nodes, to ~2e-4 of the peak),
// per kind and alpha; the table docs/physics.md ("Rough mirrors") states, each entry held within
// 1.3x of its measured value. Release tree only (tests/CMakeLists.txt).
double closed_form(const Object& o, dvec3 L, dvec3 x) {
    const dvec3 N(0.0, 1.0, 0.0);
    switch (o.type) {
        case ObjectType::circle: return ref::circle_irradiance_rough(x, N, L, 1.0, o.center, o.normal, o.radius, o.reflectance, o.roughness);
        case ObjectType::polygon:
            return ref::polygon_irradiance_rough(x, N, L, 1.0, o.center, o.normal, ref::polygon_vertices(o.vertices),
                                                 int(o.vertices.size()), o.reflectance, o.roughness);
        case ObjectType::sphere: return ref::sphere_irradiance_rough(x, N, L, 1.0, o.center, o.radius, o.reflectance, o.roughness);
        case ObjectType::cylinder:
            return ref::cylinder_irradiance_rough(x, N, L, 1.0, o.center, o.axis, o.radius, o.height, o.reflectance, o.roughness);
        case ObjectType::cone: break;  // no rough closed form: not among this table's kinds
    }
    return 0.0;
}

TEST(RoughMirror, ClosedFormAgainstTheIntegral) {
    const ref::GaussLegendre gl = ref::gauss_legendre(2);
    const double alphas[] = {0.01, 0.05, 0.1, 0.2, 0.5};
    // Measured (rel-L1), per case (disc, polygon, sphere, cylinder) and alpha.
    const double measured[4][5] = {{5.45e-4, 6.28e-3, 1.64e-2, 3.86e-2, 1.55e-1},
                                   {9.88e-4, 1.11e-2, 2.60e-2, 4.82e-2, 8.29e-2},
                                   {1.56e-3, 2.09e-2, 5.60e-2, 1.47e-1, 5.58e-1},
                                   {2.05e-2, 7.66e-2, 1.23e-1, 1.90e-1, 3.41e-1}};
    int row = 0;
    for (const Case& c : kCases) {
        if (c.make(0.0).type == ObjectType::cone) continue;  // no rough closed form for a cone
        FloorGrid g = c.grid;
        g.width = g.height = 16;
        std::printf("rough closed form, %-8s", c.name);
        for (const double& alpha : alphas) {
            const Object o = c.make(alpha);
            double diff = 0.0, sum = 0.0;
            for (int j = 0; j < g.height; ++j)
                for (int i = 0; i < g.width; ++i)
                    for (int b = 0; b < 2; ++b)
                        for (int a = 0; a < 2; ++a) {
                            const glm::dvec2 p = g.at(i + 0.5 + 0.5 * gl.nodes[a], j + 0.5 + 0.5 * gl.nodes[b]);
                            const dvec3 x(p.x, 0.0, p.y);
                            const double wgt = gl.weights[a] * gl.weights[b];
                            const double e = ref::rough_irradiance(o, c.light, 1.0, x, {0, 1, 0}, 16);
                            diff += wgt * std::abs(closed_form(o, c.light, x) - e);
                            sum += wgt * e;
                        }
            std::printf("  alpha %.2f: %.2e", alpha, diff / sum);
            const double m = measured[row][&alpha - alphas];
            EXPECT_LT(diff / sum, 1.3 * m) << c.name << " alpha " << alpha;
            EXPECT_GT(diff / sum, m / 1.3) << c.name << " alpha " << alpha << ": better than the table says";
        }
        std::printf("\n");
        ++row;
    }
}

// Stiff cases, on whole maps: alpha = 1e-6 gives the perfect mirror's map (ref::floor_map, its
// pixel means, edges on the fine grid), a disc and a sphere at alpha = 0.5 with the light 1e-3
// from the mirror give finite maps that agree with the photons' totals and converge in the
// node count (to ~1e-3 there, not the 1e-4 of QuadratureConverges). Measured figures are printed;
// the bounds are those rounded up.
double rel_l1(const Image& a, const Image& b) {
    double d = 0.0, s = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) d += std::abs(double(a.pixels[i]) - b.pixels[i]), s += b.pixels[i];
    return d / s;
}

TEST(RoughMirror, StiffCases) {
    {
        const Case& c = kCases[0];
        Scene rough, perfect;
        rough.lights.push_back({c.light, 1.0});
        perfect.lights = rough.lights;
        rough.objects.push_back(c.make(1e-6));
        perfect.objects.push_back(c.make(0.0));
        const FloorGrid g = grid(-2.0, -1.5, 1.0, 1.5, 12);
        const double l1 = rel_l1(ref::floor_map(rough, Method::exact, g), ref::floor_map(perfect, Method::exact, g));
        std::printf("rough stiff: disc alpha 1e-6 against the perfect map: rel-L1 %.2e\n", l1);
        EXPECT_LT(l1, 1e-4);
    }
    struct Near {
        const char* name;
        Object o;
        dvec3 L;
        FloorGrid g;
    };
    Object d = disc(0.5);
    d.normal = {0.0, -1.0, 0.0};
    Object b = ball(0.5);
    const Near cases[] = {{"disc, light 1e-3 under it", d, d.center - dvec3(0.2, 1e-3, 0.0), grid(-3, -3, 3, 3, 12)},
                          {"sphere, light 1e-3 off it", b, b.center + dvec3(0.5 + 1e-3, 0.0, 0.0), grid(-3, -3, 3, 3, 12)}};
    for (const Near& n : cases) {
        Scene sc;
        sc.lights.push_back({n.L, 1.0});
        sc.objects.push_back(n.o);
        const Image q = quadrature_map(n.o, n.L, n.g, ref::kRoughNodes), q2 = quadrature_map(n.o, n.L, n.g, 2 * ref::kRoughNodes);
        double total = 0.0;
        for (float v : q.pixels) {
            ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << n.name;
            total += v;
        }
        const Image p = ref::trace_photons(sc, n.g, 200000, 5);
        double photons = 0.0;
        for (float v : p.pixels) photons += v;
        const double conv = rel_l1(q, q2), tot = std::abs(photons - total) / total;
        std::printf("rough stiff: %s, alpha 0.5: nodes %d against %d rel-L1 %.2e, photons' total %.2e off\n", n.name,
                    ref::kRoughNodes, 2 * ref::kRoughNodes, conv, tot);
        // The light's own 1/|L - S|^2 peak, 1e-3 wide, sits beside the lobe's: the rule's
        // tolerance there is ~1e-3 (measured 9.5e-4 for the disc, 5.4e-4 for the sphere).
        EXPECT_LT(conv, 2e-3) << n.name;
        EXPECT_LT(tot, 0.01) << n.name;  // 2e5 photons: the total's noise is ~0.3 %
    }
}

// Reach (reference/reach.hpp): a rough flat mirror sends light to every direction on the light's
// side, so a tilted disc whose every perfect ray goes up still lights the floor (the photons see
// it too), while a horizontal one lit from above does not; the host's culling calls a rough term
// unbounded under the exact method and keeps the perfect patch for the paper's.
TEST(RoughMirror, ReachAndCulling) {
    // Tilted by 27 degrees, facing up: L' = (-0.76, 1.48, 0) lies under the whole disc, yet the
    // floor past x = 4.1 is on the light's side of its plane.
    Object d = disc(0.5);
    d.normal = glm::normalize(dvec3(0.5, 1.0, 0.0));
    const srefl::Light light{{0.0, 3.0, 0.0}, 1.0};
    Object perfect = d;
    perfect.roughness = 0.0;
    EXPECT_FALSE(ref::reflects(light, perfect));
    EXPECT_TRUE(ref::reflects(light, d));
    Scene sc;
    sc.lights.push_back(light);
    sc.objects.push_back(d);
    const FloorGrid g = grid(4.5, -4, 12.5, 4, 8);
    const Image p = ref::trace_photons(sc, g, 100000, 3);
    double photons = 0.0;
    for (float v : p.pixels) photons += v;
    EXPECT_GT(photons, 0.0);
    const double e = ref::floor_irradiance(sc, Method::exact, {6.0, 0.0, 0.0});
    EXPECT_GT(e, 0.0);
    Object flat = disc(0.2);
    flat.normal = {0.0, 1.0, 0.0};
    EXPECT_FALSE(ref::reflects({{0.0, 3.0, 0.0}, 1.0}, flat));  // lit from above, horizontal
    EXPECT_TRUE(ref::patch_may_touch(light, d, false, 100.0, 100.0, 101.0, 101.0, 0.0));
    std::vector<glm::dvec2> outline;
    EXPECT_FALSE(ref::patch_outline({{0.3, 1.2, 0.2}, 1.0}, disc(0.2), false, outline));
    EXPECT_TRUE(ref::patch_outline({{0.3, 1.2, 0.2}, 1.0}, disc(0.2), true, outline));
}

// A light with a size over a rough mirror: the quadrature over the light sphere's surface too
// (kRoughLightNodes) against the tracer's photons, emitted from that surface (an independent
// sampling of the same light), chi^2 per pixel as in QuadratureAgreesWithPhotons; and rho -> 0
// gives the point light.
TEST(RoughMirror, SizedLightAgreesWithPhotons) {
    const Object o = disc(0.1);
    const dvec3 L(0.3, 1.2, 0.2);
    const double rho = 0.2;
    Scene sc;
    sc.lights.push_back({L, 1.0, rho});
    sc.objects.push_back(o);
    const FloorGrid g = grid(-3.5, -2.5, 2.5, 3.5, 12);
    const long long n = 300000;
    const Image photons = ref::trace_photons(sc, g, n, 91);
    const ref::GaussLegendre gl = ref::gauss_legendre(2);
    Image quad(g.width, g.height);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            double sum = 0.0;
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a) {
                    const glm::dvec2 p = g.at(i + 0.5 + 0.5 * gl.nodes[a], j + 0.5 + 0.5 * gl.nodes[b]);
                    sum += 0.25 * ref::rough_irradiance(o, L, 1.0, {p.x, 0.0, p.y}, {0, 1, 0}, 16, {}, rho);
                }
            quad.at(i, j) = float(sum);
        }
    // A sized photon's power is 4 I R Omega_x cos_e / N (photon_tracer.hpp): at most w, the cone
    // Omega_x from the light sphere's nearest point, so E w / A bounds a pixel's variance and
    // chi^2 computed with it stays under 1 in expectation (measured 0.53: the bound is loose).
    const double D = glm::length(o.center - L) - rho, r = o.radius;
    const double w = 4.0 * o.reflectance * 2.0 * M_PI * (1.0 - std::sqrt(1.0 - r * r / (D * D))) / double(n);
    const double area = g.dx() * g.dz();
    double chi2 = 0.0, tp = 0.0, tq = 0.0;
    int used = 0;
    for (size_t i = 0; i < quad.pixels.size(); ++i) {
        tp += photons.pixels[i], tq += quad.pixels[i];
        if (quad.pixels[i] * area / w < 100.0) continue;
        const double d = photons.pixels[i] - quad.pixels[i];
        chi2 += d * d / (quad.pixels[i] * w / area);
        ++used;
    }
    ASSERT_GT(used, 15);
    chi2 /= used;
    std::printf("rough disc alpha 0.10 under a light of radius 0.2: chi^2 per pixel %.3f over %d pixels, totals %.4f / %.4f\n",
                chi2, used, tp, tq);
    EXPECT_LT(chi2, 1.35);
    EXPECT_LT(std::abs(tp - tq), 0.01 * tq);
    double worst = 0.0;
    for (const dvec3 x : {dvec3(0.4, 0.0, 0.3), dvec3(-1.0, 0.0, 0.5), dvec3(1.5, 0.0, -0.8)}) {
        const double point = ref::rough_irradiance(o, L, 1.0, x, {0, 1, 0});
        const double tiny = ref::rough_irradiance(o, L, 1.0, x, {0, 1, 0}, ref::kRoughNodes, {}, 1e-6);
        worst = std::max(worst, std::abs(tiny - point) / point);
    }
    std::printf("rough, light radius 1e-6 against the point light: %.2e relative\n", worst);
    EXPECT_LT(worst, 3e-4);  // the light rule's own error (measured 1.2e-4: the emitters' horizon crosses its nodes)
}

}  // namespace
