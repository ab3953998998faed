// Objects that block each other (docs/physics.md "Occlusion"): the segment tests of
// reference/occlusion.cpp against a brute-force walk along the segment; the scene's
// "occlusion" field; and the exact floor maps with occlusion against the photon tracer's
// nearest-hit tracing (an independent route: ray roots, not closest approaches) on scenes where
// objects block each other, with occlusion on and off.
#include "reference/floor_map.hpp"
#include "reference/occlusion.hpp"
#include "reference/photon_tracer.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;
using srefl::FloorGrid;
using srefl::Image;
using srefl::Method;
using srefl::Object;
using srefl::ObjectType;
using srefl::Scene;

Object sphere(dvec3 c, double r) {
    Object o;
    o.type = ObjectType::sphere, o.center = c, o.radius = r;
    return o;
}
Object disc(dvec3 c, dvec3 n, double r) {
    Object o;
    o.type = ObjectType::circle, o.center = c, o.normal = glm::normalize(n), o.radius = r;
    return o;
}
Object cylinder(dvec3 c, dvec3 axis, double r, double h) {
    Object o;
    o.type = ObjectType::cylinder, o.center = c, o.axis = glm::normalize(axis), o.normal = o.axis, o.radius = r, o.height = h;
    return o;
}
// A square of half-side a in the horizontal plane y = c.y, its normal down (as scene loading
// leaves a polygon: centroid, counter-clockwise normal, bounding radius).
Object square_down(dvec3 c, double a) {
    Object o;
    o.type = ObjectType::polygon, o.center = c, o.normal = {0, -1, 0}, o.radius = a * std::sqrt(2.0);
    // Counter-clockwise about -y: x then -z... (cross(v1 - v0, v2 - v1) along -y).
    o.vertices = {c + dvec3(-a, 0, -a), c + dvec3(a, 0, -a), c + dvec3(a, 0, a), c + dvec3(-a, 0, a)};
    const dvec3 turn = glm::cross(o.vertices[1] - o.vertices[0], o.vertices[2] - o.vertices[1]);
    if (glm::dot(turn, o.normal) < 0.0) std::swap(o.vertices[1], o.vertices[3]);
    return o;
}

// The brute force: walk the segment in n steps; a sphere is met where a step's point is inside
// it, a flat outline where consecutive points change side and the interpolated crossing is
// inside, a cylinder's side surface where (distance to the axis - r) changes sign between
// consecutive points and the interpolated point is within the height. `margin` is how close the
// decision came to a boundary (an end on the surface, a crossing near the outline, a curved
// surface grazed); the caller skips those it cannot trust.
bool walk_meets(dvec3 a, dvec3 b, const Object& o, int n, double& margin) {
    margin = 1e300;
    auto field = [&](dvec3 p) {  // negative inside / behind
        if (o.type == ObjectType::sphere) return glm::length(p - o.center) - o.radius;
        if (o.type == ObjectType::cylinder) {
            const dvec3 q = p - o.center;
            return glm::length(q - glm::dot(q, o.axis) * o.axis) - o.radius;
        }
        return glm::dot(p - o.center, o.normal);
    };
    auto inside_outline = [&](dvec3 q) {  // signed: > 0 inside
        if (o.type == ObjectType::circle) return o.radius - glm::length(q - o.center);
        if (o.type == ObjectType::cylinder) return 0.5 * o.height - std::abs(glm::dot(q - o.center, o.axis));
        double m = 1e300;
        for (size_t i = 0; i < o.vertices.size(); ++i) {
            const dvec3 e = o.vertices[(i + 1) % o.vertices.size()] - o.vertices[i];
            m = std::min(m, glm::dot(glm::cross(e, q - o.vertices[i]), o.normal) / glm::length(e));
        }
        return m;
    };
    bool met = false;
    dvec3 prev = a;
    double fprev = field(a), fmin = fprev;
    margin = std::abs(fprev);
    for (int i = 1; i <= n; ++i) {
        const dvec3 p = a + (double(i) / n) * (b - a);
        const double f = field(p);
        fmin = std::min(fmin, f);
        if (o.type == ObjectType::sphere) {
            met = met || f < 0.0;
        } else if ((fprev < 0.0) != (f < 0.0)) {
            const dvec3 q = prev + (fprev / (fprev - f)) * (p - prev);
            const double in = inside_outline(q);
            margin = std::min(margin, std::abs(in));
            met = met || in > 0.0;
        }
        prev = p, fprev = f;
    }
    // An end on the surface, or a curved surface grazed (its closest approach near r).
    margin = std::min(margin, std::abs(fprev));
    if (o.type == ObjectType::sphere || o.type == ObjectType::cylinder) margin = std::min(margin, std::abs(fmin));
    return met;
}

