// Any receiver (docs/physics.md, "Any receiver"): the receiver forms of the library's C++ twins
// (point_irradiance_at, circle_irradiance_exact_at / _paper_at, sphere_irradiance_exact_at /
// _paper_at) and receiver_irradiance, on receivers the floor cannot show. The independent check
// of the N-receiver formula is a finite-difference flux: rays from the light traced through the
// mirror onto the receiver's tilted plane, E = R I dOmega/dA from the ray map's Jacobian (no
// Coddington, no cosine: only ray-sphere and ray-plane intersections).
#include "io/receiver_file.hpp"
#include "reference/circle.hpp"
#include "reference/cylinder.hpp"
#include "reference/polygon.hpp"
#include "reference/floor_map.hpp"
#include "reference/sphere.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <random>
#include <sstream>

namespace {

using glm::dvec3;
using namespace srefl::ref;
const dvec3 kUp{0, 1, 0};

// Where the ray L + t d, after one reflection off the sphere (C, r), meets the plane through F
// with normal N. Returns false if the ray misses the sphere or runs parallel to the plane.
bool trace_sphere_to_plane(dvec3 L, dvec3 d, dvec3 C, double r, dvec3 F, dvec3 N, dvec3& hit) {
    const dvec3 oc = L - C;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - r * r, disc = b * b - c;
    if (disc < 0.0) return false;
    const double t = -b - std::sqrt(disc);  // the near root: the light is outside
    const dvec3 S = L + t * d, m = (S - C) / r;
    const dvec3 out = d - 2.0 * glm::dot(d, m) * m;
    const double dn = glm::dot(N, out);
    if (dn == 0.0) return false;
    hit = S + (glm::dot(N, F - S) / dn) * out;
    return true;
}

// The same for the flat disc (only its plane matters; the aperture is tested by the caller).
bool trace_plane_mirror_to_plane(dvec3 L, dvec3 d, dvec3 P, dvec3 n, dvec3 F, dvec3 N, dvec3& hit) {
    const double dn_m = glm::dot(d, n);
    if (dn_m == 0.0) return false;
    const dvec3 S = L + (glm::dot(P - L, n) / dn_m) * d;
    const dvec3 out = d - 2.0 * glm::dot(d, n) * n;
    const double dn = glm::dot(N, out);
    if (dn == 0.0) return false;
    hit = S + (glm::dot(N, F - S) / dn) * out;
    return true;
}

// R I dOmega/dA: the rays around d0 (unit, from L through the mirror to F) spread over the
// receiver's plane; central differences of the hit point in two directions perpendicular to d0,
// whose (u, v) -> normalize(d0 + u e1 + v e2) has unit Jacobian at 0 (dOmega = du dv there).
// Done at steps h and h/2: returns the second, and in `error` their difference, an upper bound
// on its O(h^2) truncation (near the shadow's edge, grazing rays curve the ray map sharply).
// -1 where a ray of the stencil misses the mirror.
template <class Trace>
double finite_difference_flux(dvec3 d0, double R, double I, double h, Trace trace, double* error = nullptr) {
    const dvec3 helper = std::abs(d0.x) < 0.5 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    const dvec3 e1 = glm::normalize(glm::cross(d0, helper)), e2 = glm::cross(d0, e1);
    double E[2];
    for (int k = 0; k < 2; ++k, h *= 0.5) {
        dvec3 xp, xm, yp, ym;
        if (!trace(glm::normalize(d0 + h * e1), xp) || !trace(glm::normalize(d0 - h * e1), xm) ||
            !trace(glm::normalize(d0 + h * e2), yp) || !trace(glm::normalize(d0 - h * e2), ym))
            return -1.0;
        const dvec3 du = (xp - xm) / (2.0 * h), dv = (yp - ym) / (2.0 * h);
        E[k] = R * I / glm::length(glm::cross(du, dv));
    }
    if (error) *error = std::abs(E[1] - E[0]);
    return E[1];
}

dvec3 random_unit(std::mt19937& rng) {
    std::normal_distribution<double> g;
    return glm::normalize(dvec3(g(rng), g(rng), g(rng)));
}

// The receiver forms with N = (0, 1, 0) at y = 0 are the floor forms, bit for bit (the floor maps
// are unchanged by the receiver forms: the wrappers are the same arithmetic).
TEST(ReceiverForms, FloorFormsAreTheReceiverFormsBitForBit) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    int lit = 0;
    for (int i = 0; i < 2000; ++i) {
        const dvec3 F{u(rng), 0.0, u(rng)}, L{0.3 * u(rng), 1.0 + 0.2 * u(rng), 0.3 * u(rng)};
        const dvec3 P{0.2 * u(rng), 2.0, 0.2 * u(rng)}, n = glm::normalize(dvec3(0.1 * u(rng), -1.0, 0.1 * u(rng)));
        EXPECT_EQ(point_irradiance(F, L, 1.3), point_irradiance_at(F, kUp, L, 1.3));
        EXPECT_EQ(circle_irradiance_exact(F, L, 1.3, P, n, 0.7, 0.9), circle_irradiance_exact_at(F, kUp, L, 1.3, P, n, 0.7, 0.9));
        const double paper = circle_irradiance_paper(F, L, 1.3, P, 0.7, 0.9);
        // The old floor form: the characteristic points, then the patch test.
        EXPECT_EQ(paper, circle_irradiance_patch(F, circle_patch_paper(L, P, 0.7),
                                                 mirror_virtual_light(L, P, {0, -1, 0}), 0.9 * 1.3));
        EXPECT_EQ(paper, circle_irradiance_paper_at(F, kUp, L, 1.3, P, 0.7, 0.9));
        const double e = sphere_irradiance_exact(F, L, 1.3, P, 0.5, 0.9);
        EXPECT_EQ(e, sphere_irradiance_exact_at(F, kUp, L, 1.3, P, 0.5, 0.9));
        EXPECT_EQ(sphere_irradiance_paper(F, L, 1.3, P, 0.5, 0.9), sphere_irradiance_paper_at(F, kUp, L, 1.3, P, 0.5, 0.9));
        lit += e > 0.0 && paper > 0.0;
    }
    EXPECT_GT(lit, 100);  // the comparisons saw lit points, not only zeros
}

