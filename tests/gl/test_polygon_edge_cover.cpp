// The polygon's per-edge clipping (glsl/lib/polygon_edge_cover.glsl, float32 on the GL device)
// against its double twins (host/reference/polygon_edge_cover.hpp), on the inputs the sized,
// filtered and shadow forms hand it: receivers around a tilted pentagon and a triangle, lights
// from 1e-3 to 0.3 of their distance in radius, with and without a pixel's blur.
//   srefl_polygon_mirror_lit and srefl_polygon_cone_trace: the lit decision (the same but within
//   float rounding of a side test or of Q0 on the floor) and the trace's center, to the light's
//   image (2e-6 of |F - P| + |L - P|: a dozen float operations on lengths ~1, as
//   ConeTraceEllipse_GL's bound).
//   srefl_polygon_edge_cover and srefl_polygon_trace_share: the weighted share inside, which is
//   continuous across the edges' classification (a straddling edge's half-plane share is 0 or 1
//   where it stops straddling), so float and double agree to rounding wherever they classify an
//   edge apart: 1e-4 absolute (t is rounded to ~1e-7 of the distances ~1 and divided by h, down to
//   ~1e-3 of them for the smallest light: ~1e-4 in t/h, the half-plane's share moving by at most
//   2/pi of that; measured 4.6e-5 on llvmpipe, printed).
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "reference/circle.hpp"
#include "reference/polygon_edge_cover.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using glm::dvec3;

std::string literal(float x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", double(x));
    std::string s = b;
    return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
}

std::string vec3_literal(glm::vec3 v) { return "vec3(" + literal(v.x) + ", " + literal(v.y) + ", " + literal(v.z) + ")"; }

struct Case {
    glm::vec3 P, n;
    std::vector<glm::vec3> V;
};

// A regular polygon of `count` vertices and circumradius r about P, on the plane of unit normal n.
Case polygon(glm::vec3 P, glm::vec3 n, int count, float r, float turn) {
    Case c{P, glm::normalize(n), {}};
    const glm::vec3 t1 = glm::normalize(glm::cross(c.n, glm::vec3(1.0f, 0.0f, 0.0f))), t2 = glm::cross(c.n, t1);
    for (int i = 0; i < count; ++i) {
        const float a = turn + 6.2831853f * float(i) / float(count);
        c.V.push_back(P + r * (std::cos(a) * t1 + std::sin(a) * t2));
    }
    return c;
}

// The polygon as GLSL constants and the wrapper the evaluation calls: in0 = (F, rho), in1 = (L, 0),
// in2 = (qx, 0), in3 = (qy, 0) (the blur's half-sides on the plane).
std::string definitions(const Case& c) {
    std::string s = "const vec3 kP = " + vec3_literal(c.P) + ";\nconst vec3 kN = " + vec3_literal(c.n) + ";\n";
    s += "const int kCount = " + std::to_string(c.V.size()) + ";\nvec4 kV[16];\n";
    s += "vec4 share_at() {\n";
    for (size_t i = 0; i < 16; ++i)
        s += "    kV[" + std::to_string(i) + "] = vec4(" + vec3_literal(i < c.V.size() ? c.V[i] : glm::vec3(0.0f)) + ", 0.0);\n";
    s += R"(    vec3 F = in0.xyz, L = in1.xyz, N = vec3(0.0, 1.0, 0.0);
    vec3 v;
    float a, b;
    mat3 e;
    if (!srefl_polygon_mirror_lit(F, N, L, in0.w, kP, kN, v, a, b, e)) return vec4(0.0, -2.0, 0.0, 0.0);
    float lost, lone_t, lone_h;
    int straddling;
    vec3 lone_u;
    if (!srefl_polygon_edge_cover(e, in2.xyz, in3.xyz, kP, kN, kV, kCount, lost, straddling, lone_t, lone_h, lone_u))
        return vec4(1.0, -1.0, 0.0, 0.0);
    vec3 D = e[0] - (F - kP);
    vec3 g = N / dot(N, D) - (4.0 / dot(D, D)) * D;
    float share = srefl_polygon_trace_share(e, g, lost, straddling, lone_t, lone_h, lone_u, kP, kV, kCount);
    return vec4(1.0, float(straddling), lost, share);
}
vec4 trace_center_at() {
    return vec4(srefl_polygon_cone_trace(in0.xyz, srefl_mirror_virtual_light(in1.xyz, kP, kN), in0.w, kP, kN)[0], 0.0);
}
)";
    return s;
}

