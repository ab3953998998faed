// ref::disc_polygon_overlap against an independent route: the unit disc as a 20000-gon clipped by
// the convex polygon's edge half-planes (Sutherland-Hodgman), its area and first moment by the
// shoelace sums. The 20000-gon lacks 2 pi^3/(3 N^2) ~ 5e-8 of the disc's area (its segments), so
// the two agree to ~1e-7 of pi in f and m; the bound 1e-6 leaves rounding room and is still
// 100x under the closed forms' 2e-3. Cases: corners inside the disc, the origin outside, slivers,
// a polygon wholly inside, huge polygons against a tiny disc, both windings.
#include "reference/disc_polygon_overlap.hpp"
#include "reference/sized_light.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <random>
#include <vector>

namespace {

using glm::dvec2;
using glm::dvec3;
using Poly = std::array<dvec2, 16>;

double cross2(dvec2 a, dvec2 b) { return a.x * b.y - a.y * b.x; }

// Area and first moment of the disc polygon clipped by every edge's inner half-plane.
dvec3 clipped_disc(const Poly& V, int count) {
    const int N = 20000;
    std::vector<dvec2> ring(N);
    for (int i = 0; i < N; ++i) ring[i] = dvec2(std::cos(2 * M_PI * i / N), std::sin(2 * M_PI * i / N));
    double twice = 0.0;
    for (int i = 0; i < count; ++i) twice += cross2(V[i], V[(i + 1) % count]);
    const double sigma = twice > 0 ? 1.0 : -1.0;
    for (int i = 0; i < count && !ring.empty(); ++i) {
        const dvec2 a = V[i], b = V[(i + 1) % count];
        auto inside = [&](dvec2 p) { return sigma * cross2(b - a, p - a); };
        std::vector<dvec2> out;
        for (size_t j = 0; j < ring.size(); ++j) {
            const dvec2 p = ring[j], q = ring[(j + 1) % ring.size()];
            const double fp = inside(p), fq = inside(q);
            if (fp >= 0) out.push_back(p);
            if ((fp >= 0) != (fq >= 0)) out.push_back(p + (fp / (fp - fq)) * (q - p));
        }
        ring.swap(out);
    }
    double area = 0.0;
    dvec2 moment(0.0);
    for (size_t j = 0; j < ring.size(); ++j) {
        const dvec2 p = ring[j], q = ring[(j + 1) % ring.size()];
        const double c = cross2(p, q);
        area += 0.5 * c, moment += c / 6.0 * (p + q);
    }
    // The 20000-gon's area, pi (1 - (2 pi/N)^2/6 ...), stands for the disc's: scale to pi.
    const double scale = M_PI / (0.5 * N * std::sin(2 * M_PI / N));
    return dvec3(area * scale / M_PI, moment * scale / M_PI);
}

Poly regular(int count, dvec2 center, double radius, double turn, bool clockwise) {
    Poly V{};
    for (int i = 0; i < count; ++i) {
        const double t = turn + (clockwise ? -1.0 : 1.0) * 2 * M_PI * i / count;
        V[i] = center + radius * dvec2(std::cos(t), std::sin(t));
    }
    return V;
}

void expect_matches(const Poly& V, int count, const char* what) {
    const dvec3 got = srefl::ref::disc_polygon_overlap(V, count), want = clipped_disc(V, count);
    EXPECT_NEAR(got.x, want.x, 1e-6) << what;
    EXPECT_NEAR(got.y, want.y, 1e-6) << what;
    EXPECT_NEAR(got.z, want.z, 1e-6) << what;
}

TEST(DiscPolygonOverlap, MatchesTheClippedDisc) {
    // A square's corner at the origin and about it: the fraction is the corner's quarter there.
    for (bool cw : {false, true}) {
        const Poly corner = regular(4, dvec2(std::sqrt(0.5) * 3.0, std::sqrt(0.5) * 3.0), 3.0, M_PI * 1.25, cw);
        EXPECT_NEAR(srefl::ref::disc_polygon_overlap(corner, 4).x, 0.25, 1e-12);
        expect_matches(corner, 4, "square corner at the origin");
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int partial = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int count = 3 + trial % 8;
        const double radius = trial % 5 == 0 ? 0.3 + u(rng) : 0.5 + 3.0 * u(rng);
        const dvec2 center = (radius + 1.0) * 1.2 * dvec2(u(rng) - 0.5, u(rng) - 0.5) * 2.0;
        Poly V = regular(count, center, radius, 2 * M_PI * u(rng), trial % 2 == 1);
        // Squeeze it along a random direction: slivers and sharp corners.
        const double squeeze = trial % 3 == 0 ? 0.1 + 0.9 * u(rng) : 1.0, phi = M_PI * u(rng);
        const dvec2 e(std::cos(phi), std::sin(phi));
        for (int i = 0; i < count; ++i) V[i] = center + (V[i] - center) - (1.0 - squeeze) * glm::dot(V[i] - center, e) * e;
        const dvec3 f = srefl::ref::disc_polygon_overlap(V, count);
        partial += f.x > 1e-3 && f.x < 1.0 - 1e-3;
        expect_matches(V, count, ("trial " + std::to_string(trial)).c_str());
    }
    EXPECT_GT(partial, 150);  // most trials cut the disc
}

TEST(DiscPolygonOverlap, HugePolygonsAndItsFastPaths) {
    // A huge hexagon (vertices 1e4 away) whose corner holds the disc: still exact.
    Poly V = regular(6, dvec2(1e4, 0.0), 1e4, M_PI, false);
    for (int i = 0; i < 6; ++i) V[i] += dvec2(0.3, 0.2);  // its corner at (0.3, 0.2)
    expect_matches(V, 6, "huge hexagon's corner");
    // Wholly inside: exactly 1, moment 0; wholly outside an edge: 0; one edge: the half-plane.
    const Poly inside = regular(5, dvec2(0.1, 0.0), 1e4, 0.3, true);
    EXPECT_EQ(srefl::ref::disc_polygon_overlap(inside, 5), dvec3(1.0, 0.0, 0.0));
    const Poly away = regular(3, dvec2(5.0, 0.0), 1.0, 0.0, false);
    EXPECT_EQ(srefl::ref::disc_polygon_overlap(away, 3), dvec3(0.0));
    const Poly edge = regular(4, dvec2(0.0, 1e3 + 0.4), 1e3 * std::sqrt(2.0), M_PI / 4, false);
    const dvec3 f = srefl::ref::disc_polygon_overlap(edge, 4);
    // (the line's distance from vertices 1e3 away is rounded to ~1e-13)
    EXPECT_NEAR(f.x, srefl::ref::halfplane_disc_fraction(-0.4, 1.0), 1e-12);
    expect_matches(edge, 4, "one edge");
}

}  // namespace