// The N-receiver formula against the finite-difference flux on random tilted receivers, sphere
// and disc. h = 1e-5 rad: the central differences' truncation is O(h^2) ~ 1e-10 of the Jacobian
// (bounded per receiver by the h, h/2 difference, which grows near grazing rays), their rounding
// ~1e-16/h ~ 1e-11; the tolerance 1e-6 leaves room for the Illinois root (1e-15).
TEST(ReceiverForms, NormalFormulaMatchesFiniteDifferenceFluxOnTiltedPatches) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const dvec3 C{0.0, 2.0, 0.0};
    const double r = 0.5, R = 0.9, I = 1.7;
    int sphere_checked = 0, disc_checked = 0;
    double worst = 0.0;
    for (int i = 0; i < 20000 && (sphere_checked < 300 || disc_checked < 300); ++i) {
        const dvec3 L = C + dvec3(0.6 * u(rng), -1.2 + 0.3 * u(rng), 0.6 * u(rng));
        const dvec3 F = C + 3.0 * dvec3(u(rng), u(rng), u(rng));
        dvec3 N = random_unit(rng);
        // Sphere.
        const SphereReflection s = sphere_reflection_point(F, L, C, r);
        if (sphere_checked < 300 && s.found && glm::length(F - C) > 1.2 * r) {
            if (glm::dot(N, s.S - F) < 0.0) N = -N;  // the front side (the back is tested below)
            if (glm::dot(N, glm::normalize(s.S - F)) > 0.05) {
                double fd_error = 0.0;
                const double expected = finite_difference_flux(glm::normalize(s.S - L), R, I, 1e-5, [&](dvec3 d, dvec3& x) {
                    return trace_sphere_to_plane(L, d, C, r, F, N, x);
                }, &fd_error);
                if (expected < 0.0) continue;  // a stencil ray grazes past the sphere
                const double E = sphere_irradiance_exact_at(F, N, L, I, C, r, R);
                EXPECT_NEAR(E, expected, 1e-6 * expected + 4.0 * fd_error) << "sphere, receiver " << i;
                if (fd_error < 1e-8 * expected) worst = std::max(worst, std::abs(E - expected) / expected);
                EXPECT_EQ(sphere_irradiance_exact_at(F, -N, L, I, C, r, R), 0.0);  // the back side
                ++sphere_checked;
            }
        }
        // Disc: center C, tilted; F where it is lit.
        const dvec3 n = glm::normalize(dvec3(0.3 * u(rng), -1.0, 0.3 * u(rng)));
        if (circle_irradiance_exact_at(F, N, L, I, C, n, r, R) > 0.0 || circle_irradiance_exact_at(F, -N, L, I, C, n, r, R) > 0.0) {
            const dvec3 Lv = mirror_virtual_light(L, C, n);
            if (glm::dot(N, Lv - F) < 0.0) N = -N;
            const dvec3 S = F + (glm::dot(C - F, n) / glm::dot(Lv - F, n)) * (Lv - F);  // on the mirror's plane
            if (disc_checked < 300 && glm::dot(N, glm::normalize(Lv - F)) > 0.05) {
                const double expected = finite_difference_flux(glm::normalize(S - L), R, I, 1e-5, [&](dvec3 d, dvec3& x) {
                    return trace_plane_mirror_to_plane(L, d, C, n, F, N, x);
                });
                const double E = circle_irradiance_exact_at(F, N, L, I, C, n, r, R);
                EXPECT_NEAR(E, expected, 1e-6 * expected) << "disc, receiver " << i;
                worst = std::max(worst, std::abs(E - expected) / expected);
                EXPECT_EQ(circle_irradiance_exact_at(F, -N, L, I, C, n, r, R), 0.0);
                ++disc_checked;
            }
        }
    }
    EXPECT_GE(sphere_checked, 300);
    EXPECT_GE(disc_checked, 300);
    RecordProperty("worst_relative_difference", std::to_string(worst));
    std::printf("finite-difference flux: %d sphere and %d disc receivers, worst relative difference %.2e where the"
                " differences' own error is < 1e-8\n",
                sphere_checked, disc_checked, worst);
}