// 4000 random segments against each kind; those the walk cannot decide (a boundary within 1e-3,
// about 20 steps' error of 1/20000 of a segment of length <= 4) are skipped. Both answers occur.
TEST(Occlusion, SegmentTestsMatchABruteForceWalk) {
    std::mt19937_64 g(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Object kinds[] = {sphere({0.1, 1.0, -0.1}, 0.5), disc({0, 1, 0}, {0.3, -1, 0.2}, 0.6),
                            square_down({0.1, 1.1, 0}, 0.5), cylinder({0, 1, 0}, {1, 0.3, 0.2}, 0.3, 1.2)};
    for (const Object& o : kinds) {
        int met = 0, missed = 0;
        for (int trial = 0; trial < 4000; ++trial) {
            const dvec3 a{u(g), 1.0 + u(g), u(g)}, b{u(g), 1.0 + u(g), u(g)};
            double margin;
            const bool walk = walk_meets(a, b, o, 20000, margin);
            if (margin < 1e-3) continue;
            ASSERT_EQ(srefl::ref::segment_meets_object(a, b, o), walk) << srefl::to_string(o.type) << " trial " << trial;
            (walk ? met : missed)++;
        }
        EXPECT_GT(met, 300) << srefl::to_string(o.type);
        EXPECT_GT(missed, 300) << srefl::to_string(o.type);
    }
}

TEST(Occlusion, GrazingSegmentsDoNotBlock) {
    // Tangent to a sphere (closest approach exactly r), through a disc's rim, along a
    // cylinder's axis, in a disc's plane: none meets the object.
    EXPECT_FALSE(srefl::ref::segment_meets_sphere({-1, 1, 0}, {1, 1, 0}, {0, 0, 0}, 1.0));
    EXPECT_TRUE(srefl::ref::segment_meets_sphere({-1, 0.999999, 0}, {1, 0.999999, 0}, {0, 0, 0}, 1.0));
    EXPECT_FALSE(srefl::ref::segment_meets_disc({1, 1, 0}, {1, -1, 0}, {0, 0, 0}, {0, 1, 0}, 1.0));
    EXPECT_TRUE(srefl::ref::segment_meets_disc({0.999999, 1, 0}, {0.999999, -1, 0}, {0, 0, 0}, {0, 1, 0}, 1.0));
    EXPECT_FALSE(srefl::ref::segment_meets_disc({-2, 0, 0}, {2, 0, 0}, {0, 0, 0}, {0, 1, 0}, 1.0));
    EXPECT_FALSE(srefl::ref::segment_meets_cylinder({0, -5, 0}, {0, 5, 0}, {0, 0, 0}, {0, 1, 0}, 0.5, 1.0));
    // A segment ending short of the sphere does not enter it; one ending inside does.
    EXPECT_FALSE(srefl::ref::segment_meets_sphere({-3, 0, 0}, {-1.001, 0, 0}, {0, 0, 0}, 1.0));
    EXPECT_TRUE(srefl::ref::segment_meets_sphere({-3, 0, 0}, {-0.999, 0, 0}, {0, 0, 0}, 1.0));
}

TEST(Occlusion, SceneField) {
    const std::string base = R"({"light": {"position": [0, 1, 0]}, "objects": [])";
    EXPECT_TRUE(srefl::parse_scene(base + "}").occlusion);
    EXPECT_FALSE(srefl::parse_scene(base + R"(, "occlusion": false})").occlusion);
    EXPECT_TRUE(srefl::parse_scene(base + R"(, "occlusion": true})").occlusion);
    for (const char* bad : {"1", "\"false\"", "null", "[true]"}) {
        try {
            srefl::parse_scene(base + ", \"occlusion\": " + bad + "}");
            ADD_FAILURE() << bad;
        } catch (const srefl::SceneError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("occlusion:", 0), 0u) << e.what();
        }
    }
}