TEST(PolygonEdgeCover_GL, Float32MatchesTheDoubleTwins) {
    SREFL_REQUIRE_CONTEXT();
    const Case cases[] = {polygon({0.2f, 1.0f, -0.1f}, {0.3f, 1.0f, 0.2f}, 5, 0.5f, 0.3f),
                          polygon({-0.1f, 0.8f, 0.2f}, {-0.2f, 1.0f, 0.1f}, 3, 0.4f, 1.1f)};
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), unit(0.0f, 1.0f);
    double worst_share = 0.0, worst_center = 0.0;
    int partial = 0, lit_apart = 0, total = 0;
    for (const Case& c : cases) {
        // Floor receivers under the polygon's reflection, lights over it; half of them blurred.
        std::vector<srefl::test::GlslInput> in;
        while (in.size() < 4000) {
            const glm::vec3 L(0.6f * u(rng), 0.2f + 0.4f * unit(rng), 0.6f * u(rng));
            const float D = glm::length(L - c.P);
            const float rho = D * std::pow(10.0f, -3.0f + 2.5f * unit(rng));
            const glm::vec3 F(1.5f * u(rng), 0.0f, 1.5f * u(rng));
            const bool blur = in.size() % 2 == 1;
            const glm::vec3 qx = blur ? 0.02f * glm::vec3(u(rng), 0.2f * u(rng), u(rng)) : glm::vec3(0.0f);
            const glm::vec3 qy = blur ? 0.02f * glm::vec3(u(rng), 0.2f * u(rng), u(rng)) : glm::vec3(0.0f);
            in.push_back({glm::vec4(F, rho), glm::vec4(L, 0.0f), glm::vec4(qx, 0.0f), glm::vec4(qy, 0.0f)});
        }
        const std::vector<std::string> lib{"lib/polygon_edge_cover.glsl"};
        const auto got = srefl::test::eval_glsl_at_points("share_at()", lib, in, "", definitions(c));
        // The cone to the light's image: F and the ball on opposite sides, as both callers have them.
        const auto centers = srefl::test::eval_glsl_at_points("trace_center_at()", lib, in, "", definitions(c));
        srefl::ref::PolygonVertices V{};
        for (size_t i = 0; i < c.V.size(); ++i) V[i] = dvec3(c.V[i]);
        const int count = int(c.V.size());
        const dvec3 P(c.P), n(c.n), N(0.0, 1.0, 0.0);
        for (size_t k = 0; k < in.size(); ++k) {
            const dvec3 F(in[k][0]), L(in[k][1]), qx(in[k][2]), qy(in[k][3]);
            const double rho = in[k][0].w;
            ++total;
            const srefl::ref::ConeTraceEllipse t =
                srefl::ref::polygon_cone_trace(F, srefl::ref::mirror_virtual_light(L, P, n), rho, P, n);
            worst_center = std::max(worst_center, glm::length(dvec3(glm::vec3(centers[k])) - t.center) /
                                                      (glm::length(F - P) + glm::length(L - P)));
            const srefl::ref::PolygonMirrorLit lit = srefl::ref::polygon_mirror_lit(F, N, L, rho, P, n);
            if (lit.lit != (got[k].x > 0.5f)) {
                ++lit_apart;
                continue;
            }
            if (!lit.lit) continue;
            const srefl::ref::PolygonEdgeCover cover = srefl::ref::polygon_edge_cover(lit.e, qx, qy, P, n, V, count);
            const dvec3 D = lit.e.center - (F - P);
            const dvec3 g = N / glm::dot(N, D) - (4.0 / glm::dot(D, D)) * D;
            const double want = cover.outside ? 0.0 : srefl::ref::polygon_trace_share(lit.e, g, cover, P, V, count);
            const double have = got[k].y < -0.5f ? 0.0 : got[k].w;
            partial += want > 1e-3 && want < 1.0 - 1e-3;
            worst_share = std::max(worst_share, std::abs(have - want));
        }
    }
    std::printf("float32 polygon edge cover: worst |share error| %.2e (%d partial of %d), trace center %.2e, "
                "lit decided apart %d\n", worst_share, partial, total, worst_center, lit_apart);
    EXPECT_GT(partial, 500);
    EXPECT_LE(worst_share, 1e-4);
    EXPECT_LE(worst_center, 2e-6);
    EXPECT_LE(lit_apart, total / 1000);
}

}  // namespace