srefl::Scene scene_of(const std::string& objects, const std::string& light = "[0.5, 1.0, 0.0]") {
    return srefl::parse_scene("{\"light\": {\"position\": " + light + ", \"intensity\": 1.0}, \"objects\": [" + objects + "]}");
}

// A wall beside a disc's patch (paper Fig. 3, light offset: L' = (0.5, 3, 0); the cone's edge
// through the disc's rim at x = -0.5 reaches the wall x = -2 below y = 0.5): lit there, with E =
// I (N.(L' - F))/|L' - F|^3 computed here by hand; dark above; 0 facing away.
TEST(ReceiverIrradiance, WallBesideADiscsPatch) {
    const srefl::Scene scene = scene_of("{\"type\": \"circle\", \"center\": [0, 2, 0], \"radius\": 0.5}");
    const dvec3 Lv{0.5, 3.0, 0.0}, N{1.0, 0.0, 0.0};
    for (double y : {0.05, 0.2, 0.45}) {
        const dvec3 F{-2.0, y, 0.0};
        const dvec3 v = Lv - F;
        const double expected = glm::dot(N, v) / std::pow(glm::dot(v, v), 1.5);
        for (srefl::Method m : {srefl::Method::exact, srefl::Method::paper}) {
            EXPECT_NEAR(receiver_irradiance(scene, m, F, N), expected, 1e-14) << y;
            EXPECT_EQ(receiver_irradiance(scene, m, F, -N), 0.0) << y;  // facing away
        }
    }
    for (double y : {0.55, 1.0, 1.9})
        for (srefl::Method m : {srefl::Method::exact, srefl::Method::paper})
            EXPECT_EQ(receiver_irradiance(scene, m, {-2.0, y, 0.0}, N), 0.0) << y;
}

