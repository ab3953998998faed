// The probe pass (`srefl probe` on the GPU, float32) for every kind and for lights with a size,
// against the double reference on 1000 random receivers per scene:
//  - point lights (polygons, cylinders, mixed): ref::receiver_irradiance, both methods, 1e-5
//    relative (as tests/gl/test_probe_pass.cpp for discs and spheres);
//  - lights with a size: the GPU evaluates the closed forms (discs, polygons: their sized closed
//    forms under both methods; spheres: the point formula at the light's center (exact) or the
//    tangency disc's sized form (paper); cylinders: their sized form). Under the
//    paper's method the reference (--cpu) takes the same closed forms: 1e-5 relative. Under the
//    exact one --cpu takes the exact integral (the cone quadrature, the sphere's surface
//    integral), so the GPU is checked twice: against the closed forms' double twins (1e-5) and
//    against --cpu by rel-L1 within the closed forms' stated error;
//  - receivers facing away: every lit receiver of a one-object scene with its normal flipped is 0.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "gl/probe_pass.hpp"
#include "reference/circle.hpp"
#include "reference/cylinder.hpp"
#include "reference/floor_map.hpp"
#include "reference/polygon.hpp"
#include "reference/sized_light.hpp"
#include "reference/sphere.hpp"
#include "reference/sphere_sized_exact.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

