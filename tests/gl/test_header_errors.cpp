// Every glsl/lib header's error statement, measured afresh (docs/library.md, "Error statements").
// Each header holds one line
//   // Error: float32 <= X METRIC (WHERE); model <= Y METRIC (WHERE); measured by HeaderErrors_GL.NAME
// ("0 (WHY)" in place of "<= X METRIC (WHERE)" where a part is exact). HeaderErrors_GL.NAME reads it,
// measures both parts again and fails where a measurement exceeds the stated figure, where the
// metric is not the one measured, or where the line is missing or malformed:
//   float32: the GLSL function on the GPU (llvmpipe here) against its double twin in host/reference,
//            the twin fed the same float-rounded inputs, so only the shader's arithmetic counts;
//   model:   the double twin against the exact reference (the integral over the light, the cone
//            quadrature, the pixel's mean of the exact point formula, the exact sphere).
// Every figure is the worst over the stated range: whole floor maps (each parameter point a map;
// its ends included, where errors peak), sets of receivers, or dense grids of a building block's
// inputs. Metrics:
//   rel-L1    sum |got - ref| / sum |ref| over one map (or receiver set), the worst map;
//   abs       max |got - ref|;  rel  max |got - ref| / the scale named in WHERE;
//   of-scene  max position error over the scene's size (|L - P| + |F - P|);
//   rad       max angle between the unit vectors;
//   band      for a yes/no answer: the widest distance (over the scene's size) from the exact
//             boundary at which an answer is wrong: moving the inputs by that much gives the
//             GPU's answer in double; 0 where no answer is wrong;
//   wrong     the share of wrong answers.
// SREFL_HEADER_DIR=DIR reads the statements from DIR instead of glsl/lib (a doctored copy must
// fail; the shaders still come from glsl/lib). The maps are small (64^2 for float32, 32^2 or less
// where the exact reference is a quadrature) so that all of it runs in seconds.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "reference/circle.hpp"
#include "reference/cone_trace_ellipse.hpp"
#include "reference/cylinder.hpp"
#include "reference/cylinder_faces.hpp"
#include "reference/cone.hpp"
#include "reference/fresnel.hpp"
#include "reference/polygon_edge_cover.hpp"
#include "reference/disc_polygon_overlap.hpp"
#include "reference/filtered_edge.hpp"
#include "reference/light_visibility.hpp"
#include "reference/occlusion.hpp"
#include "reference/polygon.hpp"
#include "reference/sized_light.hpp"
#include "reference/sized_light_exact.hpp"
#include "reference/sphere.hpp"
#include "reference/sphere_sized_exact.hpp"
#include "reference/sphere_table_warp.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using glm::dvec2;
using glm::dvec3;
using glm::vec3;
using glm::vec4;
using srefl::test::GlslInput;
namespace ref = srefl::ref;

// ---- the statement -------------------------------------------------------------------------

std::string header_dir() {
    const char* d = std::getenv("SREFL_HEADER_DIR");
    return d && *d ? std::string(d) : std::string(SREFL_TEST_SCENES) + "/../../glsl/lib";
}

struct Part {
    bool zero = false;  // "0 (why)": exact (float32: bit for bit)
    double bound = 0.0;
    std::string metric, where;
};

struct Statement {
    Part float32, model;
    std::string test;
    std::string problem;  // empty when the line parsed
};

// The comment lines from "// Error:" to the one that ends in the test's name, joined.
Statement read_statement(const std::string& stem) {
    Statement st;
    std::ifstream file(header_dir() + "/" + stem + ".glsl");
    if (!file) return st.problem = "no file " + header_dir() + "/" + stem + ".glsl", st;
    std::string line, text;
    bool in = false;
    while (std::getline(file, line)) {
        if (line.rfind("//", 0) != 0) break;
        const std::string body = line.substr(2);
        if (!in && body.find(" Error:") == 0) in = true;
        if (in) {
            text += " " + body;
            if (body.find("measured by") != std::string::npos) break;
        }
    }
    if (text.empty()) return st.problem = stem + ".glsl states no error (no \"// Error:\" line)", st;
    std::string s;
    for (char c : text)
        if (!(c == ' ' && (s.empty() || s.back() == ' '))) s += c;
    while (!s.empty() && (s.back() == ' ' || s.back() == '.')) s.pop_back();
    size_t at = 0;
    auto expect = [&](const std::string& word) {
        if (s.compare(at, word.size(), word) != 0) throw std::runtime_error("expected \"" + word + "\" at: " + s.substr(at));
        at += word.size();
    };
    auto group = [&]() {  // a balanced "( ... )"
        expect("(");
        const size_t from = at;
        int depth = 1;
        while (at < s.size() && depth > 0) depth += (s[at] == '(') - (s[at] == ')'), ++at;
        if (depth) throw std::runtime_error("unbalanced parentheses");
        return s.substr(from, at - 1 - from);
    };
    auto part = [&](Part& p) {
        if (s.compare(at, 2, "0 ") == 0) {
            at += 2, p.zero = true, p.where = group();
            return;
        }
        expect("<= ");
        size_t used = 0;
        p.bound = std::stod(s.substr(at), &used);
        at += used;
        expect(" ");
        const size_t end = s.find(' ', at);
        p.metric = s.substr(at, end - at);
        at = end + 1;
        p.where = group();
    };
    try {
        expect("Error: float32 ");
        part(st.float32);
        expect("; model ");
        part(st.model);
        expect("; measured by ");
        st.test = s.substr(at);
    } catch (const std::exception& e) {
        st.problem = stem + ".glsl: malformed error statement (" + e.what() + ")";
    }
    return st;
}

struct Measured {
    double value;
    std::string metric;
};

// Fails where a measurement exceeds its statement. model: nullopt for a function the test takes
// as exact (its statement must say model 0).
void holds(const std::string& stem, const Measured& f32, const std::optional<Measured>& model) {
    const Statement st = read_statement(stem);
    ASSERT_TRUE(st.problem.empty()) << st.problem;
    EXPECT_EQ(st.test, "HeaderErrors_GL." + stem) << stem << ".glsl names another test";
    std::printf("%s: float32 %.2e %s (stated %s%.1e)", stem.c_str(), f32.value, f32.metric.c_str(),
                st.float32.zero ? "0, " : "", st.float32.bound);
    if (st.float32.zero) {
        EXPECT_EQ(f32.value, 0.0) << stem << ": float32 stated exact, measured " << f32.value << " " << f32.metric;
    } else {
        EXPECT_EQ(st.float32.metric, f32.metric) << stem << ": the float32 figure's metric";
        EXPECT_LE(f32.value, st.float32.bound)
            << stem << ": float32 " << f32.metric << " measured " << f32.value << ", stated <= " << st.float32.bound;
    }
    if (model) {
        std::printf("; model %.2e %s (stated %.1e)\n", model->value, model->metric.c_str(), st.model.bound);
        EXPECT_FALSE(st.model.zero) << stem << ": stated exact, but it is a model";
        EXPECT_EQ(st.model.metric, model->metric) << stem << ": the model figure's metric";
        EXPECT_LE(model->value, st.model.bound)
            << stem << ": model " << model->metric << " measured " << model->value << ", stated <= " << st.model.bound;
    } else {
        std::printf("; model exact\n");
        EXPECT_TRUE(st.model.zero) << stem << ": the test takes it as exact, the header states a model error";
    }
}

// ---- measuring -----------------------------------------------------------------------------

dvec3 fl(dvec3 v) { return dvec3(vec3(v)); }  // what the GPU is given
double fl(double x) { return double(float(x)); }
vec4 g4(dvec3 v, double w = 0.0) { return vec4(vec3(v), float(w)); }
const dvec3 kUp(0.0, 1.0, 0.0);

template <class F>
void parallel_for(int n, F&& f) {
    const int threads = std::max(1, std::min(8, int(std::thread::hardware_concurrency())));
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            for (int i; (i = next++) < n;) f(i);
        });
    for (auto& t : pool) t.join();
}

struct Acc {  // one map's sums
    double num = 0.0, den = 0.0, amax = 0.0, peak = 0.0;
    void add(double got, double want) {
        num += std::abs(got - want), den += std::abs(want);
        amax = std::max(amax, std::abs(got - want)), peak = std::max(peak, std::abs(want));
    }
    double rel_l1() const { return den > 0.0 ? num / den : (num > 0.0 ? 1.0 : 0.0); }
};

// Points grouped in maps; each point's GPU inputs and its twin's value.
struct Batch {
    std::vector<GlslInput> in;
    std::vector<double> want;
    std::vector<int> map;
    int maps = 0;
    void add(const GlslInput& g, double w) { in.push_back(g), want.push_back(w), map.push_back(maps - 1); }
    double worst_rel_l1(const std::vector<vec4>& got) const {
        std::vector<Acc> acc(maps);
        for (size_t k = 0; k < in.size(); ++k) acc[map[k]].add(std::isfinite(got[k].x) ? got[k].x : 1e30, want[k]);
        double worst = 0.0;
        for (const Acc& a : acc) worst = std::max(worst, a.rel_l1());
        return worst;
    }
};

struct Window {
    double x0, z0, x1, z1;
};

// The floor's lit part (E > 0 by the double twin) in [-R, R]^2, padded by a tenth.
Window lit_window(const std::function<double(dvec3)>& E, double R = 6.0, int n = 128) {
    double x0 = 1e9, z0 = 1e9, x1 = -1e9, z1 = -1e9;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const dvec3 F(-R + 2 * R * (i + 0.5) / n, 0.0, -R + 2 * R * (j + 0.5) / n);
            if (E(F) > 0.0) x0 = std::min(x0, F.x), x1 = std::max(x1, F.x), z0 = std::min(z0, F.z), z1 = std::max(z1, F.z);
        }
    EXPECT_LT(x0, x1) << "nothing lit";
    const double px = 0.1 * (x1 - x0) + 2 * R / n, pz = 0.1 * (z1 - z0) + 2 * R / n;
    return {std::max(-R, x0 - px), std::max(-R, z0 - pz), std::min(R, x1 + px), std::min(R, z1 + pz)};
}

std::vector<dvec3> grid(const Window& w, int n) {  // pixel centers, float-rounded
    std::vector<dvec3> F;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            F.push_back(fl(dvec3(w.x0 + (w.x1 - w.x0) * (i + 0.5) / n, 0.0, w.z0 + (w.z1 - w.z0) * (j + 0.5) / n)));
    return F;
}

// Receivers: points in a box about the scene, unit normals spread over the sphere.
std::vector<std::pair<dvec3, dvec3>> receivers(dvec3 lo, dvec3 hi, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::pair<dvec3, dvec3>> out;
    while (int(out.size()) < count) {
        const dvec3 F = lo + (hi - lo) * dvec3(u(rng), u(rng), u(rng));
        const dvec3 N(u(rng) * 2 - 1, u(rng) * 2 - 1, u(rng) * 2 - 1);
        if (glm::length(N) < 0.2 || glm::length(N) > 1.0) continue;
        out.emplace_back(fl(F), fl(glm::normalize(N)));
    }
    return out;
}

std::string num(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", x);
    std::string s = b;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}
std::string v3(dvec3 v) { return "vec3(" + num(float(v.x)) + ", " + num(float(v.y)) + ", " + num(float(v.z)) + ")"; }

// ---- scenes --------------------------------------------------------------------------------

struct Disc {
    const char* name;
    dvec3 L, P, n;
    double r;
};
// |L - P| ~ 1: the light below a horizontal disc, offset from it, and a disc tilted by 30 degrees.
const Disc kDiscs[] = {
    {"below", {0.0, 1.0, 0.0}, {0.0, 2.0, 0.0}, {0.0, -1.0, 0.0}, 0.5},
    {"offset", {0.4, 1.2, 0.2}, {0.0, 2.0, 0.0}, {0.0, -1.0, 0.0}, 0.5},
    {"tilted 30 deg", {0.2, 1.0, 0.1}, {0.0, 2.0, 0.0}, {0.5, -0.8660254037844386, 0.0}, 0.5},
};

struct Polygon {
    const char* name;
    dvec3 L;
    std::vector<dvec3> V;
    dvec3 P, n;
    ref::PolygonVertices W;
    int count;
};
std::vector<Polygon> polygons() {
    std::vector<Polygon> out = {
        {"square", {0.2, 1.0, 0.1}, {{-0.6, 2, -0.6}, {0.6, 2, -0.6}, {0.6, 2, 0.6}, {-0.6, 2, 0.6}}, {}, {}, {}, 0},
        {"triangle tilted", {0.0, 1.0, 0.2}, {{-0.7, 2.2, -0.5}, {0.8, 1.9, -0.4}, {0.1, 2.1, 0.8}}, {}, {}, {}, 0},
        {"hexagon tilted",
         {0.3, 0.9, 0.0},
         {{0.5, 2.1, 0}, {0.25, 2.05, 0.43}, {-0.25, 1.95, 0.43}, {-0.5, 1.9, 0}, {-0.25, 1.95, -0.43}, {0.25, 2.05, -0.43}},
         {},
         {},
         {},
         0},
    };
    for (Polygon& p : out) {
        for (dvec3& v : p.V) v = fl(v);
        dvec3 c(0.0);
        for (const dvec3& v : p.V) c += v / double(p.V.size());
        p.P = fl(c);
        p.n = fl(glm::normalize(glm::cross(p.V[1] - p.V[0], p.V[2] - p.V[0])));
        p.W = ref::polygon_vertices(p.V);
        p.count = int(p.V.size());
    }
    return out;
}
// The polygons as GLSL constants, hdr_polygon(k) the k-th one's array.
std::string polygon_glsl(const std::vector<Polygon>& ps) {
    std::string s = "const vec4 kHdrPolygons[" + std::to_string(16 * ps.size()) + "] = vec4[](";
    for (size_t k = 0; k < ps.size(); ++k)
        for (int i = 0; i < 16; ++i) {
            const dvec3 v = i < ps[k].count ? ps[k].V[i] : dvec3(0.0);
            s += (k || i ? ", " : "") + std::string("vec4(") + v3(v) + ", 0.0)";
        }
    s += ");\nvec4[16] hdr_polygon(int k) { vec4 V[16]; for (int i = 0; i < 16; ++i) V[i] = kHdrPolygons[16 * k + i]; return V; }\n";
    return s;
}

struct Sphere {
    const char* name;
    dvec3 L, C;
    double r;
};
const Sphere kSpheres[] = {
    {"below", {0.3, 0.8, 0.1}, {0.0, 2.0, 0.0}, 0.5},
    {"beside", {1.4, 2.0, 0.3}, {0.0, 2.0, 0.0}, 0.5},
    {"near", {0.1, 1.3, 0.0}, {0.0, 2.0, 0.0}, 0.6},  // the light 0.1 r off the surface
};

const double kRhos[] = {0.01, 0.03, 0.1, 0.3};  // rho over |L - P| (the light's size)

std::vector<vec4> run(const std::string& call, const std::string& include, const std::vector<GlslInput>& in,
                      const std::string& definitions = "", const std::string& defines = "") {
    return srefl::test::eval_glsl_at_points(call, {"lib/" + include + ".glsl"}, in, defines, definitions);
}

// ---- the light's visibility, by quadrature over its directions --------------------------------