Scene scene_of(std::vector<dvec3> lights, std::vector<Object> objects, bool occlusion) {
    Scene sc;
    for (dvec3 L : lights) sc.lights.push_back({L, 1.0});
    sc.objects = std::move(objects);
    sc.occlusion = occlusion;
    return sc;
}

double rel_l1(const Image& a, const Image& b) {
    double diff = 0.0, sum = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) diff += std::abs(double(a.pixels[i]) - b.pixels[i]), sum += b.pixels[i];
    return diff / sum;
}

// The paper method never occludes; occlusion off adds every term: E of the two objects is the
// sum of the one-object E's, to the bit (the same doubles added in the same order), at 4000 random
// floor points; occlusion on takes light away at some of them and adds it at none.
TEST(Occlusion, OffAndPaperAddEveryTerm) {
    const std::vector<Object> objects = {disc({0, 2, 0}, {0, -1, 0}, 0.5), sphere({0.7, 0.6, 0.1}, 0.3)};
    const dvec3 L{0.05, 1, 0.02};
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    int darker = 0;
    for (int k = 0; k < 4000; ++k) {
        const dvec3 F{u(rng), 0.0, u(rng)};
        const double a = srefl::ref::floor_irradiance(scene_of({L}, {objects[0]}, true), Method::exact, F);
        const double b = srefl::ref::floor_irradiance(scene_of({L}, {objects[1]}, true), Method::exact, F);
        const double off = srefl::ref::floor_irradiance(scene_of({L}, objects, false), Method::exact, F);
        const double on = srefl::ref::floor_irradiance(scene_of({L}, objects, true), Method::exact, F);
        ASSERT_EQ(off, a + b) << k;
        ASSERT_LE(on, off) << k;
        darker += on < off;
    }
    EXPECT_GT(darker, 40);  // the sphere's shadow in the disc's light is no detail
    const FloorGrid g{-3, -3, 3, 3, 24, 24};
    const Image paper_on = srefl::ref::floor_map(scene_of({{0.05, 1, 0.02}}, objects, true), Method::paper, g);
    const Image paper_off = srefl::ref::floor_map(scene_of({{0.05, 1, 0.02}}, objects, false), Method::paper, g);
    EXPECT_EQ(paper_on.pixels, paper_off.pixels);
}