namespace {

using glm::dvec3;
using srefl::Method;
using srefl::Receiver;
using srefl::Scene;
using Irradiance = std::function<double(dvec3 F, dvec3 N)>;

// The closed forms the GPU evaluates, in double (their twins): one light x object term.
double closed_form_term(const srefl::Object& o, const srefl::Light& l, Method method, dvec3 F, dvec3 N) {
    namespace ref = srefl::ref;
    const dvec3 L = l.position;
    const double I = l.intensity, rho = l.radius;
    switch (o.type) {
        case srefl::ObjectType::circle:
            return ref::circle_irradiance_sized(F, N, L, I, rho, o.center, o.normal, o.radius, o.reflectance);
        case srefl::ObjectType::polygon:
            return ref::polygon_irradiance_sized(F, N, L, I, rho, o.center, o.normal, ref::polygon_vertices(o.vertices),
                                                 int(o.vertices.size()), o.reflectance);
        case srefl::ObjectType::cylinder:
            return ref::cylinder_irradiance_sized(F, N, L, I, rho, o.center, o.axis, o.radius, o.height, o.reflectance);
        case srefl::ObjectType::sphere:
            return method == Method::paper
                       ? ref::sphere_irradiance_paper_sized(F, N, L, I, rho, o.center, o.radius, o.reflectance)
                       : ref::sphere_irradiance_exact_sized(F, N, L, I, rho, o.center, o.radius, o.reflectance);
        case srefl::ObjectType::cone:
            break;  // no sized closed form: the cone's scenes are not among this test's
    }
    return 0.0;
}

double closed_form_irradiance(const Scene& s, Method method, dvec3 F, dvec3 N) {
    // Inside a solid object: 0, as the reference.
    for (const srefl::Object& o : s.objects) {
        const dvec3 w = F - o.center;
        if (o.type == srefl::ObjectType::sphere && glm::dot(w, w) < o.radius * o.radius) return 0.0;
        if (o.type == srefl::ObjectType::cylinder) {
            const double a = glm::dot(w, o.axis);
            const dvec3 off = w - a * o.axis;
            if (std::abs(a) <= 0.5 * o.height && glm::dot(off, off) < o.radius * o.radius) return 0.0;
        }
    }
    double E = 0.0;
    for (const srefl::Light& l : s.lights)
        for (const srefl::Object& o : s.objects) E += closed_form_term(o, l, method, F, N);
    return E;
}

// Where E is a point formula times a fraction of the light's cone (the sized closed forms of
// discs, polygons and the paper's sphere model), the fraction's float32 error is absolute
// (OverlapFractionsFloat32: <= 4.5e-7 lens, 1.8e-7 a half-plane, a few edges summed): relative to
// E it grows as the fraction shrinks deep in a penumbra. This is the point formula at the
// virtual light without the aperture (the fraction's scale), summed over those terms.
double unclipped_point_formula(const Scene& s, Method method, dvec3 F, dvec3 N) {
    double E = 0.0;
    for (const srefl::Light& l : s.lights)
        for (const srefl::Object& o : s.objects) {
            dvec3 P = o.center, n = o.normal;
            if (o.type == srefl::ObjectType::cylinder) continue;
            if (o.type == srefl::ObjectType::sphere) {
                if (method != Method::paper) continue;
                const srefl::ref::TangencyCircle t = srefl::ref::sphere_tangency(l.position, o.center, o.radius);
                P = t.center, n = t.normal;
            }
            const dvec3 v = srefl::ref::mirror_virtual_light(l.position, P, n) - F;
            E += o.reflectance * l.intensity * std::max(glm::dot(N, v), 0.0) / std::pow(glm::dot(v, v), 1.5);
        }
    return E;
}

// 1000 random receivers in the box around the objects with random normals; an unlit draw is
// kept with probability 1/20 so the comparison sees light.
std::vector<Receiver> random_receivers(std::mt19937& rng, const Irradiance& E, int count) {
    std::uniform_real_distribution<double> xz(-4.0, 4.0), y(0.0, 5.0), keep(0.0, 1.0);
    std::normal_distribution<double> g;
    std::vector<Receiver> out;
    while (int(out.size()) < count) {
        const Receiver r{{xz(rng), y(rng), xz(rng)}, glm::normalize(dvec3(g(rng), g(rng), g(rng)))};
        if (E(r.point, r.normal) > 0.0 || keep(rng) < 0.05) out.push_back(r);
    }
    return out;
}

// Within float32 rounding of an edge (a patch's rim, a shadow, the receiver's horizon): the lit
// state changes within 1e-5 of F or when N turns by 1e-5 (as tests/gl/test_probe_pass.cpp). Or
// deep in a narrow penumbra: there E moves by more than 1e-5 of itself when F moves by 1e-6 (a
// few float32 ULPs of coordinates up to 4: the rounding of F, L and the mirror shifts the cone's
// trace by that much, and the fraction by that over the trace's size, e.g. 2e-5 for a sphere's
// tangency disc at rho = 0.0127).
bool near_an_edge(const Irradiance& E, const Receiver& r) {
    const double e = E(r.point, r.normal);
    const bool lit = e > 0.0;
    const double h = 1e-5, u = 1e-6;
    const dvec3 steps[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const dvec3& s : steps) {
        if ((E(r.point + h * s, r.normal) > 0.0) != lit || (E(r.point, glm::normalize(r.normal + h * s)) > 0.0) != lit)
            return true;
        if (lit && std::abs(E(r.point + u * s, r.normal) - e) > 1e-5 * e) return true;
    }
    return false;
}

struct Agreement {
    int lit = 0, edges = 0, failures = 0;
    double worst = 0.0;  // the largest relative difference where E > 1e-3 of the peak
};

// GPU against `want` per receiver within rel (+ 1e-7 of the peak: E -> 0 smoothly at a sphere's
// or a cylinder's shadow edge and at a receiver's horizon; + 1e-6 of `fraction_scale`, the sized
// forms' absolute fraction error); disagreements at edges are counted apart.
Agreement agree(const std::string& what, const std::vector<float>& gpu, const std::vector<Receiver>& receivers,
                const Irradiance& want, double rel, const Irradiance& fraction_scale = nullptr) {
    std::vector<double> cpu(receivers.size());
    double peak = 0.0;
    for (size_t i = 0; i < receivers.size(); ++i) peak = std::max(peak, cpu[i] = want(receivers[i].point, receivers[i].normal));
    Agreement a;
    for (size_t i = 0; i < receivers.size(); ++i) {
        const double scale = fraction_scale ? fraction_scale(receivers[i].point, receivers[i].normal) : 0.0;
        if (std::abs(gpu[i] - cpu[i]) <= rel * cpu[i] + 1e-7 * peak + 1e-6 * scale) {
            a.lit += cpu[i] > 0.0;
            if (cpu[i] > 1e-3 * peak) a.worst = std::max(a.worst, std::abs(gpu[i] - cpu[i]) / cpu[i]);
            continue;
        }
        if (near_an_edge(want, receivers[i])) {
            ++a.edges;
            continue;
        }
        if (++a.failures <= 5)
            ADD_FAILURE() << what << " receiver " << i << " (" << receivers[i].point.x << ", " << receivers[i].point.y << ", "
                          << receivers[i].point.z << ") n (" << receivers[i].normal.x << ", " << receivers[i].normal.y
                          << ", " << receivers[i].normal.z << ") gpu " << gpu[i] << " want " << cpu[i];
    }
    std::printf("%-44s lit %4d  edge disagreements %2d  worst relative (E > 1e-3 peak) %.2e\n", what.c_str(), a.lit,
                a.edges, a.worst);
    EXPECT_EQ(a.failures, 0) << what;
    EXPECT_LT(a.edges, 20) << what;
    return a;
}

// A one-object scene's lit receivers with their normals flipped: light now arrives from behind
// (N.(L' - F) < 0, or N.(S - F) < 0 for a curved mirror), so E is 0 on both sides exactly.
// Not so for the exact sphere under a light with a size: its integral over the mirror's normals
// takes the cosine per direction, so a receiver whose horizon cuts the set of directions is lit
// on both sides (physically); there the flipped receivers must match the double twin instead.
void expect_dark_when_facing_away(const std::string& what, const Scene& scene, Method method,
                                  const std::vector<Receiver>& receivers, const std::vector<float>& gpu,
                                  const Irradiance& want) {
    if (scene.objects.size() != 1) return;
    std::vector<Receiver> away;
    for (size_t i = 0; i < receivers.size(); ++i)
        if (gpu[i] > 0.0f && want(receivers[i].point, receivers[i].normal) > 0.0)
            away.push_back({receivers[i].point, -receivers[i].normal});
    ASSERT_GT(away.size(), 5u) << what;
    const std::vector<float> dark = srefl::ProbePass(scene, method, away).render();
    // The cylinder's sized form takes each of its 7 light points' own cosine, under both methods.
    const srefl::ObjectType kind = scene.objects[0].type;
    if (scene.lights[0].radius > 0.0 && ((method == Method::exact && kind == srefl::ObjectType::sphere) ||
                                         kind == srefl::ObjectType::cylinder)) {
        agree(what + " facing away", dark, away, want, 5e-4);  // as the lit side's (float32's |p| - rho)
        return;
    }
    int lit = 0;
    for (size_t i = 0; i < away.size(); ++i) {
        EXPECT_EQ(want(away[i].point, away[i].normal), 0.0) << what << " reference, receiver " << i;
        lit += dark[i] != 0.0f;
    }
    EXPECT_EQ(lit, 0) << what << ": receivers facing away lit on the GPU";
}

// Point lights: polygons (the exact inverse test under both methods off the floor) and cylinders
// (exact under both): 1e-5 relative as discs and spheres. The cylinder's float32 solver error is
// <= 3.4e-6 rel-L1 per scene (glsl/lib/cylinder_irradiance_exact.glsl), but single receivers
// reach more: 2.2e-5 measured (cylinder/oblique_light_below.json, one in 1000, a receiver 0.13
// over the axis' height facing down at the surface): cylinder scenes take 3e-5.
const char* const kPointScenes[] = {"polygon/hexagon_tilted.json", "polygon/square_tilted_unbounded.json",
                                    "polygon/triangle_horizontal.json", "polygon/two_plates_two_lights.json",
                                    "cylinder/horizontal_light_below.json", "cylinder/horizontal_light_beside.json",
                                    "cylinder/oblique_light_below.json", "cylinder/vertical_light_beside.json",
                                    "cylinder/can_and_plate.json"};

TEST(ProbeKinds_GL, PolygonsAndCylindersMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(2027);
    for (const char* name : kPointScenes) {
        Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/" + name);
        scene.occlusion = false;  // the GPU probe pass does not occlude (yet); the reference then does not either
        auto exact = [&](dvec3 F, dvec3 N) { return srefl::ref::receiver_irradiance(scene, Method::exact, F, N); };
        const std::vector<Receiver> receivers = random_receivers(rng, exact, 1000);
        for (Method method : {Method::exact, Method::paper}) {
            auto want = [&](dvec3 F, dvec3 N) { return srefl::ref::receiver_irradiance(scene, method, F, N); };
            const std::vector<float> gpu = srefl::ProbePass(scene, method, receivers).render();
            ASSERT_EQ(gpu.size(), receivers.size());
            const std::string what = std::string(name) + " " + srefl::to_string(method);
            const double rel = std::string(name).rfind("cylinder/", 0) == 0 ? 3e-5 : 1e-5;
            EXPECT_GT(agree(what, gpu, receivers, want, rel).lit, 100) << what;
            expect_dark_when_facing_away(what, scene, method, receivers, gpu, want);
        }
    }
}

struct SizedCase {
    const char* name;
    const char* json;
    // rel-L1 over the receivers of the GPU (closed forms) against --cpu --method exact (the exact
    // integral): the closed forms' error, measured here (llvmpipe) and rounded up about 1.5x. Their
    // headers' tables (along a floor line across the patch) give 2.8e-4 (disc below) and 6.4e-4
    // (triangle tilted) at rho/D = 0.1; here receivers near the mirror and grazing normals (whose
    // horizon cuts the cone: a neglected term) raise it to 2.1e-3 and 4.1e-3. Sphere (the integral
    // over the mirror's normals): 2.2e-4 below at 0.1, 1.3e-5 beside (the point formula at the
    // center it replaced: 3.6e-3 below); bounds 6e-4 and 1e-4. Cylinder (its sized form, rho/D ~
    // 0.05): 1.45e-3; bound 2.5e-3.
    double exact_bound;
};

const SizedCase kSizedCases[] = {
    {"disc below rho 0.1",
     R"({"light": {"position": [0, 1, 0], "radius": 0.1}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}]})",
     3e-3},
    {"disc tilted rho 0.3",
     R"({"light": {"position": [0.3, 0.8, 0], "radius": 0.3}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0.3, -1, 0.2]}]})",
     2e-2},
    {"square horizontal rho 0.05",
     R"({"light": {"position": [0.2, 1, 0.1], "radius": 0.05}, "objects": [{"type": "polygon", "vertices": [[-0.6, 2, -0.6], [0.6, 2, -0.6], [0.6, 2, 0.6], [-0.6, 2, 0.6]]}]})",
     1e-3},
    {"triangle tilted rho 0.1",
     R"({"light": {"position": [0, 1, 0.2], "radius": 0.1}, "objects": [{"type": "polygon", "vertices": [[-0.7, 2.2, -0.5], [0.8, 1.9, -0.4], [0.1, 2.1, 0.8]]}]})",
     6e-3},
    {"sphere below rho 0.1",
     R"({"light": {"position": [0, 1, 0], "radius": 0.1}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     6e-4},
    {"sphere beside rho 0.0127",
     R"({"light": {"position": [1.2, 1.6, 0], "radius": 0.0127}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     1e-4},
    {"cylinder rho 0.05",
     R"({"light": {"position": [0.3, 1.0, 0.2], "radius": 0.05}, "objects": [{"type": "cylinder", "center": [0, 2, 0], "axis": [1, 0, 0.3], "radius": 0.3, "height": 1.5}]})",
     2.5e-3},
    {"mixed, one point light, one sized",
     R"({"lights": [{"position": [0.3, 1.0, 0.2], "radius": 0.08}, {"position": [-0.5, 0.9, 0.3]}],
         "objects": [{"type": "cylinder", "center": [-0.6, 2.0, 0.0], "axis": [0, 0, 1], "radius": 0.3, "height": 1.2},
                     {"type": "polygon", "vertices": [[0.5, 2.0, -0.3], [1.1, 2.0, -0.3], [1.1, 2.0, 0.3], [0.5, 2.0, 0.3]]},
                     {"type": "circle", "center": [0.0, 2.5, 1.0], "normal": [0, -1, 0], "radius": 0.3},
                     {"type": "sphere", "center": [0.4, 2.6, -1.2], "radius": 0.4}]})",
     1e-3},  // 6.2e-4 since --cpu takes the cylinder's exact integral (issue 21)
};

TEST(ProbeKinds_GL, SizedLightsMatchTheClosedFormsAndTheExactIntegral) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(2028);
    for (const SizedCase& c : kSizedCases) {
        Scene scene = srefl::parse_scene(c.json);
        scene.occlusion = false;
        auto closed_exact = [&](dvec3 F, dvec3 N) { return closed_form_irradiance(scene, Method::exact, F, N); };
        const std::vector<Receiver> receivers = random_receivers(rng, closed_exact, 1000);
        for (Method method : {Method::exact, Method::paper}) {
            const std::string what = std::string(c.name) + " " + srefl::to_string(method);
            const std::vector<float> gpu = srefl::ProbePass(scene, method, receivers).render();
            ASSERT_EQ(gpu.size(), receivers.size());
            auto closed = [&](dvec3 F, dvec3 N) { return closed_form_irradiance(scene, method, F, N); };
            auto cpu = [&](dvec3 F, dvec3 N) { return srefl::ref::receiver_irradiance(scene, method, F, N); };
            auto scale = [&](dvec3 F, dvec3 N) { return unclipped_point_formula(scene, method, F, N); };
            // The paper's sphere model lights a small patch only.
            const int seen = method == Method::paper && std::string(c.name).rfind("sphere", 0) == 0 ? 5 : 50;
            // The exact sphere's integral finds its edge from |p| - rho, p (the light's offset from
            // a reflected ray) the difference of O(|L - M|) vectors: float32 resolves it to
            // ~1.5e-7 |L - M|/rho of the edge a ray, ~1e-5 of E at rho = 0.0127 (rel-L1 1.3e-5;
            // single receivers near the mirror to 2.4e-4): 5e-4 for it, 1e-5 for the others.
            const bool sized_sphere = method == Method::exact && std::string(c.name).rfind("sphere", 0) == 0;
            EXPECT_GT(agree(what + " vs closed forms", gpu, receivers, closed, sized_sphere ? 5e-4 : 1e-5, scale).lit, seen)
                << what;
            if (method == Method::paper) {
                agree(what + " vs --cpu", gpu, receivers, cpu, 1e-5, scale);  // --cpu's paper forms are the closed forms
            } else {
                double diff = 0.0, sum = 0.0;
                for (size_t i = 0; i < receivers.size(); ++i) {
                    const double e = cpu(receivers[i].point, receivers[i].normal);
                    diff += std::abs(gpu[i] - e), sum += e;
                }
                std::printf("%-44s rel-L1 vs --cpu (exact integral) %.2e (bound %.1e)\n", what.c_str(), diff / sum,
                            c.exact_bound);
                EXPECT_GT(sum, 0.0) << what;
                EXPECT_LE(diff / sum, c.exact_bound) << what;
            }
            expect_dark_when_facing_away(what, scene, method, receivers, gpu, closed);
        }
    }
}