// The share of the light sphere's directions seen from F, weighted by the floor's cosine, that
// the convex blocker leaves visible: per azimuth of the cap the blocked directions are one
// interval of the polar angle (a plane through F cuts a convex blocker in a convex set), found by
// sampling and bisection, the rest integrated by Gauss-Legendre; the azimuth by the midpoint rule
// (its integrand has kinks where the interval meets the cap's ends: error O(1/np^2)).
double visibility_quadrature(dvec3 F, dvec3 L, double rho, const std::function<bool(dvec3, dvec3)>& blocked, int np = 128) {
    const dvec3 u = glm::normalize(L - F);
    const dvec3 e1 = glm::normalize(glm::cross(u, std::abs(u.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
    const dvec3 e2 = glm::cross(u, e1);
    const double beta = std::asin(rho / glm::length(L - F));
    static const double gx[6] = {-0.9324695142, -0.6612093865, -0.2386191861, 0.2386191861, 0.6612093865, 0.9324695142};
    static const double gw[6] = {0.1713244924, 0.3607615730, 0.4679139346, 0.4679139346, 0.3607615730, 0.1713244924};
    double all = 0.0, seen = 0.0;
    for (int j = 0; j < np; ++j) {
        const double phi = 2.0 * M_PI * (j + 0.5) / np;
        const dvec3 e = std::cos(phi) * e1 + std::sin(phi) * e2;
        auto dir = [&](double t) { return std::cos(t) * u + std::sin(t) * e; };
        auto weight = [&](double t) { return std::max(dir(t).y, 0.0) * std::sin(t); };
        auto integral = [&](double a, double b) {
            double s = 0.0;
            for (int k = 0; k < 6; ++k) s += gw[k] * weight(0.5 * (a + b) + 0.5 * (b - a) * gx[k]);
            return 0.5 * (b - a) * s;
        };
        // Breakpoints of the blocked set along t in [0, beta].
        const int ns = 48;
        std::vector<double> cuts{0.0};
        bool prev = blocked(F, dir(0.0));
        const bool first = prev;
        for (int k = 1; k <= ns; ++k) {
            const double t = beta * k / ns;
            const bool now = blocked(F, dir(t));
            if (now != prev) {
                double lo = beta * (k - 1) / ns, hi = t;
                for (int it = 0; it < 50; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    (blocked(F, dir(mid)) == prev ? lo : hi) = mid;
                }
                cuts.push_back(0.5 * (lo + hi));
            }
            prev = now;
        }
        cuts.push_back(beta);
        bool b = first;
        for (size_t k = 0; k + 1 < cuts.size(); ++k, b = !b) {
            // Each piece in three, so the six nodes follow sin(t) and the cosine closely.
            double piece = 0.0;
            for (int q = 0; q < 3; ++q)
                piece += integral(cuts[k] + (cuts[k + 1] - cuts[k]) * q / 3, cuts[k] + (cuts[k + 1] - cuts[k]) * (q + 1) / 3);
            all += piece;
            if (!b) seen += piece;
        }
    }
    return all > 0.0 ? seen / all : 1.0;
}

bool hits_sphere(dvec3 F, dvec3 d, dvec3 C, double r) {
    const dvec3 w = F - C;
    const double b = glm::dot(w, d), c = glm::dot(w, w) - r * r, disc = b * b - c;
    return disc >= 0.0 && -b - std::sqrt(disc) > 0.0;
}
// Where the ray meets the plane, if ahead.
std::optional<dvec3> plane_hit(dvec3 F, dvec3 d, dvec3 P, dvec3 n) {
    const double dn = glm::dot(d, n);
    if (dn == 0.0) return std::nullopt;
    const double t = glm::dot(P - F, n) / dn;
    if (t <= 0.0) return std::nullopt;
    return F + t * d;
}

// ---- yes/no answers: the band ------------------------------------------------------------------

// The smallest move (of the listed ones, in scene units) of the inputs after which the double
// twin gives the GPU's answer: 64 random moves of each size.
template <class Twin>
double band(const Twin& twin_moved, bool gpu, double scale) {
    static const double widths[] = {1e-8, 3e-8, 1e-7, 3e-7, 1e-6, 3e-6, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 1e-2};
    std::mt19937 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    for (double w : widths)
        for (int k = 0; k < 64; ++k) {
            const dvec3 m1 = glm::normalize(dvec3(g(rng), g(rng), g(rng))), m2 = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
            if (twin_moved(w * scale * m1, w * scale * m2) == gpu) return w;
        }
    return 1.0;
}

// =================================================================================================
// Maps: each case a scene (4 vec4, GLSL hdr_s(0) .. hdr_s(3), picked by the point's in3.w) over a
// window of the floor, the twin in double at the GPU's float inputs.

struct Case {
    std::array<vec4, 4> s{};
    std::function<double(dvec3 F, dvec3 N)> twin;   // the double twin at the GPU's inputs
    std::function<double(dvec3 F)> exact;            // the exact reference (model cases)
    std::function<double(dvec3 F)> model;            // the model's twin where it is not twin(F, up)
    Window w{};
    std::vector<std::pair<dvec3, dvec3>> points;     // receivers (F, N); empty: the floor map
};

std::string scene_glsl(const std::vector<Case>& cases) {
    std::string s = "const vec4 kHdrScene[" + std::to_string(4 * cases.size()) + "] = vec4[](";
    for (size_t k = 0; k < cases.size(); ++k)
        for (int i = 0; i < 4; ++i) {
            const vec4 v = cases[k].s[i];
            s += std::string(k || i ? ", " : "") + "vec4(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ", " + num(v.w) + ")";
        }
    return s + ");\nvec4 hdr_s(int i) { return kHdrScene[4 * int(in3.w) + i]; }\n";
}

// float32: the worst rel-L1 over the cases' maps (n^2 pixel centers) or receiver sets.
double float32_rel_l1(const std::string& stem, const std::string& call, const std::vector<Case>& cases, int n = 64,
                      const std::string& more = "") {
    Batch b;
    for (size_t k = 0; k < cases.size(); ++k) {
        ++b.maps;
        const Case& c = cases[k];
        if (c.points.empty())
            for (const dvec3& F : grid(c.w, n)) b.add({g4(F), g4(kUp), vec4(0.0f), vec4(0.0f, 0.0f, 0.0f, float(k))}, c.twin(F, kUp));
        else
            for (auto [F, N] : c.points) b.add({g4(F), g4(N), vec4(0.0f), vec4(0.0f, 0.0f, 0.0f, float(k))}, c.twin(F, N));
    }
    return b.worst_rel_l1(run(call, stem, b.in, more + scene_glsl(cases)));
}

// model: the worst rel-L1 of the model's twin against the exact reference over n^2 maps.
double model_rel_l1(const std::vector<Case>& cases, int n) {
    double worst = 0.0;
    for (const Case& c : cases) {
        const std::vector<dvec3> F = grid(c.w, n);
        std::vector<double> m(F.size()), e(F.size());
        parallel_for(int(F.size()), [&](int i) {
            m[i] = c.model ? c.model(F[i]) : c.twin(F[i], kUp);
            e[i] = c.exact(F[i]);
        });
        Acc a;
        for (size_t i = 0; i < F.size(); ++i) a.add(m[i], e[i]);
        std::printf("  model map %zu: rel-L1 %.2e\n", size_t(&c - cases.data()), a.rel_l1());
        worst = std::max(worst, a.rel_l1());
    }
    return worst;
}

// One case a scene: make(scene, case) sets its scene, twin (and exact reference, or receivers);
// a case without receivers gets its window: the lit part of its twin at up (plus its exact
// reference where with_exact) over [-R, R]^2, n^2 samples (lit_window).
template <class Scene, class Make>
std::vector<Case> cases_of(const std::vector<Scene>& scenes, Make make, double R = 6.0, int n = 128, bool with_exact = false) {
    std::vector<Case> out;
    for (const Scene& x : scenes) {
        Case c;
        make(x, c);
        if (c.points.empty())
            c.w = with_exact ? lit_window([&](dvec3 F) { return c.twin(F, kUp) + c.exact(F); }, R, n)
                             : lit_window([&](dvec3 F) { return c.twin(F, kUp); }, R, n);
        out.push_back(c);
    }
    return out;
}

// The statement of a function taken as exact in its model: float32's rel-L1 over the cases.
void exact_holds(const std::string& stem, const std::string& call, const std::vector<Case>& cases, const std::string& more = "") {
    holds(stem, {float32_rel_l1(stem, call, cases, 64, more), "rel-L1"}, std::nullopt);
}

// ... and of a model: float32's rel-L1 over the f32 cases, the model's over the model cases' n^2 maps.
void model_holds(const std::string& stem, const std::string& call, const std::vector<Case>& f32, const std::vector<Case>& model,
                 int n, const std::string& more = "") {
    const double f = float32_rel_l1(stem, call, f32, 64, more);
    holds(stem, {f, "rel-L1"}, Measured{model_rel_l1(model, n), "rel-L1"});
}

// The pixel's mean of E over the n x n pixel centers' cells (sub x sub midpoints).
std::function<double(dvec3)> pixel_mean(std::function<double(dvec3)> E, double dx, double dz, int sub) {
    return [=](dvec3 F) {
        double s = 0.0;
        for (int j = 0; j < sub; ++j)
            for (int i = 0; i < sub; ++i) s += E(F + dvec3(dx * ((i + 0.5) / sub - 0.5), 0.0, dz * ((j + 0.5) / sub - 0.5)));
        return s / (sub * sub);
    };
}

std::array<vec4, 4> disc_scene(dvec3 L, double rho, dvec3 P, dvec3 n, double r, vec4 s3 = vec4(0.0f)) {
    return {g4(L, rho), g4(P, r), g4(n), s3};
}
const char* kDiscArgs = "hdr_s(0).xyz, 1.0, hdr_s(0).w, hdr_s(1).xyz, hdr_s(2).xyz, hdr_s(1).w, 1.0";

// The disc scenes at each rho/|L - P| (0: the point light), rounded as the GPU gets them.
struct DiscAt {
    dvec3 L, P, n;
    double rho, r, q;
    const char* name;
};
std::vector<DiscAt> disc_scenes(const std::vector<double>& qs) {
    std::vector<DiscAt> out;
    for (const Disc& d : kDiscs)
        for (double q : qs) out.push_back({fl(d.L), fl(d.P), fl(d.n), fl(q * glm::length(d.L - d.P)), fl(d.r), q, d.name});
    return out;
}

TEST(HeaderErrors_GL, circle_irradiance_exact) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("circle_irradiance_exact",
                "srefl_circle_irradiance_exact(in0.xyz, hdr_s(0).xyz, 1.0, hdr_s(1).xyz, hdr_s(2).xyz, hdr_s(1).w, 1.0)",
                cases_of(disc_scenes({0.0}), [](const DiscAt& d, Case& c) {
                    c.s = disc_scene(d.L, 0.0, d.P, d.n, d.r);
                    c.twin = [d](dvec3 F, dvec3) { return ref::circle_irradiance_exact(F, d.L, 1.0, d.P, d.n, d.r, 1.0); };
                }));
}

std::vector<std::pair<dvec3, dvec3>> scene_receivers(unsigned seed) { return receivers({-3, 0, -3}, {3, 3, 3}, 8192, seed); }

TEST(HeaderErrors_GL, circle_irradiance_exact_at) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("circle_irradiance_exact_at",
                "srefl_circle_irradiance_exact_at(in0.xyz, in1.xyz, hdr_s(0).xyz, 1.0, hdr_s(1).xyz, hdr_s(2).xyz, hdr_s(1).w, 1.0)",
                cases_of(disc_scenes({0.0}), [](const DiscAt& d, Case& c) {
                    c.s = disc_scene(d.L, 0.0, d.P, d.n, d.r);
                    c.twin = [d](dvec3 F, dvec3 N) { return ref::circle_irradiance_exact_at(F, N, d.L, 1.0, d.P, d.n, d.r, 1.0); };
                    c.points = scene_receivers(3);
                }));
}

// The paper's eq. 2-3 divides by h = d - yl: horizontal discs with the light from 0.05 d to 0.95 d
// under the disc's plane.
std::vector<DiscAt> paper_scenes() {
    std::vector<DiscAt> out;
    for (double hd : {0.05, 0.3, 0.95})
        out.push_back({fl(dvec3(0.2, 2.0 - 2.0 * hd, 0.1)), fl(dvec3(0.0, 2.0, 0.0)), kUp * -1.0, 0.0, 0.5, hd, "paper"});
    return out;
}

TEST(HeaderErrors_GL, circle_irradiance_paper) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("circle_irradiance_paper", "srefl_circle_irradiance_paper(in0.xyz, hdr_s(0).xyz, 1.0, hdr_s(1).xyz, hdr_s(1).w, 1.0)",
                cases_of(paper_scenes(), [](const DiscAt& d, Case& c) {
                    c.s = disc_scene(d.L, 0.0, d.P, d.n, d.r);
                    c.twin = [d](dvec3 F, dvec3) { return ref::circle_irradiance_paper(F, d.L, 1.0, d.P, d.r, 1.0); };
                }, 24.0));
}

TEST(HeaderErrors_GL, circle_irradiance_paper_at) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("circle_irradiance_paper_at",
                "srefl_circle_irradiance_paper_at(in0.xyz, in1.xyz, hdr_s(0).xyz, 1.0, hdr_s(1).xyz, hdr_s(1).w, 1.0)",
                cases_of(paper_scenes(), [](const DiscAt& d, Case& c) {
                    c.s = disc_scene(d.L, 0.0, d.P, d.n, d.r);
                    c.twin = [d](dvec3 F, dvec3 N) { return ref::circle_irradiance_paper_at(F, N, d.L, 1.0, d.P, d.r, 1.0); };
                    c.points = scene_receivers(4);
                }));
}

TEST(HeaderErrors_GL, circle_irradiance_patch) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("circle_irradiance_patch", "srefl_circle_irradiance_patch(in0.xyz, hdr_s(0).xyz, hdr_s(1).xyz, 1.0)",
                cases_of(paper_scenes(), [](const DiscAt& d, Case& c) {
                    // The characteristic points in double on the host, rounded as a uniform would be.
                    const dvec3 spot = fl(ref::circle_patch_paper(d.L, d.P, d.r)), Lv = fl(ref::mirror_virtual_light(d.L, d.P, d.n));
                    c.s = {g4(spot), g4(Lv), vec4(0.0f), vec4(0.0f)};
                    c.twin = [=](dvec3 F, dvec3) { return ref::circle_irradiance_patch(F, spot, Lv, 1.0); };
                }, 24.0));
}

TEST(HeaderErrors_GL, circle_irradiance_sized) {
    SREFL_REQUIRE_CONTEXT();
    const std::vector<Case> cases = cases_of(disc_scenes({0.01, 0.03, 0.1, 0.3}), [](const DiscAt& d, Case& c) {
        c.s = disc_scene(d.L, d.rho, d.P, d.n, d.r);
        c.twin = [d](dvec3 F, dvec3 N) { return ref::circle_irradiance_sized(F, N, d.L, 1.0, d.rho, d.P, d.n, d.r, 1.0); };
        c.exact = [d](dvec3 F) { return ref::circle_irradiance_sized_cone(F, kUp, d.L, 1.0, d.rho, d.P, d.n, d.r, 1.0, 1e-8); };
    });
    model_holds("circle_irradiance_sized", std::string("srefl_circle_irradiance_sized(in0.xyz, in1.xyz, ") + kDiscArgs + ")", cases, cases, 32);
}

