// The footprint (host/reference/footprint.hpp) is conservative: over random scenes of every
// bounded kind, no floor point outside it has a nonzero reference term. The points that can
// fail are those just outside its border, so besides uniform points around it each edge is
// probed at 1e-9 of the footprint's size outside it; and the patch's own border, the rim's
// images from L' (and from points of the light's virtual sphere), sampled far more densely
// (4096 rim points) than the bound's 64, must lie inside.
#include "reference/circle.hpp"
#include "reference/footprint.hpp"
#include "reference/polygon.hpp"
#include "reference/reach.hpp"
#include "reference/sized_light.hpp"
#include "reference/sphere.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <random>

using namespace srefl;

namespace {

enum class Kind { horizontal_disc, tilted_disc, sized_disc, polygon, paper_sphere };

struct Case {
    Light light;
    Object object;
    bool paper = false;
};

Case random_case(Kind kind, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Case c;
    const double d = 1.5 + 1.5 * u(rng);
    c.light.position = {2.0 * u(rng) - 1.0, 0.2 + (d - 0.4) * u(rng), 2.0 * u(rng) - 1.0};
    c.object.center = {0.6 * u(rng) - 0.3, d, 0.6 * u(rng) - 0.3};
    c.object.radius = 0.2 + 0.8 * u(rng);
    if (kind != Kind::horizontal_disc && kind != Kind::paper_sphere) {
        const double tilt = 1.0 * u(rng), around = 2.0 * M_PI * u(rng);  // up to 57 degrees
        c.object.normal = {std::sin(tilt) * std::cos(around), -std::cos(tilt), std::sin(tilt) * std::sin(around)};
    }
    if (kind == Kind::sized_disc) c.light.radius = 0.02 + 0.15 * u(rng);
    if (kind == Kind::paper_sphere) c.object.type = ObjectType::sphere, c.paper = true;
    if (kind == Kind::polygon) {
        // A convex polygon: 3 to 8 sorted angles on a circle in the plane.
        c.object.type = ObjectType::polygon;
        const glm::dvec3 n = c.object.normal;
        const glm::dvec3 e1 = glm::normalize(glm::cross(n, glm::dvec3(1, 0, 0))), e2 = glm::cross(n, e1);
        const int count = 3 + int(6 * u(rng));
        std::vector<double> t;
        for (int i = 0; i < count; ++i) t.push_back(2.0 * M_PI * (i + 0.8 * u(rng)) / count);
        glm::dvec3 mean(0.0);
        for (double a : t) c.object.vertices.push_back(c.object.center + c.object.radius * (std::cos(a) * e1 + std::sin(a) * e2));
        for (const glm::dvec3& v : c.object.vertices) mean += v / double(count);
        c.object.center = mean;
    }
    return c;
}

double term(const Case& c, glm::dvec2 p) {
    const glm::dvec3 F(p.x, 0.0, p.y), L = c.light.position;
    const Object& o = c.object;
    switch (o.type) {
        case ObjectType::circle:
            return c.light.radius > 0.0
                       ? ref::circle_irradiance_sized(F, {0, 1, 0}, L, 1.0, c.light.radius, o.center, o.normal, o.radius, 1.0)
                       : ref::circle_irradiance_exact(F, L, 1.0, o.center, o.normal, o.radius, 1.0);
        case ObjectType::sphere: return ref::sphere_irradiance_paper(F, L, 1.0, o.center, o.radius, 1.0);
        case ObjectType::polygon:
            return ref::polygon_irradiance_exact(F, L, 1.0, o.center, o.normal, ref::polygon_vertices(o.vertices),
                                                 int(o.vertices.size()), 1.0);
        case ObjectType::cylinder:
        case ObjectType::cone: break;
    }
    return 0.0;
}

// The rim of the disc that bounds the patch (the tangency disc for the paper's sphere), the
// light points it is seen from (L', or points of the virtual sphere of radius rho about it).
void dense_border(const Case& c, std::vector<glm::dvec2>& out) {
    glm::dvec3 P = c.object.center, n = c.object.normal, Lv;
    double r = c.object.radius;
    if (c.object.type == ObjectType::sphere) {
        const ref::TangencyCircle t = ref::sphere_tangency(c.light.position, c.object.center, c.object.radius);
        P = t.center, n = t.normal, r = t.radius;
        Lv = ref::sphere_virtual_light_paper(c.light.position, c.object.center, c.object.radius);
    } else {
        Lv = ref::mirror_virtual_light(c.light.position, P, n);
    }
    std::vector<glm::dvec3> sources{Lv};
    const double rho = c.light.radius;
    if (rho > 0.0)
        for (int k = 0; k < 26; ++k) {  // the sphere's extremes and diagonals
            const glm::dvec3 dir((k % 3) - 1.0, (k / 3 % 3) - 1.0, (k / 9) - 1.0);
            if (glm::length(dir) > 0.0) sources.push_back(Lv + rho * glm::normalize(dir));
        }
    std::vector<glm::dvec3> rim;
    if (c.object.type == ObjectType::polygon) {
        const auto& V = c.object.vertices;
        for (size_t i = 0; i < V.size(); ++i)
            for (int s = 0; s < 64; ++s) rim.push_back(V[i] + (V[(i + 1) % V.size()] - V[i]) * (s / 64.0));
    } else {
        const glm::dvec3 e1 = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        const glm::dvec3 e2 = glm::cross(n, e1);
        for (int k = 0; k < 4096; ++k) {
            const double t = 2.0 * M_PI * k / 4096;
            rim.push_back(P + r * (std::cos(t) * e1 + std::sin(t) * e2));
        }
    }
    for (const glm::dvec3& S : sources)
        for (const glm::dvec3& Q : rim) {
            const glm::dvec3 d = Q - S;
            const glm::dvec3 F = Q + d * (Q.y / -d.y);
            out.push_back({F.x, F.z});
        }
}

}  // namespace