// The sized closed forms' overlap fractions in float32 against their double twins: the lens
// (srefl_disc_overlap_fraction) over 2e5 random partial overlaps with r1/r2 from 1e-3 to 1e3, and
// the half-plane (srefl_halfplane_disc_fraction) over 1e5 offsets across the trace. Bounds: the
// measured worst absolute error (llvmpipe: 4.5e-7 lens, 1.8e-7 half-plane; no trigonometry is
// left in them, only sqrt and division), rounded up to 1e-6 and 4e-7; the earlier acos form was
// off by 6.6e-4 absolute at a 0.067 fraction (d 1.0507, r1 0.0668, r2 1), the half-plane's asin
// form by 1.1e-6.
TEST(ProbeKinds_GL, OverlapFractionsFloat32) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<srefl::test::GlslInput> lens, half;
    std::vector<double> lens_want, half_want;
    while (lens.size() < 200000) {
        const float r2 = 1.0f, r1 = float(std::pow(10.0, -3.0 + 6.0 * u(rng)));
        const float d = float(std::abs(r1 - r2) + (r1 + r2 - std::abs(r1 - r2)) * u(rng));  // a partial overlap
        lens.push_back({glm::vec4(d, r1, r2, 0.0f), glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(0.0f)});
        lens_want.push_back(srefl::ref::disc_overlap_fraction(d, r1, r2));  // of the float inputs
    }
    while (half.size() < 100000) {
        const float h = float(std::pow(10.0, -4.0 + 4.0 * u(rng))), t = float(h * (2.0 * u(rng) - 1.0));
        half.push_back({glm::vec4(t, h, 0.0f, 0.0f), glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(0.0f)});
        half_want.push_back(srefl::ref::halfplane_disc_fraction(t, h));
    }
    const auto lg = srefl::test::eval_glsl_at_points("srefl_disc_overlap_fraction(in0.x, in0.y, in0.z)",
                                                     {"lib/disc_overlap_fraction.glsl"}, lens);
    const auto hg = srefl::test::eval_glsl_at_points("srefl_halfplane_disc_fraction(in0.x, in0.y)",
                                                     {"lib/halfplane_disc_fraction.glsl"}, half);
    double lens_worst = 0.0, half_worst = 0.0;
    for (size_t i = 0; i < lens.size(); ++i) lens_worst = std::max(lens_worst, std::abs(lg[i].x - lens_want[i]));
    for (size_t i = 0; i < half.size(); ++i) half_worst = std::max(half_worst, std::abs(hg[i].x - half_want[i]));
    std::printf("float32 overlap fractions: lens worst |error| %.2e, half-plane %.2e\n", lens_worst, half_worst);
    EXPECT_LE(lens_worst, 1e-6);
    EXPECT_LE(half_worst, 4e-7);
}