// The filter against the pixel's mean of the exact point formula (32^2 sub-samples a pixel): the
// point light, whose hard edge the filter exists for.
TEST(HeaderErrors_GL, circle_irradiance_filtered) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<Case> f32, model;
    for (const DiscAt& d : disc_scenes({0.0, 0.01, 0.1, 0.3})) {
        Case c;
        c.twin = [d](dvec3 F, dvec3) { return ref::circle_irradiance_sized(F, kUp, d.L, 1.0, std::max(d.rho, 1e-9), d.P, d.n, d.r, 1.0); };
        c.w = lit_window([&](dvec3 F) { return c.twin(F, kUp) + ref::circle_irradiance_exact(F, d.L, 1.0, d.P, d.n, d.r, 1.0); });
        for (int n : {64, 32}) {
            const dvec3 Fx = fl(dvec3((c.w.x1 - c.w.x0) / n, 0, 0)), Fy = fl(dvec3(0, 0, (c.w.z1 - c.w.z0) / n));
            Case k = c;
            k.s = disc_scene(d.L, d.rho, d.P, d.n, d.r, vec4(float(Fx.x), float(Fy.z), 0.0f, 0.0f));
            k.twin = [=](dvec3 F, dvec3) { return ref::circle_irradiance_filtered(F, kUp, Fx, Fy, d.L, 1.0, d.rho, d.P, d.n, d.r, 1.0); };
            k.exact = pixel_mean([=](dvec3 F) { return ref::circle_irradiance_exact(F, d.L, 1.0, d.P, d.n, d.r, 1.0); }, Fx.x, Fy.z, 32);
            if (n == 64) f32.push_back(k);
            else if (d.rho == 0.0) model.push_back(k);
        }
    }
    model_holds("circle_irradiance_filtered",
                std::string("srefl_circle_irradiance_filtered(in0.xyz, in1.xyz, vec3(hdr_s(3).x, 0.0, 0.0), vec3(0.0, 0.0, hdr_s(3).y), ") +
                    kDiscArgs + ")",
                f32, model, 32);
}

// ---- polygons --------------------------------------------------------------------------------

struct PolyAt {
    Polygon p;
    double rho, q;
    int index;
};
std::vector<PolyAt> polygon_scenes(const std::vector<double>& qs) {
    std::vector<PolyAt> out;
    const std::vector<Polygon> ps = polygons();
    for (size_t k = 0; k < ps.size(); ++k)
        for (double q : qs) {
            Polygon p = ps[k];
            p.L = fl(p.L);
            out.push_back({p, fl(q * glm::length(p.L - p.P)), q, int(k)});
        }
    return out;
}
std::array<vec4, 4> polygon_scene(const PolyAt& a, vec4 s3 = vec4(0.0f)) {
    return {g4(a.p.L, a.rho), g4(a.p.P, double(a.index)), g4(a.p.n, double(a.p.count)), s3};
}
const char* kPolyArgs = "hdr_s(0).xyz, 1.0, hdr_s(0).w, hdr_s(1).xyz, hdr_s(2).xyz, hdr_polygon(int(hdr_s(1).w)), int(hdr_s(2).w), 1.0";
const char* kPolyPointArgs = "hdr_s(0).xyz, 1.0, hdr_s(1).xyz, hdr_s(2).xyz, hdr_polygon(int(hdr_s(1).w)), int(hdr_s(2).w), 1.0";

TEST(HeaderErrors_GL, polygon_irradiance_exact) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("polygon_irradiance_exact", std::string("srefl_polygon_irradiance_exact(in0.xyz, ") + kPolyPointArgs + ")",
                cases_of(polygon_scenes({0.0}), [](const PolyAt& a, Case& c) {
                    c.s = polygon_scene(a);
                    c.twin = [a](dvec3 F, dvec3) { return ref::polygon_irradiance_exact(F, a.p.L, 1.0, a.p.P, a.p.n, a.p.W, a.p.count, 1.0); };
                }),
                polygon_glsl(polygons()));
}

TEST(HeaderErrors_GL, polygon_irradiance_exact_at) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("polygon_irradiance_exact_at", std::string("srefl_polygon_irradiance_exact_at(in0.xyz, in1.xyz, ") + kPolyPointArgs + ")",
                cases_of(polygon_scenes({0.0}), [](const PolyAt& a, Case& c) {
                    c.s = polygon_scene(a);
                    c.twin = [a](dvec3 F, dvec3 N) {
                        return ref::polygon_irradiance_exact_at(F, N, a.p.L, 1.0, a.p.P, a.p.n, a.p.W, a.p.count, 1.0);
                    };
                    c.points = scene_receivers(5);
                }),
                polygon_glsl(polygons()));
}

TEST(HeaderErrors_GL, polygon_irradiance_patch) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<Case> cases;
    std::vector<Polygon> images;  // the patch's corners as polygons for the GLSL constants
    for (const PolyAt& a : polygon_scenes({0.0})) {
        const ref::PolygonPatch patch = ref::polygon_patch_paper(a.p.L, a.p.P, a.p.n, a.p.W, a.p.count);
        ASSERT_TRUE(patch.bounded) << a.p.name;
        Polygon img = a.p;
        for (int i = 0; i < patch.count; ++i) img.V[i] = fl(patch.points[i]), img.W[i] = img.V[i];
        const dvec3 Lv = fl(patch.virtual_light);
        Case c;
        c.s = {g4(Lv), vec4(0.0f, 0.0f, 0.0f, float(images.size())), vec4(0.0f, 0.0f, 0.0f, float(patch.count)), vec4(0.0f)};
        const ref::PolygonVertices W = img.W;
        const int count = patch.count;
        c.twin = [=](dvec3 F, dvec3) { return ref::polygon_irradiance_patch(F, W, count, Lv, 1.0); };
        c.w = lit_window([&](dvec3 F) { return c.twin(F, kUp); });
        images.push_back(img);
        cases.push_back(c);
    }
    exact_holds("polygon_irradiance_patch",
                "srefl_polygon_irradiance_patch(in0.xyz, hdr_polygon(int(hdr_s(1).w)), int(hdr_s(2).w), hdr_s(0).xyz, 1.0)", cases,
                polygon_glsl(images));
}

TEST(HeaderErrors_GL, polygon_irradiance_sized) {
    SREFL_REQUIRE_CONTEXT();
    const std::vector<Case> cases = cases_of(polygon_scenes({0.01, 0.03, 0.1, 0.3}), [](const PolyAt& a, Case& c) {
        c.s = polygon_scene(a);
        c.twin = [a](dvec3 F, dvec3 N) { return ref::polygon_irradiance_sized(F, N, a.p.L, 1.0, a.rho, a.p.P, a.p.n, a.p.W, a.p.count, 1.0); };
        c.exact = [a](dvec3 F) {
            return ref::polygon_irradiance_sized_cone(F, kUp, a.p.L, 1.0, a.rho, a.p.P, a.p.n, a.p.W, a.p.count, 1.0, 1e-8);
        };
    });
    model_holds("polygon_irradiance_sized", std::string("srefl_polygon_irradiance_sized(in0.xyz, in1.xyz, ") + kPolyArgs + ")", cases, cases,
                32, polygon_glsl(polygons()));
}

TEST(HeaderErrors_GL, polygon_irradiance_filtered) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<Case> f32, model;
    for (const PolyAt& a : polygon_scenes({0.0, 0.01, 0.1, 0.3})) {
        auto exact_point = [a](dvec3 F) { return ref::polygon_irradiance_exact(F, a.p.L, 1.0, a.p.P, a.p.n, a.p.W, a.p.count, 1.0); };
        const Window w = lit_window([&](dvec3 F) {
            return exact_point(F) + ref::polygon_irradiance_sized(F, kUp, a.p.L, 1.0, std::max(a.rho, 1e-9), a.p.P, a.p.n, a.p.W, a.p.count, 1.0);
        });
        for (int n : {64, 32}) {
            const dvec3 Fx = fl(dvec3((w.x1 - w.x0) / n, 0, 0)), Fy = fl(dvec3(0, 0, (w.z1 - w.z0) / n));
            Case c;
            c.w = w;
            c.s = polygon_scene(a, vec4(float(Fx.x), float(Fy.z), 0.0f, 0.0f));
            c.twin = [=](dvec3 F, dvec3) {
                return ref::polygon_irradiance_filtered(F, kUp, Fx, Fy, a.p.L, 1.0, a.rho, a.p.P, a.p.n, a.p.W, a.p.count, 1.0);
            };
            c.exact = pixel_mean(exact_point, Fx.x, Fy.z, 32);
            if (n == 64) f32.push_back(c);
            else if (a.rho == 0.0) model.push_back(c);
        }
    }
    model_holds("polygon_irradiance_filtered",
                std::string("srefl_polygon_irradiance_filtered(in0.xyz, in1.xyz, vec3(hdr_s(3).x, 0.0, 0.0), vec3(0.0, 0.0, hdr_s(3).y), ") +
                    kPolyArgs + ")",
                f32, model, 32, polygon_glsl(polygons()));
}

// ---- spheres ---------------------------------------------------------------------------------

std::array<vec4, 4> sphere_scene(dvec3 L, double rho, dvec3 C, double r) { return {g4(L, rho), g4(C, r), vec4(0.0f), vec4(0.0f)}; }
const char* kSphereArgs = "hdr_s(0).xyz, 1.0, hdr_s(1).xyz, hdr_s(1).w, 1.0";
const char* kSphereSizedArgs = "hdr_s(0).xyz, 1.0, hdr_s(0).w, hdr_s(1).xyz, hdr_s(1).w, 1.0";

struct SphereAt {
    dvec3 L, C;
    double r, rho, q;
};
std::vector<std::pair<dvec3, dvec3>> outside_sphere(const std::vector<std::pair<dvec3, dvec3>>& receivers, const SphereAt& s) {
    std::vector<std::pair<dvec3, dvec3>> out;
    for (auto p : receivers)
        if (glm::length(p.first - s.C) > s.r) out.push_back(p);
    return out;
}
std::vector<SphereAt> sphere_scenes(const std::vector<double>& qs, int count = 3) {
    std::vector<SphereAt> out;
    for (int k = 0; k < count; ++k)
        for (double q : qs) {
            const Sphere& s = kSpheres[k];
            out.push_back({fl(s.L), fl(s.C), fl(s.r), fl(q * glm::length(s.L - s.C)), q});
        }
    return out;
}

TEST(HeaderErrors_GL, sphere_irradiance_exact) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("sphere_irradiance_exact", std::string("srefl_sphere_irradiance_exact(in0.xyz, ") + kSphereArgs + ")",
                cases_of(sphere_scenes({0.0}), [](const SphereAt& s, Case& c) {
                    c.s = sphere_scene(s.L, 0.0, s.C, s.r);
                    c.twin = [s](dvec3 F, dvec3) { return ref::sphere_irradiance_exact(F, s.L, 1.0, s.C, s.r, 1.0); };
                }));
}

TEST(HeaderErrors_GL, sphere_irradiance_exact_at) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("sphere_irradiance_exact_at", std::string("srefl_sphere_irradiance_exact_at(in0.xyz, in1.xyz, ") + kSphereArgs + ")",
                cases_of(sphere_scenes({0.0}), [](const SphereAt& s, Case& c) {
                    c.s = sphere_scene(s.L, 0.0, s.C, s.r);
                    c.twin = [s](dvec3 F, dvec3 N) { return ref::sphere_irradiance_exact_at(F, N, s.L, 1.0, s.C, s.r, 1.0); };
                    c.points = outside_sphere(scene_receivers(6), s);
                }));
}

// The paper's model against the exact sphere (its error is the model's: a bounded patch).
TEST(HeaderErrors_GL, sphere_irradiance_paper) {
    SREFL_REQUIRE_CONTEXT();
    const std::vector<Case> cases = cases_of(sphere_scenes({0.0}), [](const SphereAt& s, Case& c) {
        c.s = sphere_scene(s.L, 0.0, s.C, s.r);
        c.twin = [s](dvec3 F, dvec3) { return ref::sphere_irradiance_paper(F, s.L, 1.0, s.C, s.r, 1.0); };
        c.exact = [s](dvec3 F) { return ref::sphere_irradiance_exact(F, s.L, 1.0, s.C, s.r, 1.0); };
    }, 6.0, 128, true);
    model_holds("sphere_irradiance_paper", std::string("srefl_sphere_irradiance_paper(in0.xyz, ") + kSphereArgs + ")", cases, cases, 64);
}

TEST(HeaderErrors_GL, sphere_irradiance_paper_at) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<Case> cases;
    double worst_model = 0.0;
    for (const SphereAt& s : sphere_scenes({0.0})) {
        Case c;
        c.s = sphere_scene(s.L, 0.0, s.C, s.r);
        c.twin = [s](dvec3 F, dvec3 N) { return ref::sphere_irradiance_paper_at(F, N, s.L, 1.0, s.C, s.r, 1.0); };
        c.points = outside_sphere(scene_receivers(7), s);
        Acc a;
        for (auto [F, N] : c.points) a.add(c.twin(F, N), ref::sphere_irradiance_exact_at(F, N, s.L, 1.0, s.C, s.r, 1.0));
        worst_model = std::max(worst_model, a.rel_l1());
        cases.push_back(c);
    }
    const double f = float32_rel_l1("sphere_irradiance_paper_at", std::string("srefl_sphere_irradiance_paper_at(in0.xyz, in1.xyz, ") + kSphereArgs + ")",
                                    cases);
    holds("sphere_irradiance_paper_at", {f, "rel-L1"}, Measured{worst_model, "rel-L1"});
}

TEST(HeaderErrors_GL, sphere_irradiance_paper_sized) {
    SREFL_REQUIRE_CONTEXT();
    const std::vector<Case> cases = cases_of(sphere_scenes({0.01, 0.1, 0.3}, 2), [](const SphereAt& s, Case& c) {
        c.s = sphere_scene(s.L, s.rho, s.C, s.r);
        c.twin = [s](dvec3 F, dvec3 N) { return ref::sphere_irradiance_paper_sized(F, N, s.L, 1.0, s.rho, s.C, s.r, 1.0); };
        // Against the exact sphere's rule in double (itself within 7e-4 of the light's integral).
        c.exact = [s](dvec3 F) { return ref::sphere_irradiance_exact_sized(F, kUp, s.L, 1.0, s.rho, s.C, s.r, 1.0); };
    }, 6.0, 48, true);
    model_holds("sphere_irradiance_paper_sized",
                std::string("srefl_sphere_irradiance_paper_sized(in0.xyz, in1.xyz, ") + kSphereSizedArgs + ")", cases, cases, 32);
}