TEST(Footprint, ContainsEveryLitFloorPoint) {
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (Kind kind : {Kind::horizontal_disc, Kind::tilted_disc, Kind::sized_disc, Kind::polygon, Kind::paper_sphere}) {
        int bounded = 0, lit_points = 0;
        for (int scene = 0; scene < 120; ++scene) {
            const Case c = random_case(kind, rng);
            if (!ref::reflects(c.light, c.object)) continue;
            const auto footprint = ref::patch_footprint(c.light, c.object, c.paper, 0.0);
            if (!footprint) continue;
            ++bounded;
            const std::vector<glm::dvec2>& poly = *footprint;
            double x0 = INFINITY, z0 = INFINITY, x1 = -INFINITY, z1 = -INFINITY;
            for (glm::dvec2 p : poly) x0 = std::min(x0, p.x), z0 = std::min(z0, p.y), x1 = std::max(x1, p.x), z1 = std::max(z1, p.y);
            const double size = std::max(x1 - x0, z1 - z0);
            std::vector<glm::dvec2> outside;
            // Uniform points over the footprint's box grown by half its size.
            for (int k = 0; k < 3000; ++k) {
                const glm::dvec2 p(x0 - 0.5 * size + 2.0 * size * u(rng), z0 - 0.5 * size + 2.0 * size * u(rng));
                if (!ref::convex_polygon_contains(poly, p)) outside.push_back(p);
                else lit_points += term(c, p) > 0.0;
            }
            // Just outside each edge, at 16 points along it.
            for (size_t i = 0; i < poly.size(); ++i) {
                const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()], e = b - a;
                const glm::dvec2 out_normal = glm::normalize(glm::dvec2(e.y, -e.x));
                for (int s = 0; s <= 16; ++s) outside.push_back(a + e * (s / 16.0) + 1e-9 * size * out_normal);
            }
            for (glm::dvec2 p : outside) {
                ASSERT_FALSE(ref::convex_polygon_contains(poly, p));
                ASSERT_EQ(term(c, p), 0.0) << "kind " << int(kind) << " scene " << scene << " at (" << p.x << ", " << p.y
                                           << ") outside the footprint";
            }
            std::vector<glm::dvec2> border;
            dense_border(c, border);
            for (glm::dvec2 p : border)
                ASSERT_TRUE(ref::convex_polygon_contains(poly, p))
                    << "kind " << int(kind) << " scene " << scene << ": the patch's border at (" << p.x << ", " << p.y
                    << ") is outside the footprint";
        }
        // The test must see bounded patches and light in them, else it proves nothing.
        EXPECT_GT(bounded, 60) << "kind " << int(kind);
        EXPECT_GT(lit_points, 1000) << "kind " << int(kind);
    }
}