// A scene of point lights composes no size code into the probe; a sized one only its kinds'
// sized forms, and the spheres' paper model the radii alone.
TEST(ProbeKinds, ComposedTextHoldsOnlyWhatTheSceneUses) {
    using srefl::FloorVariant;
    auto lower = [](std::string s) {
        for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        return s;
    };
    for (Method m : {Method::exact, Method::paper}) {
        FloorVariant v{m, 2};
        v.polygons = 2;
        const std::string p = lower(srefl::compose_probe_shader(v, srefl::Target::gl330, 0));
        for (const char* word : {"circle", "sphere", "cylinder", "sized", "light_size"})
            EXPECT_EQ(p.find(word), std::string::npos) << word << " " << srefl::to_string(m);
        EXPECT_NE(p.find("float srefl_polygon_irradiance_exact_at("), std::string::npos);
        v.sized_lights = true;
        const std::string ps = srefl::compose_probe_shader(v, srefl::Target::gl330, 0);
        EXPECT_NE(ps.find("float srefl_polygon_irradiance_sized("), std::string::npos);
        EXPECT_NE(ps.find("srefl_light_size[SREFL_HOST_LIGHT_COUNT]"), std::string::npos);
        FloorVariant y{m, 1};
        y.cylinders = 2;
        const std::string cy = lower(srefl::compose_probe_shader(y, srefl::Target::gl330, 0));
        // (the cylinder's solver is the sphere's, whose name its comments give)
        for (const char* word : {"circle", "polygon", "sized", "light_size"}) EXPECT_EQ(cy.find(word), std::string::npos) << word;
        EXPECT_NE(cy.find("srefl_probe_inside_cylinders(f)"), std::string::npos);
        y.sized_lights = true;  // under a size the cylinder takes its sized form and the radii
        const std::string cys = srefl::compose_probe_shader(y, srefl::Target::gl330, 0);
        EXPECT_NE(cys.find("float srefl_cylinder_irradiance_sized("), std::string::npos);
        EXPECT_NE(cys.find("srefl_light_size[SREFL_HOST_LIGHT_COUNT]"), std::string::npos);
        FloorVariant s{m, 1, 0, 2};
        s.sized_lights = true;
        const std::string ss = lower(srefl::compose_probe_shader(s, srefl::Target::gl330, 0));
        EXPECT_EQ(ss.find("polygon"), std::string::npos);
        EXPECT_EQ(ss.find("cylinder"), std::string::npos);
        EXPECT_NE(ss.find("srefl_light_size["), std::string::npos);  // both methods' sphere forms read it
        EXPECT_EQ(ss.find("float srefl_sphere_irradiance_paper_sized(") != std::string::npos, m == Method::paper);
        EXPECT_EQ(ss.find("float srefl_sphere_irradiance_exact_sized(") != std::string::npos, m == Method::exact);
    }
}

}  // namespace