TEST(HeaderErrors_GL, sphere_irradiance_paper_filtered) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<Case> f32, model;
    for (const SphereAt& s : sphere_scenes({0.0, 0.01, 0.1, 0.3}, 2)) {
        const Window w = lit_window([&](dvec3 F) {
            return ref::sphere_irradiance_paper_sized(F, kUp, s.L, 1.0, std::max(s.rho, 1e-9), s.C, s.r, 1.0) +
                   ref::sphere_irradiance_exact(F, s.L, 1.0, s.C, s.r, 1.0);
        });
        for (int n : {64, 32}) {
            const dvec3 Fx = fl(dvec3((w.x1 - w.x0) / n, 0, 0)), Fy = fl(dvec3(0, 0, (w.z1 - w.z0) / n));
            Case c;
            c.w = w;
            c.s = {g4(s.L, s.rho), g4(s.C, s.r), vec4(0.0f), vec4(float(Fx.x), float(Fy.z), 0.0f, 0.0f)};
            c.twin = [=](dvec3 F, dvec3) { return ref::sphere_irradiance_paper_filtered(F, Fx, Fy, s.L, 1.0, s.rho, s.C, s.r, 1.0); };
            c.exact = pixel_mean([=](dvec3 F) { return ref::sphere_irradiance_exact(F, s.L, 1.0, s.C, s.r, 1.0); }, Fx.x, Fy.z, 16);
            if (n == 64) f32.push_back(c);
            else if (s.rho == 0.0) model.push_back(c);
        }
    }
    model_holds("sphere_irradiance_paper_filtered",
                std::string("srefl_sphere_irradiance_paper_filtered(in0.xyz, vec3(hdr_s(3).x, 0.0, 0.0), vec3(0.0, 0.0, hdr_s(3).y), ") +
                    kSphereSizedArgs + ")",
                f32, model, 32);
}

// The exact sphere under a light with a size: float32 on 48^2 maps; the rule against the light's
// surface integral (32 x 64 nodes a half) on 10^2 maps (it costs ~5 ms a point).
double sphere_sized_float32() {
    static const double worst = float32_rel_l1(
        "sphere_irradiance_exact_sized", std::string("srefl_sphere_irradiance_exact_sized(in0.xyz, in1.xyz, ") + kSphereSizedArgs + ")",
        cases_of(sphere_scenes({0.01, 0.03, 0.1, 0.3}), [](const SphereAt& s, Case& c) {
            c.s = sphere_scene(s.L, s.rho, s.C, s.r);
            c.twin = [s](dvec3 F, dvec3 N) { return ref::sphere_irradiance_exact_sized(F, N, s.L, 1.0, s.rho, s.C, s.r, 1.0); };
        }, 6.0, 48),
        48);
    return worst;
}

TEST(HeaderErrors_GL, sphere_irradiance_exact_sized) {
    SREFL_REQUIRE_CONTEXT();
    const double f = sphere_sized_float32();
    const double m = model_rel_l1(cases_of(sphere_scenes({0.01, 0.1, 0.3}, 2), [](const SphereAt& s, Case& c) {
        c.twin = [s](dvec3 F, dvec3 N) { return ref::sphere_irradiance_exact_sized(F, N, s.L, 1.0, s.rho, s.C, s.r, 1.0); };
        c.exact = [s](dvec3 F) { return ref::sphere_irradiance_sized_surface(F, kUp, s.L, 1.0, s.rho, s.C, s.r, 1.0, 32, 64); };
    }, 6.0, 48), 10);
    holds("sphere_irradiance_exact_sized", {f, "rel-L1"}, Measured{m, "rel-L1"});
}

// Its only caller's maps measure the ray (its inputs are the caller's intermediate values).
TEST(HeaderErrors_GL, sphere_sized_ray) {
    SREFL_REQUIRE_CONTEXT();
    holds("sphere_sized_ray", {sphere_sized_float32(), "rel-L1"}, std::nullopt);
}

// ---- cylinders -------------------------------------------------------------------------------

struct Cyl {
    dvec3 L, C, axis;
    double r, h, rho, q;
};
std::vector<Cyl> cylinder_scenes(const std::vector<double>& qs, int count = 3) {
    const Cyl base[] = {
        {{1.5, 2.0, 0.0}, {0.0, 2.0, 0.0}, {0.0, 1.0, 0.0}, 0.5, 2.0, 0, 0},                      // vertical, beside
        {{0.0, 1.0, 0.0}, {0.0, 2.0, 0.0}, {0.0, 0.0, 1.0}, 0.5, 2.0, 0, 0},                      // horizontal, below
        {{0.8, 0.9, 0.4}, {0.0, 2.0, 0.0}, glm::normalize(dvec3(1.0, 1.0, 0.5)), 0.4, 1.5, 0, 0},  // oblique
    };
    std::vector<Cyl> out;
    for (int k = 0; k < count; ++k)
        for (double q : qs) {
            Cyl c = base[k];
            c.L = fl(c.L), c.C = fl(c.C), c.axis = fl(c.axis), c.rho = fl(q * glm::length(c.L - c.C)), c.q = q;
            out.push_back(c);
        }
    return out;
}
std::array<vec4, 4> cylinder_scene(const Cyl& c) { return {g4(c.L, c.rho), g4(c.C, c.r), g4(c.axis, c.h), vec4(0.0f)}; }
const char* kCylArgs = "hdr_s(0).xyz, 1.0, hdr_s(1).xyz, hdr_s(2).xyz, hdr_s(1).w, hdr_s(2).w, 1.0";

TEST(HeaderErrors_GL, cylinder_irradiance_exact) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("cylinder_irradiance_exact", std::string("srefl_cylinder_irradiance_exact(in0.xyz, ") + kCylArgs + ")",
                cases_of(cylinder_scenes({0.0}), [](const Cyl& y, Case& c) {
                    c.s = cylinder_scene(y);
                    c.twin = [y](dvec3 F, dvec3) { return ref::cylinder_irradiance_exact(F, y.L, 1.0, y.C, y.axis, y.r, y.h, 1.0); };
                }, 12.0));
}

TEST(HeaderErrors_GL, cylinder_irradiance_exact_at) {
    SREFL_REQUIRE_CONTEXT();
    exact_holds("cylinder_irradiance_exact_at", std::string("srefl_cylinder_irradiance_exact_at(in0.xyz, in1.xyz, ") + kCylArgs + ")",
                cases_of(cylinder_scenes({0.0}), [](const Cyl& y, Case& c) {
                    c.s = cylinder_scene(y);
                    c.twin = [y](dvec3 F, dvec3 N) { return ref::cylinder_irradiance_exact_at(F, N, y.L, 1.0, y.C, y.axis, y.r, y.h, 1.0); };
                    c.points = scene_receivers(8);
                }));
}

// float32 on 64^2 maps; the form against the light's surface integral (16 x 32 nodes a half) on
// 10^2 maps (~1.2 ms a point).
TEST(HeaderErrors_GL, cylinder_irradiance_sized) {
    SREFL_REQUIRE_CONTEXT();
    const std::vector<Case> cases = cases_of(cylinder_scenes({0.01, 0.1, 0.3}), [](const Cyl& y, Case& c) {
        c.s = cylinder_scene(y);
        c.twin = [y](dvec3 F, dvec3 N) { return ref::cylinder_irradiance_sized(F, N, y.L, 1.0, y.rho, y.C, y.axis, y.r, y.h, 1.0); };
        c.exact = [y](dvec3 F) { return ref::cylinder_irradiance_sized_surface(F, kUp, y.L, 1.0, y.rho, y.C, y.axis, y.r, y.h, 1.0, 16, 32); };
    }, 12.0, 64);
    const std::vector<Case> model(cases.begin(), cases.begin() + 6);  // vertical and horizontal (the oblique one: float32 only)
    model_holds("cylinder_irradiance_sized",
                "srefl_cylinder_irradiance_sized(in0.xyz, in1.xyz, hdr_s(0).xyz, 1.0, hdr_s(0).w, hdr_s(1).xyz, hdr_s(2).xyz, hdr_s(1).w, "
                "hdr_s(2).w, 1.0)",
                cases, model, 10);
}

// ---- the light's visibility ------------------------------------------------------------------

// Light 2 over the floor, the blocker halfway (as LightVisibility's tables), rho/|L - F| 0.01 to
// 0.3; maps over the shadow and its penumbra. float32: max |error| of the fraction on 64^2 maps;
// the model: against the quadrature on 20^2 maps and a line of 61 points across each.
struct VisCase {
    std::array<vec4, 4> s;
    std::function<double(dvec3)> model;
    std::function<bool(dvec3, dvec3)> blocked;
    dvec3 L;
    double rho;
    Window w;
};

void visibility_holds(const std::string& stem, const std::string& call, std::vector<VisCase> cases, const std::string& more = "") {
    for (VisCase& v : cases) {
        double x0 = 1e9, z0 = 1e9, x1 = -1e9, z1 = -1e9;
        for (int j = 0; j < 160; ++j)
            for (int i = 0; i < 160; ++i) {
                const dvec3 F(-3 + 6.0 * (i + 0.5) / 160, 0.0, -3 + 6.0 * (j + 0.5) / 160);
                if (v.model(F) < 1.0) x0 = std::min(x0, F.x), x1 = std::max(x1, F.x), z0 = std::min(z0, F.z), z1 = std::max(z1, F.z);
            }
        const double p = 0.1 * (x1 - x0) + 0.04;
        v.w = {x0 - p, z0 - p, x1 + p, z1 + p};
    }
    std::vector<Case> f32;
    for (const VisCase& v : cases) {
        Case c;
        c.s = v.s;
        c.twin = [v](dvec3 F, dvec3) { return v.model(F); };
        c.w = v.w;
        f32.push_back(c);
    }
    Batch b;
    for (size_t k = 0; k < f32.size(); ++k) {
        ++b.maps;
        for (const dvec3& F : grid(f32[k].w, 64)) b.add({g4(F), g4(kUp), vec4(0.0f), vec4(0.0f, 0.0f, 0.0f, float(k))}, f32[k].twin(F, kUp));
    }
    const std::vector<vec4> got = run(call, stem, b.in, more + scene_glsl(f32));
    double f = 0.0;
    for (size_t k = 0; k < got.size(); ++k) f = std::max(f, std::abs(double(got[k].x) - b.want[k]));
    double m = 0.0;
    for (const VisCase& v : cases) {
        // The map, and a denser line across the shadow through the blocker's foot (z = 0), where
        // the penumbra is steepest: a coarse map's samples can miss its worst point.
        std::vector<dvec3> F = grid(v.w, 20);
        for (int i = 0; i <= 60; ++i) F.push_back(fl(dvec3(v.w.x0 + (v.w.x1 - v.w.x0) * i / 60.0, 0.0, 0.0)));
        std::vector<double> e(F.size());
        parallel_for(int(F.size()), [&](int i) { e[i] = std::abs(v.model(F[i]) - visibility_quadrature(F[i], v.L, v.rho, v.blocked)); });
        for (double x : e) m = std::max(m, x);
    }
    holds(stem, {f, "abs"}, Measured{m, "abs"});
}

TEST(HeaderErrors_GL, sphere_light_visibility) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<VisCase> cases;
    for (double ratio : {1.0, 3.0})
        for (double q : kRhos) {
            if (ratio * q * 2.0 >= 0.9) continue;  // the blocker would reach the floor
            const dvec3 L = fl(dvec3(0.0, 2.0, 0.0)), C = fl(dvec3(0.05, 1.0, 0.0));
            const double rho = fl(2.0 * q), r = fl(ratio * rho);
            cases.push_back({{g4(L, rho), g4(C, r), vec4(0.0f), vec4(0.0f)},
                             [=](dvec3 F) { return ref::sphere_light_visibility(F, L, rho, C, r); },
                             [=](dvec3 F, dvec3 d) { return hits_sphere(F, d, C, r); }, L, rho, {}});
        }
    visibility_holds("sphere_light_visibility", "srefl_sphere_light_visibility(in0.xyz, hdr_s(0).xyz, hdr_s(0).w, hdr_s(1).xyz, hdr_s(1).w)", cases);
}

TEST(HeaderErrors_GL, disc_light_visibility) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<VisCase> cases;
    for (double tilt : {0.0, 0.4})
        for (double q : kRhos) {
            const dvec3 L = fl(dvec3(0.0, 2.0, 0.0)), P = fl(dvec3(0.0, 1.0, 0.0)), n = fl(glm::normalize(dvec3(tilt, 1.0, 0.0)));
            const double rho = fl(2.0 * q), r = 0.3;
            cases.push_back({{g4(L, rho), g4(P, r), g4(n), vec4(0.0f)},
                             [=](dvec3 F) { return ref::disc_light_visibility(F, L, rho, P, n, r); },
                             [=](dvec3 F, dvec3 d) {
                                 const auto x = plane_hit(F, d, P, n);
                                 return x && glm::length(*x - P) < r;
                             },
                             L, rho, {}});
        }
    visibility_holds("disc_light_visibility",
                     "srefl_disc_light_visibility(in0.xyz, hdr_s(0).xyz, hdr_s(0).w, hdr_s(1).xyz, hdr_s(2).xyz, hdr_s(1).w)", cases);
}

bool inside_convex(const Polygon& p, dvec3 x) {  // on the polygon's plane
    double sign = 0.0;
    for (int i = 0; i < p.count; ++i) {
        const dvec3 a = p.V[i], b = p.V[(i + 1) % p.count];
        const double e = glm::dot(glm::cross(b - a, x - a), p.n);
        if (sign == 0.0) sign = e > 0 ? 1 : -1;
        if (e * sign < 0.0) return false;
    }
    return true;
}

TEST(HeaderErrors_GL, polygon_light_visibility) {
    SREFL_REQUIRE_CONTEXT();
    // A square of side 0.6 halfway and the tilted triangle shrunk and lowered there.
    std::vector<Polygon> ps(2);
    ps[0].V = {{-0.3, 1.0, -0.3}, {0.3, 1.0, -0.3}, {0.3, 1.0, 0.3}, {-0.3, 1.0, 0.3}};
    ps[1].V = {{-0.35, 1.1, -0.25}, {0.4, 0.95, -0.2}, {0.05, 1.05, 0.4}};
    for (Polygon& p : ps) {
        dvec3 c(0.0);
        for (const dvec3& v : p.V) c += fl(v) / double(p.V.size());
        for (dvec3& v : p.V) v = fl(v);
        p.P = fl(c), p.n = fl(glm::normalize(glm::cross(p.V[1] - p.V[0], p.V[2] - p.V[0]))), p.W = ref::polygon_vertices(p.V),
        p.count = int(p.V.size());
    }
    std::vector<VisCase> cases;
    for (int k = 0; k < 2; ++k)
        for (double q : kRhos) {
            const Polygon p = ps[k];
            const dvec3 L = fl(dvec3(0.0, 2.0, 0.0));
            const double rho = fl(2.0 * q);
            cases.push_back({{g4(L, rho), g4(p.P, double(k)), g4(p.n, double(p.count)), vec4(0.0f)},
                             [=](dvec3 F) { return ref::polygon_light_visibility(F, L, rho, p.P, p.n, p.W, p.count); },
                             [=](dvec3 F, dvec3 d) {
                                 const auto x = plane_hit(F, d, p.P, p.n);
                                 return x && inside_convex(p, *x);
                             },
                             L, rho, {}});
        }
    visibility_holds("polygon_light_visibility",
                     "srefl_polygon_light_visibility(in0.xyz, hdr_s(0).xyz, hdr_s(0).w, hdr_s(1).xyz, hdr_s(2).xyz, "
                     "hdr_polygon(int(hdr_s(1).w)), int(hdr_s(2).w))",
                     cases, polygon_glsl(ps));
}