TEST(Footprint, MarginWidensEveryEdge) {
    // Growing by m moves every edge out by at least m: a point m/2 outside the unwidened hull
    // of the outline is inside.
    Case c;
    c.light.position = {0.3, 1.0, 0.1};
    c.object.center = {0.0, 2.0, 0.0}, c.object.radius = 0.5;
    const auto tight = ref::patch_footprint(c.light, c.object, false, 0.0);
    const auto wide = ref::patch_footprint(c.light, c.object, false, 0.2);
    ASSERT_TRUE(tight && wide);
    for (size_t i = 0; i < tight->size(); ++i) {
        const glm::dvec2 a = (*tight)[i], b = (*tight)[(i + 1) % tight->size()], e = b - a;
        const glm::dvec2 out_normal = glm::normalize(glm::dvec2(e.y, -e.x));
        EXPECT_TRUE(ref::convex_polygon_contains(*wide, 0.5 * (a + b) + 0.19 * out_normal));
        EXPECT_FALSE(ref::convex_polygon_contains(*wide, 0.5 * (a + b) + 0.5 * out_normal));
    }
}

TEST(Footprint, UnboundedPatchesHaveNone) {
    Light light;
    light.position = {0.2, 1.0, 0.0};
    Object sphere;
    sphere.type = ObjectType::sphere;
    EXPECT_FALSE(ref::patch_footprint(light, sphere, false, 0.0));  // the exact sphere has no edge
    EXPECT_TRUE(ref::patch_footprint(light, sphere, true, 0.0));    // the paper's model does
    Object steep;  // a disc tilted so far that some rim ray goes up: unbounded
    steep.normal = glm::normalize(glm::dvec3(1.0, -0.05, 0.0));
    steep.center = {3.0, 1.2, 0.0};
    EXPECT_TRUE(ref::reflects(light, steep));
    EXPECT_FALSE(ref::patch_footprint(light, steep, false, 0.0));
    Object can;
    can.type = ObjectType::cylinder, can.axis = {1, 0, 0}, can.radius = 0.3, can.height = 1.0;
    EXPECT_FALSE(ref::patch_footprint(light, can, false, 0.0));
}

#include "compose/shader_compose.hpp"

TEST(Footprint, NoFootprintCodeInTheFloorShaders) {
    // The full-floor and term shaders are the floor shaders of before: the footprint's block and
    // function live in the footprint vertex stage alone, which only a bounded term's draw compiles
    // (the view's irradiance stage belongs to the footprint route too: ViewPass compiles it only
    // where some term is bounded, FootprintView_GL.NoBoundedTermDrawsTheOnePassFloor).
    FloorVariant v;
    v.circles = 2, v.horizontal_circles = 1, v.spheres = 1, v.polygons = 1, v.subsamples = 1, v.direct_light = true;
    for (FloorStage stage : {FloorStage::map_fragment, FloorStage::view_fragment, FloorStage::fullscreen_vertex, FloorStage::view_vertex})
        EXPECT_EQ(compose_floor_shader(v, stage, Target::gl330).find("ootprint"), std::string::npos) << int(stage);
    const std::string vertex = compose_floor_shader(v, FloorStage::footprint_vertex, Target::vk450);
    EXPECT_NE(vertex.find("SreflFootprint"), std::string::npos);
    EXPECT_NE(vertex.find("#define SREFL_HOST_BINDING_FOOTPRINT 13"), std::string::npos);
}