// The reference against photons, as tests/unit/test_mirror_photons.cpp: the expected rel-L1 of
// pure photon noise is sqrt(2/pi) sum_i sigma_i / sum_i E_i with sigma_i = sqrt(E_i w / A); here w
// is the largest photon power of the scene's pairs (so the bound is loose where the pairs'
// powers differ, never tight). The measured rel-L1 must stay within 1.6x of it plus 0.2 % (the
// reference's pixel rule errs by ~1e-3 at coarse pixels on curved patches). And the scene must
// be one where occlusion matters: on and off differ by more than 4x that bound.
void expect_photons_agree(const char* what, Scene sc, const FloorGrid& g, long long n) {
    const Image ref = srefl::ref::floor_map(sc, Method::exact, g);
    const Image photons = srefl::ref::trace_photons(sc, g, n, 1313);
    Scene other = sc;
    other.occlusion = !sc.occlusion;
    const Image ref_other = srefl::ref::floor_map(other, Method::exact, g);
    double w = 0.0;
    for (const auto& l : sc.lights)
        for (const Object& o : sc.objects) {
            const double r = o.type == ObjectType::cylinder ? std::hypot(o.radius, 0.5 * o.height) : o.radius;
            const double D = glm::length(l.position - o.center);
            w = std::max(w, l.intensity * 2.0 * M_PI * (1.0 - std::sqrt(1.0 - r * r / (D * D))) / double(n));
        }
    const double area = g.dx() * g.dz();
    double sum = 0.0, sigma_sum = 0.0;
    for (float e : ref.pixels) sum += e, sigma_sum += std::sqrt(e * w / area);
    ASSERT_GT(sum, 0.0);
    const double l1 = rel_l1(photons, ref), expected = std::sqrt(2.0 / M_PI) * sigma_sum / sum;
    const double bound = 1.6 * expected + 2e-3, effect = rel_l1(ref_other, ref);
    std::printf("    %-44s occlusion %-3s rel-L1 %.4f %%, photon noise %.4f %%, on vs off %.2f %%\n", what,
                sc.occlusion ? "on" : "off", 100 * l1, 100 * expected, 100 * effect);
    EXPECT_LT(expected, 0.01);
    EXPECT_LT(l1, bound);
    EXPECT_GT(effect, 4.0 * bound);
}

constexpr long long kPhotons = 4'000'000;

Scene sphere_under_disc_beam(bool on) {
    return scene_of({{0.05, 1.0, 0.02}}, {disc({0, 2, 0}, {0, -1, 0}, 0.5), sphere({0.7, 0.6, 0.1}, 0.3)}, on);
}
Scene two_spheres_lit_from_between(bool on) {
    return scene_of({{0.0, 1.0, 0.05}}, {sphere({-0.55, 1.0, 0}, 0.4), sphere({0.6, 1.05, 0.05}, 0.4)}, on);
}
Scene disc_partly_behind_sphere(bool on) {
    return scene_of({{0.0, 1.0, 0.0}}, {sphere({0.25, 1.5, 0.05}, 0.2), disc({0.5, 2.2, 0}, {0, -1, 0}, 0.6)}, on);
}
Scene polygon_over_cylinder(bool on) {
    return scene_of({{0.1, 0.9, 0.6}}, {square_down({0, 2.0, 0}, 0.5), cylinder({0, 1.2, -0.2}, {1, 0, 0}, 0.2, 1.6)}, on);
}

TEST(OcclusionPhotons, SphereUnderADiscsBeam) {
    expect_photons_agree("sphere under a disc's reflected beam", sphere_under_disc_beam(true), {-3, -3, 3, 3, 16, 16}, kPhotons);
}
TEST(OcclusionPhotons, SphereUnderADiscsBeamOff) {
    expect_photons_agree("sphere under a disc's reflected beam", sphere_under_disc_beam(false), {-3, -3, 3, 3, 16, 16}, kPhotons);
}
TEST(OcclusionPhotons, TwoSpheresLitFromBetween) {
    expect_photons_agree("two spheres side by side, lit from between", two_spheres_lit_from_between(true), {-4, -4, 4, 4, 16, 16}, 2 * kPhotons);
}
TEST(OcclusionPhotons, DiscPartlyBehindASphere) {
    expect_photons_agree("disc partly behind a sphere", disc_partly_behind_sphere(true), {-3, -3, 4, 3, 16, 16}, kPhotons);
}
TEST(OcclusionPhotons, DiscPartlyBehindASphereOff) {
    expect_photons_agree("disc partly behind a sphere", disc_partly_behind_sphere(false), {-3, -3, 4, 3, 16, 16}, kPhotons);
}
TEST(OcclusionPhotons, PolygonOverACylinder) {
    expect_photons_agree("polygon over a cylinder", polygon_over_cylinder(true), {-3, -3, 3, 3, 16, 16}, 3 * kPhotons);
}

}  // namespace