// =================================================================================================
// Point sources, virtual lights, reflection points: dense inputs about the scenes.

std::vector<GlslInput> random_inputs(int count, unsigned seed, const std::function<bool(std::mt19937&, GlslInput&)>& make) {
    std::mt19937 rng(seed);
    std::vector<GlslInput> out;
    while (int(out.size()) < count) {
        GlslInput g{};
        if (make(rng, g)) out.push_back(g);
    }
    return out;
}
double uni(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
dvec3 uvec(std::mt19937& rng) {
    for (;;) {
        const dvec3 v(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1));
        if (glm::length(v) > 0.2 && glm::length(v) < 1.0) return glm::normalize(v);
    }
}
dvec3 d3(const vec4& v) { return dvec3(vec3(v)); }

// The statement of a function taken as exact, measured on inputs: the worst of err(input, the
// GPU's output) over them (a skipped input's err 0).
template <class Err>
void worst_holds(const std::string& stem, const char* metric, const std::string& call, const std::vector<GlslInput>& in, Err err) {
    const std::vector<vec4> got = run(call, stem, in);
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k) f = std::max(f, err(in[k], got[k]));
    holds(stem, {f, metric}, std::nullopt);
}

TEST(HeaderErrors_GL, point_irradiance) {
    SREFL_REQUIRE_CONTEXT();
    // Floor points out to 10 from a source 0.01 to 5 above the floor.
    const auto in = random_inputs(20000, 21, [](std::mt19937& rng, GlslInput& g) {
        g[0] = g4(dvec3(uni(rng, -10, 10), 0.0, uni(rng, -10, 10)));
        g[1] = g4(dvec3(uni(rng, -2, 2), std::pow(10.0, uni(rng, -2, std::log10(5.0))), uni(rng, -2, 2)));
        return true;
    });
    worst_holds("point_irradiance", "rel", "srefl_point_irradiance(in0.xyz, in1.xyz, 1.0)", in,
                [&](const GlslInput& g, vec4 got) {
                    const double want = ref::point_irradiance(d3(g[0]), d3(g[1]), 1.0);
                    return std::abs(got.x - want) / want;
                });
}

TEST(HeaderErrors_GL, point_irradiance_at) {
    SREFL_REQUIRE_CONTEXT();
    // Receivers with any normal, the source 0.01 to 10 away, in front (N.(Lv - F) > 0.01 |Lv - F|).
    const auto in = random_inputs(20000, 22, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 F(uni(rng, -3, 3), uni(rng, 0, 3), uni(rng, -3, 3)), N = fl(uvec(rng));
        const dvec3 Lv = F + std::pow(10.0, uni(rng, -2, 1)) * uvec(rng);
        if (glm::dot(N, Lv - F) < 0.01 * glm::length(Lv - F)) return false;
        g[0] = g4(F), g[1] = g4(N), g[2] = g4(Lv);
        return true;
    });
    worst_holds("point_irradiance_at", "rel", "srefl_point_irradiance_at(in0.xyz, in1.xyz, in2.xyz, 1.0)", in,
                [&](const GlslInput& g, vec4 got) {
                    const double want = ref::point_irradiance_at(d3(g[0]), d3(g[1]), d3(g[2]), 1.0);
                    return std::abs(got.x - want) / want;
                });
}

// A mirror's plane through P (|P| <= 2), the light and the receiver within 4 of it.
TEST(HeaderErrors_GL, mirror_virtual_light) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(20000, 23, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 P(uni(rng, -2, 2), uni(rng, 0, 3), uni(rng, -2, 2));
        g[0] = g4(P + 4.0 * dvec3(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1))), g[1] = g4(P), g[2] = g4(uvec(rng));
        return true;
    });
    worst_holds("mirror_virtual_light", "of-scene", "srefl_mirror_virtual_light(in0.xyz, in1.xyz, in2.xyz)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec3 L = d3(g[0]), P = d3(g[1]);
                    const dvec3 want = ref::mirror_virtual_light(L, P, d3(g[2]));
                    return glm::length(d3(got) - want) / (2.0 * glm::length(L - P));
                });
}

TEST(HeaderErrors_GL, mirror_reflection_point) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(20000, 24, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 P(uni(rng, -2, 2), uni(rng, 0, 3), uni(rng, -2, 2)), n = uvec(rng);
        const dvec3 L = P + 4.0 * dvec3(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1));
        const dvec3 F = P + 4.0 * dvec3(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1));
        const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
        // A reflected path: both on one side, neither within 1e-3 of the plane.
        if (a * b <= 0.0 || std::abs(a) < 1e-3 || std::abs(b) < 1e-3) return false;
        g[0] = g4(F), g[1] = g4(L), g[2] = g4(P), g[3] = g4(n);
        return true;
    });
    worst_holds("mirror_reflection_point", "of-scene", "srefl_mirror_reflection_point(in0.xyz, in1.xyz, in2.xyz, in3.xyz)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec3 F = d3(g[0]), L = d3(g[1]), P = d3(g[2]);
                    const ref::ReflectionPoint s = ref::mirror_reflection_point(F, L, P, d3(g[3]));
                    if (!s.found || got.w != 1.0f) return 1.0;
                    return glm::length(d3(got) - s.S) / (glm::length(L - P) + glm::length(F - P));
                });
}

// Spheres of radius 0.5 at the origin: the light from 1.01 r to 20 r away, the receiver to 100 r.
std::vector<GlslInput> sphere_inputs(unsigned seed) {
    return random_inputs(20000, seed, [](std::mt19937& rng, GlslInput& g) {
        const double r = 0.5;
        const dvec3 C(uni(rng, -1, 1), uni(rng, 1, 3), uni(rng, -1, 1));
        const dvec3 L = C + r * std::pow(10.0, uni(rng, std::log10(1.01), std::log10(20.0))) * uvec(rng);
        const dvec3 F = C + r * std::pow(10.0, uni(rng, std::log10(1.01), 2.0)) * uvec(rng);
        g[0] = g4(F), g[1] = g4(L), g[2] = g4(C, r);
        return true;
    });
}

TEST(HeaderErrors_GL, sphere_reflection_point) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = sphere_inputs(25);
    worst_holds("sphere_reflection_point", "of-scene", "srefl_sphere_reflection_point(in0.xyz, in1.xyz, in2.xyz, in2.w)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec3 F = d3(g[0]), L = d3(g[1]), C = d3(g[2]);
                    const ref::SphereReflection s = ref::sphere_reflection_point(F, L, C, g[2].w);
                    if (!s.found || got.w != 1.0f) return 0.0;  // at the shadow's edge: the irradiance is ~0 there
                    return glm::length(d3(got) - s.S) / (glm::length(L - C) + glm::length(F - C));
                });
}

TEST(HeaderErrors_GL, alhazen_reflection_normal) {
    SREFL_REQUIRE_CONTEXT();
    // r = 1, a from 1.001 to 100, b from 1.001 to 1000, phi over the arc seen from both ends.
    const auto in = random_inputs(20000, 26, [](std::mt19937& rng, GlslInput& g) {
        const double a = std::pow(10.0, uni(rng, std::log10(1.001), 2.0)), b = std::pow(10.0, uni(rng, std::log10(1.001), 3.0));
        const double phi = uni(rng, 0.0, 0.999 * (std::acos(1.0 / a) + std::acos(1.0 / b)));
        g[0] = vec4(float(a), float(b * std::cos(phi)), float(b * std::sin(phi)), 1.0f);
        return true;
    });
    worst_holds("alhazen_reflection_normal", "rad", "srefl_alhazen_reflection_normal(in0.x, in0.yz, in0.w)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec2 m = ref::alhazen_reflection_normal(g[0].x, dvec2(g[0].y, g[0].z), 1.0);
                    if (m == dvec2(0.0) || (got.x == 0.0f && got.y == 0.0f)) return 0.0;
                    return glm::length(dvec2(got.x, got.y) - m);
                });
}

TEST(HeaderErrors_GL, cylinder_reflection_point) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(20000, 27, [](std::mt19937& rng, GlslInput& g) {
        const double r = 0.5, h = 2.0;
        const dvec3 C(uni(rng, -1, 1), uni(rng, 1, 3), uni(rng, -1, 1)), axis = uvec(rng);
        auto around = [&](double lo, double hi) {
            dvec3 v = uvec(rng);
            v -= glm::dot(v, axis) * axis;
            return C + r * std::pow(10.0, uni(rng, std::log10(lo), std::log10(hi))) * glm::normalize(v) + uni(rng, -2, 2) * axis;
        };
        g[0] = g4(around(1.01, 100.0), r), g[1] = g4(around(1.01, 20.0), h), g[2] = g4(C), g[3] = g4(axis);
        return true;
    });
    worst_holds("cylinder_reflection_point", "of-scene", "srefl_cylinder_reflection_point(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in0.w, in1.w)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec3 F = d3(g[0]), L = d3(g[1]), C = d3(g[2]);
                    const ref::CylinderReflection s = ref::cylinder_reflection_point(F, L, C, d3(g[3]), g[0].w, g[1].w);
                    if (!s.found || got.w != 1.0f) return 0.0;  // at the shadow's edge or a rim
                    return glm::length(d3(got) - s.S) / (glm::length(L - C) + glm::length(F - C));
                });
}

TEST(HeaderErrors_GL, sphere_tangency) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = sphere_inputs(28);
    worst_holds("sphere_tangency", "of-scene", "srefl_sphere_tangency(in1.xyz, in2.xyz, in2.w)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec3 L = d3(g[1]), C = d3(g[2]);
                    const ref::TangencyCircle t = ref::sphere_tangency(L, C, g[2].w);
                    const double e = std::max(glm::length(d3(got) - t.center), std::abs(got.w - t.radius));
                    return e / glm::length(L - C);
                });
}

TEST(HeaderErrors_GL, sphere_virtual_light_paper) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = sphere_inputs(29);
    worst_holds("sphere_virtual_light_paper", "of-scene", "srefl_sphere_virtual_light_paper(in1.xyz, in2.xyz, in2.w)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec3 L = d3(g[1]), C = d3(g[2]);
                    return glm::length(d3(got) - ref::sphere_virtual_light_paper(L, C, g[2].w)) / glm::length(L - C);
                });
}

TEST(HeaderErrors_GL, circle_patch_paper) {
    SREFL_REQUIRE_CONTEXT();
    // A horizontal disc at d = 2, the light from 0.05 d to 0.95 d under its plane.
    const auto in = random_inputs(20000, 30, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 P(uni(rng, -1, 1), 2.0, uni(rng, -1, 1));
        g[0] = g4(dvec3(uni(rng, -1, 1), 2.0 * (1.0 - uni(rng, 0.05, 0.95)), uni(rng, -1, 1))), g[1] = g4(P, uni(rng, 0.1, 1.0));
        return true;
    });
    worst_holds("circle_patch_paper", "rel", "srefl_circle_patch_paper(in0.xyz, in1.xyz, in1.w)", in,
                [&](const GlslInput& g, vec4 got) {
                    const dvec3 w = ref::circle_patch_paper(d3(g[0]), d3(g[1]), g[1].w);
                    return glm::length(d3(got) - w) / w.z;
                });
}

// =================================================================================================
// Yes/no answers: coverage of floor points, segments against blockers.

struct YesNo {
    std::vector<GlslInput> in;
    std::function<bool(const GlslInput&, dvec3, dvec3)> twin;  // at the inputs moved by (d1, d2)
    std::function<double(const GlslInput&)> scale;
};
// Inputs at the boundary: between neighbours (same .w components) whose answers differ, the
// crossing by bisection of the straight path between them, then inputs 1e-7, 1e-6 and 1e-5 of
// the path off it on either side (random inputs almost never fall within float32's reach of it).
void add_boundary(YesNo& y, int pairs) {
    const std::vector<GlslInput> base = y.in;
    auto lerp = [](const GlslInput& a, const GlslInput& b, double t) {
        GlslInput g;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) g[i][j] = float(a[i][j] + t * (double(b[i][j]) - a[i][j]));
        return g;
    };
    int found = 0;
    for (size_t k = 0; k + 1 < base.size() && found < pairs; ++k) {
        const GlslInput &a = base[k], &b = base[k + 1];
        bool same = true;
        for (int i = 0; i < 4; ++i) same &= a[i].w == b[i].w;
        const bool ya = y.twin(a, dvec3(0.0), dvec3(0.0));
        if (!same || ya == y.twin(b, dvec3(0.0), dvec3(0.0))) continue;
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (y.twin(lerp(a, b, mid), dvec3(0.0), dvec3(0.0)) == ya ? lo : hi) = mid;
        }
        ++found;
        for (double d : {0.0, 1e-7, 1e-6, 1e-5}) {
            y.in.push_back(lerp(a, b, lo - d));
            y.in.push_back(lerp(a, b, hi + d));
        }
    }
    EXPECT_GT(found, pairs / 10) << "few boundary crossings";
}

double band_of(const YesNo& y, const std::vector<vec4>& got, int* wrong = nullptr) {
    double f = 0.0;
    int w = 0;
    for (size_t k = 0; k < y.in.size(); ++k) {
        const bool gpu = got[k].x > 0.5f;
        if (gpu == y.twin(y.in[k], dvec3(0.0), dvec3(0.0))) continue;
        ++w;
        f = std::max(f, band([&](dvec3 d1, dvec3 d2) { return y.twin(y.in[k], d1, d2); }, gpu, y.scale(y.in[k])));
    }
    if (wrong) *wrong = w;
    return f;
}

// Floor points on maps over the scenes' patches (and over a tenth beyond), the light 1e-3 to 1 of
// |L - P| off the mirror's plane.
TEST(HeaderErrors_GL, disc_coverage) {
    SREFL_REQUIRE_CONTEXT();
    YesNo y;
    std::vector<DiscAt> scenes = disc_scenes({0.0});
    for (double off : {1e-3, 1e-2}) scenes.push_back({fl(dvec3(0.3, 2.0 - off, 0.1)), fl(dvec3(0.0, 2.0, 0.0)), -kUp, 0.0, 0.5, 0, "near"});
    for (const DiscAt& d : scenes) {
        const Window w = lit_window([&](dvec3 F) { return ref::disc_coverage(F, d.L, d.P, d.n, d.r); }, 40.0);
        for (const dvec3& F : grid(w, 96)) y.in.push_back({g4(F), g4(d.L), g4(d.P, d.r), g4(d.n)});
    }
    y.twin = [](const GlslInput& g, dvec3 d1, dvec3) { return ref::disc_coverage(d3(g[0]) + d1, d3(g[1]), d3(g[2]), d3(g[3]), g[2].w) > 0.5; };
    y.scale = [](const GlslInput& g) { return glm::length(d3(g[1]) - d3(g[2])) + glm::length(d3(g[0]) - d3(g[2])); };
    add_boundary(y, 3000);
    const double f = band_of(y, run("srefl_disc_coverage(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in2.w)", "disc_coverage", y.in));
    holds("disc_coverage", {f, "band"}, std::nullopt);
}