// The ceiling y = 4 over a sphere lit from below (paper Fig. 4): the rays grazing the sphere go on
// up around it, so the ceiling is lit in a ring and dark straight above (the sphere's shadow). The
// ring's E against the finite-difference flux; the shadow 0.
TEST(ReceiverIrradiance, CeilingOverASphereLitFromBelow) {
    const srefl::Scene scene = scene_of("{\"type\": \"sphere\", \"center\": [0, 2, 0], \"radius\": 0.5}", "[0.0, 0.8, 0.0]");
    const dvec3 L{0.0, 0.8, 0.0}, C{0.0, 2.0, 0.0}, down{0.0, -1.0, 0.0};
    EXPECT_EQ(receiver_irradiance(scene, srefl::Method::exact, {0.0, 4.0, 0.0}, down), 0.0);
    int lit = 0;
    for (double x = 0.0; x < 8.0; x += 0.25) {
        const dvec3 F{x, 4.0, 0.3 * x};
        const double E = receiver_irradiance(scene, srefl::Method::exact, F, down);
        const SphereReflection s = sphere_reflection_point(F, L, C, 0.5);
        if (!s.found) {
            EXPECT_EQ(E, 0.0) << x;
            continue;
        }
        double fd_error = 0.0;
        const double expected = finite_difference_flux(glm::normalize(s.S - L), 1.0, 1.0, 1e-6, [&](dvec3 d, dvec3& h) {
            return trace_sphere_to_plane(L, d, C, 0.5, F, down, h);
        }, &fd_error);
        if (expected < 0.0) continue;  // a stencil ray grazes past the sphere
        EXPECT_NEAR(E, expected, 1e-6 * expected + 4.0 * fd_error) << x;
        lit += E > 0.0;
    }
    EXPECT_GT(lit, 10);
}

// Receivers on a sphere of radius 3 around the mirror sphere, facing in: every reflected ray
// crosses it once, so the integral of E over it is the reflected power R I Omega, Omega the
// solid angle the mirror subtends at the light, 2 pi (1 - sqrt(1 - r^2/D^2)): energy
// conservation, independent of the formula's parts. Midpoint rule in cos(theta) and phi, 800 x
// 400 cells: the shadow's edge and the E ~ 1/t^2 peak near the light's image limit it to ~1e-3.
TEST(ReceiverIrradiance, PointsOnASphereAroundTheMirrorCarryItsReflectedPower) {
    const dvec3 C{0.0, 2.0, 0.0}, L{0.3, 0.9, 0.1};
    const double r = 0.5, R = 0.8, radius = 3.0;
    const srefl::Scene scene =
        scene_of("{\"type\": \"sphere\", \"center\": [0, 2, 0], \"radius\": 0.5, \"reflectance\": 0.8}", "[0.3, 0.9, 0.1]");
    const int nu = 800, nphi = 400;
    double power = 0.0;
    for (int i = 0; i < nu; ++i) {
        const double cz = -1.0 + (i + 0.5) * 2.0 / nu, sz = std::sqrt(1.0 - cz * cz);
        for (int j = 0; j < nphi; ++j) {
            const double phi = (j + 0.5) * 2.0 * M_PI / nphi;
            const dvec3 dir{sz * std::cos(phi), cz, sz * std::sin(phi)};
            power += receiver_irradiance(scene, srefl::Method::exact, C + radius * dir, -dir);
        }
    }
    power *= radius * radius * (2.0 / nu) * (2.0 * M_PI / nphi);
    const double D = glm::length(L - C);
    const double expected = R * 1.0 * 2.0 * M_PI * (1.0 - std::sqrt(1.0 - r * r / (D * D)));
    EXPECT_NEAR(power, expected, 3e-3 * expected);
    std::printf("reflected power through the enclosing sphere %.9f, R I Omega %.9f\n", power, expected);
}