TEST(HeaderErrors_GL, circle_coverage_paper) {
    SREFL_REQUIRE_CONTEXT();
    YesNo y;
    for (const DiscAt& d : paper_scenes()) {
        const Window w = lit_window([&](dvec3 F) { return ref::circle_coverage_paper(F, d.L, d.P, d.r); }, 24.0);
        for (const dvec3& F : grid(w, 96)) y.in.push_back({g4(F), g4(d.L), g4(d.P, d.r), vec4(0.0f)});
    }
    y.twin = [](const GlslInput& g, dvec3 d1, dvec3) { return ref::circle_coverage_paper(d3(g[0]) + d1, d3(g[1]), d3(g[2]), g[2].w) > 0.5; };
    y.scale = [](const GlslInput& g) { return glm::length(d3(g[1]) - d3(g[2])) + glm::length(d3(g[0]) - d3(g[2])); };
    add_boundary(y, 3000);
    const double f = band_of(y, run("srefl_circle_coverage_paper(in0.xyz, in1.xyz, in2.xyz, in2.w)", "circle_coverage_paper", y.in));
    holds("circle_coverage_paper", {f, "band"}, std::nullopt);
}

TEST(HeaderErrors_GL, polygon_coverage) {
    SREFL_REQUIRE_CONTEXT();
    YesNo y;
    const std::vector<PolyAt> scenes = polygon_scenes({0.0});
    for (const PolyAt& a : scenes) {
        const Window w = lit_window([&](dvec3 F) { return ref::polygon_coverage(F, a.p.L, a.p.P, a.p.n, a.p.W, a.p.count); });
        for (const dvec3& F : grid(w, 96)) y.in.push_back({g4(F), g4(a.p.L, a.index), g4(a.p.P, a.p.count), g4(a.p.n)});
    }
    y.twin = [&](const GlslInput& g, dvec3 d1, dvec3) {
        const Polygon& p = scenes[int(g[1].w)].p;
        return ref::polygon_coverage(d3(g[0]) + d1, d3(g[1]), p.P, p.n, p.W, p.count) > 0.5;
    };
    y.scale = [](const GlslInput& g) { return glm::length(d3(g[1]) - d3(g[2])) + glm::length(d3(g[0]) - d3(g[2])); };
    add_boundary(y, 3000);
    const double f = band_of(y, run("srefl_polygon_coverage(in0.xyz, in1.xyz, in2.xyz, in3.xyz, hdr_polygon(int(in1.w)), "
                                    "int(in2.w))",
                                    "polygon_coverage", y.in, [&] {
                                        std::vector<Polygon> ps;
                                        for (const PolyAt& a : scenes) ps.push_back(a.p);
                                        std::string s = polygon_glsl(ps);
                                        return s;
                                    }()));
    holds("polygon_coverage", {f, "band"}, std::nullopt);
}

// Segments with both ends within 2 of the blocker (a sphere, a disc, a polygon, a cylinder of size
// ~1), the band in units of the segment's length.
template <class Make, class Twin>
void segments_hold(const std::string& stem, const std::string& call, Make make, Twin twin, const std::string& more = "") {
    YesNo y;
    y.in = random_inputs(40000, 31, make);
    y.twin = twin;
    y.scale = [](const GlslInput& g) { return glm::length(d3(g[0]) - d3(g[1])); };
    add_boundary(y, 3000);
    int wrong = 0;
    const double f = band_of(y, run(call, stem, y.in, more), &wrong);
    int yes = 0;
    for (const GlslInput& g : y.in) yes += twin(g, dvec3(0.0), dvec3(0.0));
    std::printf("%s: %d of %zu segments blocked, %d answers wrong\n", stem.c_str(), yes, y.in.size(), wrong);
    EXPECT_GT(yes, int(y.in.size()) / 10);
    holds(stem, {f, "band"}, std::nullopt);
}

dvec3 near_blocker(std::mt19937& rng) { return dvec3(uni(rng, -2, 2), 2.0 + uni(rng, -2, 2), uni(rng, -2, 2)); }

TEST(HeaderErrors_GL, segment_meets_sphere) {
    SREFL_REQUIRE_CONTEXT();
    segments_hold(
        "segment_meets_sphere", "float(srefl_segment_meets_sphere(in0.xyz, in1.xyz, in2.xyz, in2.w))",
        [](std::mt19937& rng, GlslInput& g) {
            g[0] = g4(near_blocker(rng)), g[1] = g4(near_blocker(rng)), g[2] = g4(dvec3(0.1, 2.0, 0.0), 0.6);
            return true;
        },
        [](const GlslInput& g, dvec3 d1, dvec3 d2) { return ref::segment_meets_sphere(d3(g[0]) + d1, d3(g[1]) + d2, d3(g[2]), g[2].w); });
}

TEST(HeaderErrors_GL, segment_meets_disc) {
    SREFL_REQUIRE_CONTEXT();
    const dvec3 n = fl(glm::normalize(dvec3(0.3, 1.0, -0.2)));
    segments_hold(
        "segment_meets_disc", "float(srefl_segment_meets_disc(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in2.w))",
        [n](std::mt19937& rng, GlslInput& g) {
            g[0] = g4(near_blocker(rng)), g[1] = g4(near_blocker(rng)), g[2] = g4(dvec3(0.1, 2.0, 0.0), 0.8), g[3] = g4(n);
            return true;
        },
        [](const GlslInput& g, dvec3 d1, dvec3 d2) {
            return ref::segment_meets_disc(d3(g[0]) + d1, d3(g[1]) + d2, d3(g[2]), d3(g[3]), g[2].w);
        });
}

TEST(HeaderErrors_GL, segment_meets_polygon) {
    SREFL_REQUIRE_CONTEXT();
    const std::vector<Polygon> ps = polygons();
    const Polygon p = ps[2];  // the tilted hexagon, scaled up about its center
    Polygon big = p;
    for (int i = 0; i < p.count; ++i) big.V[i] = fl(p.P + 2.0 * (p.V[i] - p.P));
    big.W = ref::polygon_vertices(big.V);
    segments_hold(
        "segment_meets_polygon", "float(srefl_segment_meets_polygon(in0.xyz, in1.xyz, in2.xyz, in3.xyz, hdr_polygon(0), int(in2.w)))",
        [big](std::mt19937& rng, GlslInput& g) {
            g[0] = g4(near_blocker(rng)), g[1] = g4(near_blocker(rng)), g[2] = g4(big.P, big.count), g[3] = g4(big.n);
            return true;
        },
        [big](const GlslInput& g, dvec3 d1, dvec3 d2) {
            return ref::segment_meets_polygon(d3(g[0]) + d1, d3(g[1]) + d2, big.P, big.n, big.W, big.count);
        },
        polygon_glsl({big}));
}

TEST(HeaderErrors_GL, segment_meets_cylinder) {
    SREFL_REQUIRE_CONTEXT();
    const dvec3 axis = fl(glm::normalize(dvec3(1.0, 1.0, 0.5)));
    segments_hold(
        "segment_meets_cylinder", "float(srefl_segment_meets_cylinder(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in2.w, in3.w))",
        [axis](std::mt19937& rng, GlslInput& g) {
            g[0] = g4(near_blocker(rng)), g[1] = g4(near_blocker(rng)), g[2] = g4(dvec3(0.1, 2.0, 0.0), 0.5), g[3] = g4(axis, 2.0);
            return true;
        },
        [](const GlslInput& g, dvec3 d1, dvec3 d2) {
            return ref::segment_meets_cylinder(d3(g[0]) + d1, d3(g[1]) + d2, d3(g[2]), d3(g[3]), g[2].w, g[3].w);
        });
}

TEST(HeaderErrors_GL, segment_meets_cone) {
    SREFL_REQUIRE_CONTEXT();
    const dvec3 axis = fl(glm::normalize(dvec3(1.0, 1.0, 0.5)));
    // r1 in in0.w (the segment's first end has no other use for it).
    segments_hold(
        "segment_meets_cone", "float(srefl_segment_meets_cone(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in2.w, in0.w, in3.w))",
        [axis](std::mt19937& rng, GlslInput& g) {
            g[0] = g4(near_blocker(rng), 0.7), g[1] = g4(near_blocker(rng)), g[2] = g4(dvec3(0.1, 2.0, 0.0), 0.2), g[3] = g4(axis, 2.0);
            return true;
        },
        [](const GlslInput& g, dvec3 d1, dvec3 d2) {
            return ref::segment_meets_cone(d3(g[0]) + d1, d3(g[1]) + d2, d3(g[2]), d3(g[3]), g[2].w, g[0].w, g[3].w);
        });
}

// =================================================================================================
// Building blocks of the closed forms: dense grids of their inputs.

// Two crossing circles: r1/r2 from 1e-3 to 1e3, d over the whole crossing range.
std::vector<GlslInput> overlaps(unsigned seed, bool crossing_only) {
    return random_inputs(50000, seed, [=](std::mt19937& rng, GlslInput& g) {
        const double r2 = 1.0, r1 = std::pow(10.0, uni(rng, -3, 3));
        const double lo = crossing_only ? std::abs(r1 - r2) : 0.0, hi = r1 + r2 * (crossing_only ? 1.0 : 1.2);
        const double d = uni(rng, lo, hi);
        if (crossing_only && (d <= lo || d >= hi)) return false;
        g[0] = vec4(float(d), float(r1), float(r2), 0.0f);
        return d > 0.0;
    });
}

TEST(HeaderErrors_GL, disc_overlap_fraction) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = overlaps(32, false);
    worst_holds("disc_overlap_fraction", "abs", "srefl_disc_overlap_fraction(in0.x, in0.y, in0.z)", in,
                [&](const GlslInput& g, vec4 got) { return std::abs(got.x - ref::disc_overlap_fraction(g[0].x, g[0].y, g[0].z)); });
}

TEST(HeaderErrors_GL, disc_overlap_chord_offset) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = overlaps(33, true);
    worst_holds("disc_overlap_chord_offset", "rel", "srefl_disc_overlap_chord_offset(in0.x, in0.y, in0.z)", in,
                [&](const GlslInput& g, vec4 got) {
                    const double d = g[0].x, ri = g[0].y, rj = g[0].z;
                    return std::abs(got.x - ref::disc_overlap_chord_offset(d, ri, rj)) / std::min(ri, rj);
                });
}

TEST(HeaderErrors_GL, circular_segment) {
    SREFL_REQUIRE_CONTEXT();
    // theta over [0, pi]: s = sin(theta), c = cos(theta), 2e4 points, dense near 0 and pi.
    std::vector<GlslInput> in;
    for (int k = 0; k < 20000; ++k) {
        const double u = (k + 0.5) / 20000, theta = M_PI * (u < 0.5 ? std::pow(2 * u, 3) / 2 : 1 - std::pow(2 - 2 * u, 3) / 2);
        in.push_back({vec4(float(std::sin(theta)), float(std::cos(theta)), 0.0f, 0.0f)});
    }
    worst_holds("circular_segment", "abs", "srefl_circular_segment(in0.x, in0.y)", in,
                [&](const GlslInput& g, vec4 got) { return std::abs(got.x - ref::circular_segment(g[0].x, g[0].y)); });
}

TEST(HeaderErrors_GL, halfplane_disc_fraction) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<GlslInput> in;
    for (double h : {1e-3, 1.0, 1e3})
        for (int k = 0; k <= 10000; ++k) in.push_back({vec4(float(h * (-1.1 + 2.2 * k / 10000)), float(h), 0.0f, 0.0f)});
    worst_holds("halfplane_disc_fraction", "abs", "srefl_halfplane_disc_fraction(in0.x, in0.y)", in,
                [&](const GlslInput& g, vec4 got) { return std::abs(got.x - ref::halfplane_disc_fraction(g[0].x, g[0].y)); });
}

// Lenses with h/rc from 1e-4 to 3, t over [-h, h], the weight's slope and curvature as the
// closed form's (|slope| h <= 0.5, 0 <= curv h^2 <= 0.5).
TEST(HeaderErrors_GL, disc_rim_fraction) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(30000, 34, [](std::mt19937& rng, GlslInput& g) {
        const double h = 1.0, rc = h / std::pow(10.0, uni(rng, -4, std::log10(3.0)));
        g[0] = vec4(float(uni(rng, -h, h)), float(h), float(rc), float(uni(rng, -0.5, 0.5) / h));
        g[1] = vec4(float(uni(rng, 0.0, 0.5) / (h * h)), 0.0f, 0.0f, 0.0f);
        return true;
    });
    worst_holds("disc_rim_fraction", "abs", "srefl_disc_rim_fraction(in0.x, in0.y, in0.z, in0.w, in1.x)", in,
                [&](const GlslInput& g, vec4 got) { return std::abs(got.x - ref::disc_rim_fraction(g[0].x, g[0].y, g[0].z, g[0].w, g[1].x)); });
}

// As DiscRim_GL: rims of radius 0.3 to 1 seen from receivers 2 below, the chart's axis within
// 27 degrees of the vertical, the rim point in front (k >= 0.3 |Y|). rel: |error| of xi and nu
// (unit scale: the chart is at unit distance), of kappa over kappa and of k over k.
TEST(HeaderErrors_GL, disc_rim_gnomonic) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(5000, 35, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 n = glm::normalize(dvec3(uni(rng, -0.5, 0.5), -1.0, uni(rng, -0.5, 0.5)));
        const dvec3 a1 = glm::normalize(glm::cross(n, dvec3(1, 0, 0))), a2 = glm::cross(n, a1);
        const double phi = uni(rng, -M_PI, M_PI), r = uni(rng, 0.3, 1.0);
        const dvec3 uu = std::cos(phi) * a1 + std::sin(phi) * a2;
        const dvec3 F(uni(rng, -2, 2), -2.0, uni(rng, -2, 2));
        const dvec3 w = glm::normalize(dvec3(uni(rng, -0.5, 0.5), 1.0, uni(rng, -0.5, 0.5)));
        const dvec3 Y = -r * uu - F;
        if (glm::dot(w, Y) < 0.3 * glm::length(Y)) return false;
        g = {g4(F, r), g4(w), g4(n), g4(uu)};
        return true;
    });
    std::vector<std::vector<vec4>> got(3);
    for (int j = 0; j < 3; ++j)
        got[j] = run("srefl_disc_rim_gnomonic(in0.xyz, in1.xyz, vec3(0.0), in2.xyz, in0.w, in3.xyz)[" + std::to_string(j) + "]",
                     "disc_rim_gnomonic", in);
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k) {
        const ref::DiscRimGnomonic d = ref::disc_rim_gnomonic(d3(in[k][0]), d3(in[k][1]), dvec3(0.0), d3(in[k][2]), in[k][0].w, d3(in[k][3]));
        f = std::max({f, glm::length(d3(got[0][k]) - d.xi), glm::length(d3(got[1][k]) - d.nu), std::abs(got[2][k].x - d.kappa) / d.kappa,
                      std::abs(got[2][k].y - d.k) / d.k});
    }
    holds("disc_rim_gnomonic", {f, "rel"}, std::nullopt);
}

// Apexes 0.1 to 3 under planes tilted up to 60 degrees, balls 0.1 to 3 above, rho up to 0.9 of the
// ball's clearance (|(S - P).n| - rho >= 0.1 |(S - P).n|). rel: the center's error over |F - P| +
// |S - P|, the axes' over A.
TEST(HeaderErrors_GL, cone_trace_ellipse) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(20000, 36, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 P(uni(rng, -1, 1), 2.0, uni(rng, -1, 1));
        const dvec3 n = glm::normalize(dvec3(uni(rng, -1.7, 1.7), 1.0, uni(rng, -1.7, 1.7)));
        const dvec3 F = P - uni(rng, 0.1, 3.0) * n + uni(rng, -2, 2) * glm::normalize(glm::cross(n, dvec3(0, 0, 1)));
        const double hs = uni(rng, 0.1, 3.0);
        const dvec3 S = P + hs * n + uni(rng, -2, 2) * glm::normalize(glm::cross(n, dvec3(1, 0, 0)));
        const double rho = uni(rng, 0.001, 0.9) * hs;
        g = {g4(F, rho), g4(S), g4(P), g4(n)};
        return true;
    });
    std::vector<std::vector<vec4>> got(3);
    for (int j = 0; j < 3; ++j)
        got[j] = run("srefl_cone_trace_ellipse(in0.xyz, in1.xyz, in0.w, in2.xyz, in3.xyz)[" + std::to_string(j) + "]", "cone_trace_ellipse", in);
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k) {
        const dvec3 F = d3(in[k][0]), S = d3(in[k][1]), P = d3(in[k][2]);
        const ref::ConeTraceEllipse e = ref::cone_trace_ellipse(F, S, in[k][0].w, P, d3(in[k][3]));
        const double A = glm::length(e.major);
        f = std::max({f, glm::length(d3(got[0][k]) - e.center) / (glm::length(F - P) + glm::length(S - P)),
                      glm::length(d3(got[1][k]) - e.major) / A, glm::length(d3(got[2][k]) - e.minor) / A});
    }
    holds("cone_trace_ellipse", {f, "rel"}, std::nullopt);
}

// Pixel footprints 1e-4 to 1 wide on the floor, mirror planes within 60 degrees of horizontal,
// the light and the receiver 0.01 to 3 off the plane. rel: over the footprint's own width there.
TEST(HeaderErrors_GL, mirror_footprint_width) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(20000, 37, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 n = glm::normalize(dvec3(uni(rng, -1.7, 1.7), 1.0, uni(rng, -1.7, 1.7)));
        const double a = uni(rng, 0.01, 3.0), b = uni(rng, 0.01, 3.0), px = std::pow(10.0, uni(rng, -4, 0));
        const dvec3 v = (a + b) * n + uvec(rng) * uni(rng, 0.0, 2.0);
        dvec3 u = uvec(rng);
        u = glm::normalize(u - glm::dot(u, n) * n);
        g = {g4(dvec3(px, 0, 0), a), g4(dvec3(0, 0, px * uni(rng, 0.3, 3.0)), b), g4(v), g4(n)};
        g[3].w = 0.0f;
        g[2].w = 0.0f;
        (void)u;
        return true;
    });
    // u: the plane's first in-plane axis (a unit vector normal to n), built on the GPU from n alike.
    const auto got = run("srefl_mirror_footprint_width(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in0.w, in1.w, "
                         "normalize(cross(in3.xyz, vec3(0.0, 0.0, 1.0))))",
                         "mirror_footprint_width", in);
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k) {
        const dvec3 n = d3(in[k][3]);
        const dvec3 u = fl(glm::normalize(glm::cross(n, dvec3(0, 0, 1))));
        const double want = ref::mirror_footprint_width(d3(in[k][0]), d3(in[k][1]), d3(in[k][2]), n, in[k][0].w, in[k][1].w, u);
        f = std::max(f, std::abs(got[k].x - want) / want);
    }
    holds("mirror_footprint_width", {f, "rel"}, std::nullopt);
}

// Random polygons: 3 to 8 vertices, 0.5 to 1e3 disc radii across, the disc near a corner (as
// DiscPolygonOverlap_GL). abs: the fraction f and each component of the moment m.
TEST(HeaderErrors_GL, disc_polygon_overlap) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(38);
    std::vector<GlslInput> in;
    std::vector<dvec3> want;
    while (in.size() < 30000) {
        const int count = 3 + int(in.size() % 6);
        const double radius = std::pow(10.0, uni(rng, std::log10(0.5), 3.0));
        const double turn = uni(rng, 0, 2 * M_PI), squeeze = uni(rng, 0.2, 1.0), phi = uni(rng, 0, M_PI);
        std::array<dvec2, 8> P{};
        for (int i = 0; i < count; ++i) {
            const double t = turn + 2 * M_PI * i / count * (in.size() % 2 ? -1.0 : 1.0);
            P[i] = radius * dvec2(std::cos(t), std::sin(t));
            const dvec2 e(std::cos(phi), std::sin(phi));
            P[i] -= (1.0 - squeeze) * glm::dot(P[i], e) * e;
        }
        const dvec2 shift = -P[0] + 3.0 * dvec2(uni(rng, -0.5, 0.5), uni(rng, -0.5, 0.5));
        std::array<dvec2, 16> W{};
        GlslInput g{};
        for (int i = 0; i < 8; ++i) {
            const glm::vec2 f(P[std::min(i, count - 1)] + shift);
            W[i] = dvec2(f);
            g[i / 2][2 * (i % 2)] = f.x, g[i / 2][2 * (i % 2) + 1] = f.y;
        }
        want.push_back(ref::disc_polygon_overlap(W, 8));
        in.push_back(g);
    }
    const auto got = run("srefl_disc_polygon_overlap(vec2[16](in0.xy, in0.zw, in1.xy, in1.zw, in2.xy, in2.zw, in3.xy, in3.zw, "
                         "vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0)), 8)",
                         "disc_polygon_overlap", in);
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k)
        f = std::max({f, std::abs(got[k].x - want[k].x), std::abs(got[k].y - want[k].y), std::abs(got[k].z - want[k].z)});
    holds("disc_polygon_overlap", {f, "abs"}, std::nullopt);
}

// Convex polygons of 3 to 16 vertices in planes of any tilt, either winding, 1e-3 to 1e3 across.
TEST(HeaderErrors_GL, polygon_orientation) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(39);
    std::vector<Polygon> ps;
    std::vector<double> want;
    for (int k = 0; k < 200; ++k) {
        Polygon p;
        const int count = 3 + k % 14;
        const dvec3 n = uvec(rng), e1 = glm::normalize(glm::cross(n, uvec(rng))), e2 = glm::cross(n, e1);
        const double size = std::pow(10.0, uni(rng, -3, 3)), squeeze = uni(rng, 0.05, 1.0);
        const dvec3 c(uni(rng, -2, 2), uni(rng, 0, 3), uni(rng, -2, 2));
        for (int i = 0; i < count; ++i) {
            const double t = 2 * M_PI * (i + 0.3 * uni(rng, 0, 1)) / count * (k % 2 ? -1.0 : 1.0);
            p.V.push_back(fl(c + size * (std::cos(t) * e1 + squeeze * std::sin(t) * e2)));
        }
        p.count = count, p.P = fl(c), p.n = fl(n), p.W = ref::polygon_vertices(p.V);
        want.push_back(ref::polygon_orientation(p.P, p.n, p.W, p.count));
        ps.push_back(p);
    }
    std::vector<GlslInput> in;
    for (size_t k = 0; k < ps.size(); ++k) in.push_back({g4(ps[k].P, double(k)), g4(ps[k].n, double(ps[k].count)), vec4(0.0f), vec4(0.0f)});
    const auto got = run("srefl_polygon_orientation(in0.xyz, in1.xyz, hdr_polygon(int(in0.w)), int(in1.w))", "polygon_orientation", in,
                         polygon_glsl(ps));
    int wrong = 0;
    for (size_t k = 0; k < in.size(); ++k) wrong += double(got[k].x) != want[k];
    holds("polygon_orientation", {double(wrong) / in.size(), "wrong"}, std::nullopt);
}

// uv over [1e-3, 1 - 1e-3]^2 and offsets e = offset(uv). rel: |error of uv|, |error of e|/|e|,
// |error of 1/w| / (1/w).
TEST(HeaderErrors_GL, sphere_table_warp) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<GlslInput> in;
    for (int j = 0; j < 128; ++j)
        for (int i = 0; i < 128; ++i) {
            const dvec2 uv(1e-3 + (1 - 2e-3) * i / 127.0, 1e-3 + (1 - 2e-3) * j / 127.0);
            const dvec2 e = ref::sphere_table_offset(glm::dvec2(glm::vec2(uv)));
            in.push_back({vec4(float(uv.x), float(uv.y), float(e.x), float(e.y))});
        }
    const auto a = run("vec4(srefl_sphere_table_uv(in0.zw), srefl_sphere_table_offset(in0.xy))", "sphere_table_warp", in);
    const auto b = run("srefl_sphere_table_weight_inverse(in0.zw)", "sphere_table_warp", in);
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k) {
        const dvec2 uv(in[k][0].x, in[k][0].y), e(in[k][0].z, in[k][0].w);
        const dvec2 u = ref::sphere_table_uv(e), o = ref::sphere_table_offset(uv);
        const double w = ref::sphere_table_weight_inverse(e);
        f = std::max({f, glm::length(dvec2(a[k].x, a[k].y) - u), glm::length(dvec2(a[k].z, a[k].w) - o) / glm::length(o),
                      std::abs(b[k].x - w) / w});
    }
    holds("sphere_table_warp", {f, "rel"}, std::nullopt);
}

// Each constant is the float nearest to its value.
TEST(HeaderErrors_GL, constants) {
    SREFL_REQUIRE_CONTEXT();
    const std::vector<GlslInput> in(1);
    const auto a = run("vec4(SREFL_PI, SREFL_HALF_PI, SREFL_TWO_PI, SREFL_INV_PI)", "constants", in);
    const auto b = run("SREFL_TWO_THIRDS_INV_PI", "constants", in);
    const double want[5] = {M_PI, M_PI / 2, 2 * M_PI, 1 / M_PI, 2 / (3 * M_PI)};
    const float got[5] = {a[0].x, a[0].y, a[0].z, a[0].w, b[0].x};
    double f = 0.0;
    for (int i = 0; i < 5; ++i) f = std::max(f, std::abs(double(got[i]) - double(float(want[i]))));
    holds("constants", {f, "abs"}, std::nullopt);
}

// Every header states its errors in the one format and names its test here.
// ---- the app's occlusion helpers and the polygon's edge pass --------------------------------

TEST(HeaderErrors_GL, path_legs) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(20000, 61, [](std::mt19937& rng, GlslInput& g) {
        g[0] = g4(near_blocker(rng)), g[1] = g4(near_blocker(rng), 1.0), g[2] = g4(dvec3(uni(rng, -4, 4), 0.0, uni(rng, -4, 4)));
        return true;
    });
    const auto got = run("srefl_test_legs(in0.xyz, in1, in2.xyz)", "path_legs", in,
                         "vec4 srefl_test_legs(vec3 L, vec4 S, vec3 F) { mat2x3 l = srefl_path_legs(L, S, F); "
                         "return vec4(l[0], length(l[1] - F)); }\n");
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k) {
        const ref::PathLegs l = ref::path_legs(d3(in[k][0]), glm::dvec4(d3(in[k][1]), 1.0), d3(in[k][2]));
        const double scene = glm::length(d3(in[k][0]) - d3(in[k][2])) + glm::length(d3(in[k][1]) - d3(in[k][2]));
        f = std::max({f, glm::length(d3(got[k]) - l.Sa) / scene, std::abs(double(got[k].w) - glm::length(l.Sb - d3(in[k][2]))) / scene});
    }
    holds("path_legs", {f, "of-scene"}, std::nullopt);
}

// A blocker's helper: the share of random paths past the blocker where float32 and double answer
// differently (paths from lights and reflection points about the blocker to the floor).
template <class Twin>
double path_blocked_wrong(const char* stem, const std::string& call, unsigned seed, Twin twin) {
    const auto in = random_inputs(20000, seed, [](std::mt19937& rng, GlslInput& g) {
        g[0] = g4(near_blocker(rng)), g[1] = g4(near_blocker(rng), 1.0), g[2] = g4(dvec3(uni(rng, -4, 4), 0.0, uni(rng, -4, 4)));
        return true;
    });
    const auto got = run(call, stem, in);
    int wrong = 0;
    for (size_t k = 0; k < in.size(); ++k)
        wrong += (got[k].x > 0.5f) != twin(d3(in[k][0]), glm::dvec4(d3(in[k][1]), 1.0), d3(in[k][2]));
    return double(wrong) / double(in.size());
}

TEST(HeaderErrors_GL, path_blocked_by_sphere) {
    SREFL_REQUIRE_CONTEXT();
    const double w = path_blocked_wrong("path_blocked_by_sphere",
                                        "float(srefl_path_blocked_by_sphere(in0.xyz, in1, in2.xyz, vec3(0.1, 2.0, 0.0), 0.6))", 62,
                                        [](dvec3 L, glm::dvec4 S, dvec3 F) {
                                            return ref::path_blocked_by_sphere(L, S, F, fl(dvec3(0.1, 2.0, 0.0)), fl(0.6));
                                        });
    holds("path_blocked_by_sphere", {w, "wrong"}, std::nullopt);
}

TEST(HeaderErrors_GL, path_blocked_by_disc) {
    SREFL_REQUIRE_CONTEXT();
    const dvec3 n = fl(glm::normalize(dvec3(0.3, 1.0, -0.2)));
    const double w = path_blocked_wrong(
        "path_blocked_by_disc",
        "float(srefl_path_blocked_by_disc(in0.xyz, in1, in2.xyz, vec3(0.1, 2.0, 0.0), vec3(" + std::to_string(float(n.x)) + ", " +
            std::to_string(float(n.y)) + ", " + std::to_string(float(n.z)) + "), 0.8))",
        63, [](dvec3 L, glm::dvec4 S, dvec3 F) {
            const dvec3 nn = fl(dvec3(vec3(std::stof(std::to_string(float(fl(glm::normalize(dvec3(0.3, 1.0, -0.2))).x))),
                                         std::stof(std::to_string(float(fl(glm::normalize(dvec3(0.3, 1.0, -0.2))).y))),
                                         std::stof(std::to_string(float(fl(glm::normalize(dvec3(0.3, 1.0, -0.2))).z))))));
            return ref::path_blocked_by_disc(L, S, F, fl(dvec3(0.1, 2.0, 0.0)), nn, fl(0.8));
        });
    holds("path_blocked_by_disc", {w, "wrong"}, std::nullopt);
}