TEST(ReceiverIrradiance, InsideASphereIsZero) {
    const srefl::Scene scene = scene_of(
        "{\"type\": \"sphere\", \"center\": [0, 2, 0], \"radius\": 0.5}, {\"type\": \"circle\", \"center\": [0, 2.2, 0], "
        "\"radius\": 2.0}",
        "[0.0, 0.8, 0.0]");
    // (0.2, 2, 0) is inside the sphere and lit by the disc through it otherwise.
    const dvec3 F{0.2, 2.0, 0.0};
    const dvec3 toward_disc_image = glm::normalize(dvec3(0.0, 3.6, 0.0) - F);
    EXPECT_GT(circle_irradiance_exact_at(F, toward_disc_image, {0, 0.8, 0}, 1.0, {0, 2.2, 0}, {0, -1, 0}, 2.0, 1.0), 0.0);
    for (srefl::Method m : {srefl::Method::exact, srefl::Method::paper})
        EXPECT_EQ(receiver_irradiance(scene, m, F, toward_disc_image), 0.0);
    // Just outside it the disc's light is back.
    EXPECT_GT(receiver_irradiance(scene, srefl::Method::exact, {0.0, 1.49, 0.0}, kUp), 0.0);
}

// The paper's disc form off the floor is eq. 2-3 on the horizontal plane through F: the same lit
// set as the exact inverse test (away from its rim), including receivers above the light, and a
// light above the disc (its reflection going up).
TEST(ReceiverForms, PaperDiscOffTheFloorIsTheExactTest) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const dvec3 P{0.1, 2.0, -0.2}, n{0, -1, 0};
    int lit = 0, above_light = 0;
    for (int i = 0; i < 10000; ++i) {
        const dvec3 L = i % 2 ? dvec3(0.4, 1.0, 0.2) : dvec3(-0.3, 2.7, 0.1);  // under the disc, over it
        const dvec3 F{3.0 * u(rng), 1.0 + 1.2 * u(rng), 3.0 * u(rng)};
        const dvec3 N = random_unit(rng);
        const double exact = circle_irradiance_exact_at(F, N, L, 1.0, P, n, 0.6, 1.0);
        const double paper = circle_irradiance_paper_at(F, N, L, 1.0, P, 0.6, 1.0);
        if (exact > 0.0 || paper > 0.0) {
            const double at_rim = circle_irradiance_exact_at(F, N, L + dvec3(1e-9, 0, 0), 1.0, P, n, 0.6, 1.0);
            if ((exact > 0.0) != (at_rim > 0.0)) continue;  // within rounding of the rim
        }
        EXPECT_NEAR(paper, exact, 1e-12 * exact) << F.x << " " << F.y << " " << F.z;
        lit += exact > 0.0;
        above_light += exact > 0.0 && F.y > L.y;
    }
    EXPECT_GT(lit, 300);
    EXPECT_GT(above_light, 50);
}