TEST(HeaderErrors_GL, path_blocked_by_polygon) {
    SREFL_REQUIRE_CONTEXT();
    // A square of side 1.2 at height 2, its plane horizontal.
    ref::PolygonVertices V{};
    const dvec3 corners[4] = {{-0.5, 2.0, -0.6}, {0.7, 2.0, -0.6}, {0.7, 2.0, 0.6}, {-0.5, 2.0, 0.6}};
    for (int i = 0; i < 4; ++i) V[size_t(i)] = glm::dvec4(corners[i], 0.0);
    const std::string defs =
        "float srefl_test_poly(vec3 L, vec4 S, vec3 F) { vec4 V[16]; for (int i = 0; i < 16; ++i) V[i] = vec4(0.0);\n"
        "    V[0] = vec4(-0.5, 2.0, -0.6, 0.0); V[1] = vec4(0.7, 2.0, -0.6, 0.0); V[2] = vec4(0.7, 2.0, 0.6, 0.0); V[3] = vec4(-0.5, 2.0, 0.6, 0.0);\n"
        "    return float(srefl_path_blocked_by_polygon(L, S, F, vec3(0.1, 2.0, 0.0), vec3(0.0, 1.0, 0.0), V, 4)); }\n";
    const auto in = random_inputs(20000, 64, [](std::mt19937& rng, GlslInput& g) {
        g[0] = g4(near_blocker(rng)), g[1] = g4(near_blocker(rng), 1.0), g[2] = g4(dvec3(uni(rng, -4, 4), 0.0, uni(rng, -4, 4)));
        return true;
    });
    const auto got = run("srefl_test_poly(in0.xyz, in1, in2.xyz)", "path_blocked_by_polygon", in, defs);
    int wrong = 0;
    for (size_t k = 0; k < in.size(); ++k)
        wrong += (got[k].x > 0.5f) != ref::path_blocked_by_polygon(d3(in[k][0]), glm::dvec4(d3(in[k][1]), 1.0), d3(in[k][2]),
                                                                    {0.1, 2.0, 0.0}, {0.0, 1.0, 0.0}, V, 4);
    holds("path_blocked_by_polygon", {double(wrong) / double(in.size()), "wrong"}, std::nullopt);
}

TEST(HeaderErrors_GL, path_blocked_by_cylinder) {
    SREFL_REQUIRE_CONTEXT();
    const double w = path_blocked_wrong(
        "path_blocked_by_cylinder",
        "float(srefl_path_blocked_by_cylinder(in0.xyz, in1, in2.xyz, vec3(0.1, 2.0, 0.0), vec3(1.0, 0.0, 0.0), 0.5, 1.6))", 65,
        [](dvec3 L, glm::dvec4 S, dvec3 F) {
            return ref::path_blocked_by_cylinder(L, S, F, {0.1, 2.0, 0.0}, {1.0, 0.0, 0.0}, 0.5, 1.6);
        });
    holds("path_blocked_by_cylinder", {w, "wrong"}, std::nullopt);
}

TEST(HeaderErrors_GL, polygon_edge_cover) {
    SREFL_REQUIRE_CONTEXT();
    // The cone's trace on a tilted plane, the part every caller starts from: its center, against
    // the twin, receivers on the floor, lights 0.5 to 3 over it, radii 1e-3 to 0.3 of the distance.
    const dvec3 P{0.2, 1.6, -0.1}, n = fl(glm::normalize(dvec3(0.3, 1.0, 0.2)));
    const auto in = random_inputs(20000, 66, [](std::mt19937& rng, GlslInput& g) {
        const dvec3 F(uni(rng, -3, 3), 0.0, uni(rng, -3, 3)), Lv(uni(rng, -2, 2), uni(rng, 2.0, 5.0), uni(rng, -2, 2));
        g[0] = g4(F, std::pow(10.0, uni(rng, -3, std::log10(0.3))) * glm::length(Lv - F)), g[1] = g4(Lv);
        return true;
    });
    const std::string call = "srefl_polygon_cone_trace(in0.xyz, in1.xyz, in0.w, vec3(0.2, 1.6, -0.1), vec3(" +
                             std::to_string(float(n.x)) + ", " + std::to_string(float(n.y)) + ", " + std::to_string(float(n.z)) + "))[0]";
    const auto got = run(call, "polygon_edge_cover", in);
    const dvec3 nn(std::stod(std::to_string(float(n.x))), std::stod(std::to_string(float(n.y))), std::stod(std::to_string(float(n.z))));
    double f = 0.0;
    for (size_t k = 0; k < in.size(); ++k) {
        const dvec3 F = d3(in[k][0]), Lv = d3(in[k][1]);
        const ref::ConeTraceEllipse e = ref::polygon_cone_trace(F, Lv, double(in[k][0].w), fl(P), nn);
        const double scene = glm::length(F - fl(P)) + glm::length(Lv - fl(P));
        f = std::max(f, glm::length(d3(got[k]) - e.center) / scene);
    }
    holds("polygon_edge_cover", {f, "of-scene"}, std::nullopt);
}

// ---- the concave face -------------------------------------------------------------------------

TEST(HeaderErrors_GL, cylinder_inner_irradiance) {
    SREFL_REQUIRE_CONTEXT();
    // Rings on the floor lit over their rims and tilted cups with the light inside, 64^2 receivers
    // each over the ring; the float32 sum against the twin where both count the same lit paths
    // and no neighbour's count differs (off a band one step wide about the caustic's folds).
    struct Ring { dvec3 L, C, axis; double r, h; };
    const Ring rings[] = {{{1.6, 1.1, 0.3}, {0.0, 0.25, 0.0}, {0.0, 1.0, 0.0}, 1.0, 0.5},
                          {{0.2, 1.6, -0.1}, {0.0, 1.5, 0.0}, fl(glm::normalize(dvec3(0.3, 0.95, 0.1))), 0.7, 1.2},
                          {{-2.5, 0.9, 1.0}, {0.0, 0.4, 0.0}, {0.0, 1.0, 0.0}, 2.0, 0.8}};
    double worst = 0.0;
    constexpr int n = 64;
    for (const Ring& c : rings) {
        std::vector<GlslInput> in;
        std::vector<double> twin;
        std::vector<int> paths;
        const double half = 1.2 * c.r;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const dvec3 F = fl(dvec3(-half + 2 * half * (i + 0.5) / n, 0.0, -half + 2 * half * (j + 0.5) / n));
                in.push_back({g4(F), g4(fl(c.L), c.r), g4(fl(c.C), c.h), g4(c.axis)});
                int p = 0;
                twin.push_back(ref::cylinder_inner_irradiance(F, {0, 1, 0}, fl(c.L), 1.0, fl(c.C), c.axis, fl(c.r), fl(c.h), 1.0, true, &p));
                paths.push_back(p);
            }
        const auto got = run("srefl_test_inner(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in1.w, in2.w)", "cylinder_inner_irradiance", in,
                             "vec2 srefl_test_inner(vec3 F, vec3 L, vec3 C, vec3 axis, float r, float h) { int p;\n"
                             "    float e = srefl_cylinder_inner_irradiance(F, vec3(0.0, 1.0, 0.0), L, 1.0, C, axis, r, h, 1.0, true, p);\n"
                             "    return vec2(e, float(p)); }\n");
        double diff = 0.0, sum = 0.0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const size_t k = size_t(j) * n + i;
                bool band = false;
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di)
                        if (i + di >= 0 && j + dj >= 0 && i + di < n && j + dj < n && paths[size_t(j + dj) * n + i + di] != paths[k]) band = true;
                if (band || int(got[k].y) != paths[k]) continue;
                diff += std::abs(double(got[k].x) - twin[k]), sum += twin[k];
            }
        if (sum > 0.0) worst = std::max(worst, diff / sum);
    }
    holds("cylinder_inner_irradiance", {worst, "rel-L1"}, std::nullopt);
}

// ---- Fresnel and the cone ----------------------------------------------------------------------

TEST(HeaderErrors_GL, fresnel_schlick) {
    SREFL_REQUIRE_CONTEXT();
    const auto in = random_inputs(20000, 71, [](std::mt19937& rng, GlslInput& g) {
        g[0] = vec4(float(uni(rng, 0, 1)), float(uni(rng, 0, 1)), 0.0f, 0.0f);
        return true;
    });
    worst_holds("fresnel_schlick", "abs", "srefl_fresnel_schlick(in0.x, in0.y)", in,
                [&](const GlslInput& g, vec4 got) { return std::abs(got.x - ref::fresnel_schlick(double(g[0].x), double(g[0].y))); });
}

TEST(HeaderErrors_GL, fresnel_complex) {
    SREFL_REQUIRE_CONTEXT();
    // Glass-like to metal-like indices, every angle; n < 1 with k = 0 has a kink at its critical
    // angle (total reflection), where float32's cosine moves R by its slope there.
    const auto in = random_inputs(20000, 72, [](std::mt19937& rng, GlslInput& g) {
        g[0] = vec4(float(uni(rng, 0.2, 4.0)), float(uni(rng, 0, 1) < 0.3 ? 0.0 : uni(rng, 0, 5)), float(uni(rng, 0, 1)), 0.0f);
        return true;
    });
    worst_holds("fresnel_complex", "abs", "srefl_fresnel_complex(in0.x, in0.y, in0.z)", in,
                [&](const GlslInput& g, vec4 got) { return std::abs(got.x - ref::fresnel_complex(double(g[0].x), double(g[0].y), double(g[0].z))); });
}

// Three frustums (a cylinder-like can, a lamp shade, a cone with an apex) under lights beside and
// below them; 64^2 floor receivers over [-4, 4]^2 each, the float32 maps against the twin's.
struct ConeCase { dvec3 L, C, axis; double r0, r1, h; };
const ConeCase kConeCases[] = {{{1.2, 1.0, 0.3}, {0.0, 2.0, 0.0}, {1.0, 0.0, 0.0}, 0.4, 0.45, 2.0},
                               {{0.9, 0.8, -0.2}, {0.0, 1.8, 0.0}, {0.0, 1.0, 0.0}, 0.6, 0.3, 0.8},
                               {{-0.8, 0.6, 0.5}, {0.0, 1.5, 0.0}, {0.3, 0.9, 0.2}, 0.0, 0.5, 1.0}};

TEST(HeaderErrors_GL, cone_irradiance_exact) {
    SREFL_REQUIRE_CONTEXT();
    double worst = 0.0;
    for (const ConeCase& c : kConeCases) {
        const dvec3 axis = fl(glm::normalize(c.axis));
        std::vector<GlslInput> in;
        std::vector<double> twin;
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) {
                const dvec3 F = fl(dvec3(-4 + 8 * (i + 0.5) / 64, 0.0, -4 + 8 * (j + 0.5) / 64));
                in.push_back({g4(F, fl(c.h)), g4(fl(c.L), fl(c.r0)), g4(fl(c.C), fl(c.r1)), g4(axis)});
                twin.push_back(ref::cone_irradiance_exact(F, fl(c.L), 1.0, fl(c.C), axis, fl(c.r0), fl(c.r1), fl(c.h), 1.0));
            }
        const auto got = run("srefl_cone_irradiance_exact(in0.xyz, in1.xyz, 1.0, in2.xyz, in3.xyz, in1.w, in2.w, in0.w, 1.0)",
                             "cone_irradiance_exact", in);
        double d = 0.0, sum = 0.0;
        for (size_t k = 0; k < in.size(); ++k) d += std::abs(got[k].x - twin[k]), sum += twin[k];
        if (sum > 0.0) worst = std::max(worst, d / sum);
    }
    holds("cone_irradiance_exact", {worst, "rel-L1"}, std::nullopt);
}

TEST(HeaderErrors_GL, cone_irradiance_exact_at) {
    SREFL_REQUIRE_CONTEXT();
    double worst = 0.0;
    const dvec3 N = fl(glm::normalize(dvec3(0.2, 1.0, -0.1)));
    for (const ConeCase& c : kConeCases) {
        const dvec3 axis = fl(glm::normalize(c.axis));
        std::vector<GlslInput> in;
        std::vector<double> twin;
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) {
                const dvec3 F = fl(dvec3(-4 + 8 * (i + 0.5) / 64, 0.0, -4 + 8 * (j + 0.5) / 64));
                in.push_back({g4(F, fl(c.h)), g4(fl(c.L), fl(c.r0)), g4(fl(c.C), fl(c.r1)), g4(axis)});
                twin.push_back(ref::cone_irradiance_exact_at(F, N, fl(c.L), 1.0, fl(c.C), axis, fl(c.r0), fl(c.r1), fl(c.h), 1.0));
            }
        const std::string n = "vec3(" + std::to_string(float(N.x)) + ", " + std::to_string(float(N.y)) + ", " + std::to_string(float(N.z)) + ")";
        const auto got = run("srefl_cone_irradiance_exact_at(in0.xyz, " + n + ", in1.xyz, 1.0, in2.xyz, in3.xyz, in1.w, in2.w, in0.w, 1.0)",
                             "cone_irradiance_exact_at", in);
        double d = 0.0, sum = 0.0;
        for (size_t k = 0; k < in.size(); ++k) d += std::abs(got[k].x - twin[k]), sum += twin[k];
        if (sum > 0.0) worst = std::max(worst, d / sum);
    }
    // The receiver's normal in the GLSL is the printed float, the twin's that float's double: the
    // same to 1e-6 of it, which moves E by less than float32's own rounding.
    holds("cone_irradiance_exact_at", {worst, "rel-L1"}, std::nullopt);
}

TEST(HeaderErrors_GL, cone_reflection_point) {
    SREFL_REQUIRE_CONTEXT();
    double worst = 0.0;
    for (const ConeCase& c : kConeCases) {
        const dvec3 axis = fl(glm::normalize(c.axis));
        std::vector<GlslInput> in;
        std::vector<ref::ConeReflection> twin;
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) {
                const dvec3 F = fl(dvec3(-4 + 8 * (i + 0.5) / 64, 0.0, -4 + 8 * (j + 0.5) / 64));
                in.push_back({g4(F, fl(c.h)), g4(fl(c.L), fl(c.r0)), g4(fl(c.C), fl(c.r1)), g4(axis)});
                twin.push_back(ref::cone_reflection_point(F, fl(c.L), fl(c.C), axis, fl(c.r0), fl(c.r1), fl(c.h)));
            }
        const auto got = run("srefl_cone_reflection_point(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in1.w, in2.w, in0.w)",
                             "cone_reflection_point", in);
        for (size_t k = 0; k < in.size(); ++k) {
            if (!twin[k].found || !(got[k].w > 0.5f)) continue;
            const double scene = glm::length(d3(in[k][1]) - d3(in[k][0])) + glm::length(d3(in[k][2]) - d3(in[k][0]));
            worst = std::max(worst, glm::length(d3(got[k]) - twin[k].S) / scene);
        }
    }
    holds("cone_reflection_point", {worst, "of-scene"}, std::nullopt);
}

TEST(HeaderErrors_GL, EveryHeaderStatesItsErrors) {
    const ::testing::TestSuite* suite = nullptr;
    const ::testing::UnitTest* all = ::testing::UnitTest::GetInstance();
    for (int i = 0; i < all->total_test_suite_count(); ++i)
        if (std::string(all->GetTestSuite(i)->name()) == "HeaderErrors_GL") suite = all->GetTestSuite(i);
    ASSERT_NE(suite, nullptr);
    int files = 0;
    const std::string lib = std::string(SREFL_TEST_SCENES) + "/../../glsl/lib";
    for (const auto& entry : std::filesystem::directory_iterator(lib)) {
        if (entry.path().extension() != ".glsl") continue;
        ++files;
        const std::string stem = entry.path().stem().string();
        const Statement st = read_statement(stem);
        EXPECT_TRUE(st.problem.empty()) << st.problem;
        if (!st.problem.empty()) continue;
        EXPECT_EQ(st.test, "HeaderErrors_GL." + stem) << stem;
        bool found = false;
        for (int j = 0; j < suite->total_test_count(); ++j) found |= suite->GetTestInfo(j)->name() == stem;
        EXPECT_TRUE(found) << stem << ".glsl: no test HeaderErrors_GL." << stem;
    }
    EXPECT_GT(files, 50);
}

}  // namespace