// The polygon's and the cylinder's receiver forms: their floor forms bit for bit at N = (0, 1, 0),
// the back side 0; a receiver inside a cylinder (closer to its axis than r, within its height)
// gets 0 from every object.
TEST(ReceiverForms, PolygonAndCylinder) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    const PolygonVertices V = polygon_vertices({{-0.5, 2.0, -0.4}, {0.6, 2.1, -0.3}, {0.2, 2.2, 0.7}});
    const dvec3 P = (V[0] + V[1] + V[2]) / 3.0, n = glm::normalize(glm::cross(V[1] - V[0], V[2] - V[0]));
    const dvec3 C{0.0, 2.0, 0.0}, axis = glm::normalize(dvec3(1.0, 0.2, 0.3));
    int lit = 0;
    for (int i = 0; i < 2000; ++i) {
        const dvec3 F{u(rng), 0.0, u(rng)}, L{0.3 * u(rng), 1.0 + 0.2 * u(rng), 0.3 * u(rng)};
        const double p = polygon_irradiance_exact(F, L, 1.3, P, n, V, 3, 0.9);
        EXPECT_EQ(p, polygon_irradiance_exact_at(F, kUp, L, 1.3, P, n, V, 3, 0.9));
        const double c = cylinder_irradiance_exact(F, L, 1.3, C, axis, 0.4, 1.5, 0.9);
        EXPECT_EQ(c, cylinder_irradiance_exact_at(F, kUp, L, 1.3, C, axis, 0.4, 1.5, 0.9));
        EXPECT_EQ(cylinder_irradiance_exact_at(F, -kUp, L, 1.3, C, axis, 0.4, 1.5, 0.9), 0.0);
        EXPECT_EQ(polygon_irradiance_exact_at(F, -kUp, L, 1.3, P, n, V, 3, 0.9), 0.0);
        lit += p > 0.0 && c > 0.0;
    }
    EXPECT_GT(lit, 10);
    srefl::Scene scene = scene_of(
        "{\"type\": \"cylinder\", \"center\": [0, 2, 0], \"axis\": [1, 0, 0], \"radius\": 0.3, \"height\": 1.0},"
        "{\"type\": \"circle\", \"center\": [0, 2.6, 0], \"radius\": 3.0}",
        "[0.0, 0.8, 0.0]");
    scene.occlusion = false;  // the inside test alone: the cylinder's side does block the disc's path to beyond_end
    const dvec3 inside{0.45, 2.0, 0.1}, beyond_end{0.55, 2.0, 0.1};  // within h/2 = 0.5 of the center along x, and past it
    EXPECT_GT(receiver_irradiance(scene, srefl::Method::exact, beyond_end, kUp), 0.0);  // the disc lights it
    EXPECT_EQ(receiver_irradiance(scene, srefl::Method::exact, inside, kUp), 0.0);
}

TEST(ReceiverFile, ParsesCommentsBlankLinesAndNormalizes) {
    std::istringstream in("# a comment\n\n 1 2 3   0 2 0  # trailing\n\t-1e-3 0 4 1e-300 0 0\n");
    const std::vector<srefl::Receiver> r = srefl::parse_receivers(in, "pts.txt");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].point, dvec3(1, 2, 3));
    EXPECT_EQ(r[0].normal, dvec3(0, 1, 0));
    EXPECT_EQ(r[1].normal, dvec3(1, 0, 0));  // a tiny normal is still a direction
}

TEST(ReceiverFile, BadLinesNameTheLine) {
    const std::pair<const char*, const char*> cases[] = {
        {"0 0 0 0 1 0\n1 2 3 0 0 0\n", "pts.txt: line 2: the normal (nx ny nz) is zero"},
        {"0 0 0 0 1\n", "pts.txt: line 1: needs 6 numbers, x y z nx ny nz; has 5"},
        {"\n\n0 0 0 0 1 0 7\n", "pts.txt: line 3: needs 6 numbers, x y z nx ny nz; has 7"},
        {"0 0 x 0 1 0\n", "pts.txt: line 1: not a finite number: \"x\""},
        {"0 0 nan 0 1 0\n", "pts.txt: line 1: not a finite number: \"nan\""},
        {"0 0 1e999 0 1 0\n", "pts.txt: line 1: not a finite number: \"1e999\""},
        {"0 0 1,5 0 1 0\n", "pts.txt: line 1: not a finite number: \"1,5\""},
    };
    for (const auto& [text, message] : cases) {
        std::istringstream in(text);
        try {
            srefl::parse_receivers(in, "pts.txt");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const srefl::ReceiverFileError& e) {
            EXPECT_STREQ(e.what(), message);
        }
    }
}

}  // namespace
