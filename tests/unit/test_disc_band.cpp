// The discs' and polygons' bound tests (glsl/floor/circle_band.glsl, polygon_band.glsl) in their
// double twins (ref::floor_circle_near, floor_polygon_near):
// wherever it sends a floor point to the cheap side, the rim's form it skips must give what the
// cheap side gives, the point formula inside the aperture and 0 outside: checked against the
// double forms themselves (ref::circle_irradiance_filtered, ref::circle_irradiance_sized) on a
// grid over each patch, for point lights and lights with a size, with and without a footprint,
// horizontal and tilted discs, a square plate and a tilted pentagon. And the test must send most points to the cheap side (else it
// saves nothing). Tolerance 1e-12 relative: the forms' fast paths return the point formula's own
// value, so only the double rounding of two equal expressions separates them.
#include "reference/circle.hpp"
#include "reference/filtered_edge.hpp"
#include "reference/floor_band.hpp"
#include "reference/polygon.hpp"
#include "reference/sized_light.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

struct BandCase {
    const char* name;
    glm::dvec3 L;
    double rho;
    glm::dvec3 P, n;
    double r;
    double pixel;  // the footprint's side on the floor [m]; 0: none
    double x0, z0, x1, z1;
};

const BandCase kCases[] = {
    {"fig3a, point, filtered", {0, 1, 0}, 0.0, {0, 2, 0}, {0, -1, 0}, 0.5, 3.3e-3, -3.2, -1.8, 3.2, 1.8},
    {"fig3a, rho 0.1", {0, 1, 0}, 0.1, {0, 2, 0}, {0, -1, 0}, 0.5, 0.0, -3.2, -1.8, 3.2, 1.8},
    {"fig3a, rho 0.1, filtered", {0, 1, 0}, 0.1, {0, 2, 0}, {0, -1, 0}, 0.5, 3.3e-3, -3.2, -1.8, 3.2, 1.8},
    {"tilted, offset, rho 0.03, wide pixel", {0.3, 1.05, 0}, 0.03, {0, 2, 0}, {0.286, -0.953, 0.191}, 1.0, 0.05,
     -6, -4, 4, 4},
    {"tilted, point, filtered", {0.6, 1.2, 0.1}, 0.0, {0, 2, 0}, {0.3, -0.9, 0.2}, 0.5, 0.01, -5, -3, 3, 3},
};

TEST(DiscBand, CheapSideEqualsTheRimForm) {
    for (const BandCase& c : kCases) {
        const glm::dvec3 n = glm::normalize(c.n), N(0, 1, 0);
        const glm::dvec3 Fx(c.pixel, 0, 0), Fy(0, 0, c.pixel);
        int cheap = 0, all = 0, worst_i = -1;
        double worst = 0.0;
        for (int j = 0; j < 160; ++j)
            for (int i = 0; i < 240; ++i) {
                const glm::dvec3 F(c.x0 + (c.x1 - c.x0) * (i + 0.5) / 240, 0.0, c.z0 + (c.z1 - c.z0) * (j + 0.5) / 160);
                ++all;
                if (srefl::ref::floor_circle_near(F, Fx, Fy, c.L, c.rho, c.P, n, c.r)) continue;
                ++cheap;
                const double rim = c.pixel > 0.0 ? srefl::ref::circle_irradiance_filtered(F, N, Fx, Fy, c.L, 1.0, c.rho, c.P, n,
                                                                                          c.r, 0.9)
                                                 : srefl::ref::circle_irradiance_sized(F, N, c.L, 1.0, c.rho, c.P, n, c.r, 0.9);
                const double point = srefl::ref::circle_irradiance_exact(F, c.L, 1.0, c.P, n, c.r, 0.9);
                const double d = std::abs(rim - point) / std::max(std::abs(point), 1e-300);
                if (rim != point && (point == 0.0 || d > worst)) worst = point == 0.0 ? INFINITY : d, worst_i = j * 240 + i;
            }
        std::printf("%-40s cheap side %5.1f %% of %d points, worst relative difference %.2e\n", c.name,
                    100.0 * cheap / all, all, worst);
        EXPECT_LE(worst, 1e-12) << c.name << " at point " << worst_i;
        EXPECT_GE(cheap, all / 2) << c.name << ": the test sends most points to the rim's form";
    }
}

struct PolygonBandCase {
    const char* name;
    glm::dvec3 L;
    double rho;
    std::vector<glm::dvec3> V;
    double pixel;
    double x0, z0, x1, z1;
};

TEST(PolygonBand, CheapSideEqualsTheRimForm) {
    const std::vector<glm::dvec3> plate{{0.5, 2, 0}, {0, 2, -0.5}, {-0.5, 2, 0}, {0, 2, 0.5}};
    std::vector<glm::dvec3> pentagon;
    for (int i = 0; i < 5; ++i) {
        const double phi = 2.0 * 3.14159265358979 * i / 5;
        const glm::dvec3 p(0.6 * std::cos(phi), 0.0, 0.6 * std::sin(phi));
        pentagon.push_back({p.x, 2.0 + 0.3 * p.x, p.z});  // tilted: y rises along x
    }
    const PolygonBandCase cases[] = {
        {"plate, point, filtered", {0.2, 1.0, 0.1}, 0.0, plate, 3.7e-3, -3.4, -1.9, 3.8, 2.1},
        {"plate, rho 0.1", {0.2, 1.0, 0.1}, 0.1, plate, 0.0, -3.4, -1.9, 3.8, 2.1},
        {"plate, rho 0.1, filtered", {0.2, 1.0, 0.1}, 0.1, plate, 3.7e-3, -3.4, -1.9, 3.8, 2.1},
        {"tilted pentagon, rho 0.05, wide pixel", {0.3, 1.1, -0.1}, 0.05, pentagon, 0.04, -5, -4, 4, 4},
    };
    for (const PolygonBandCase& c : cases) {
        const int count = int(c.V.size());
        srefl::ref::PolygonVertices V{};
        glm::dvec3 P(0.0);
        for (int i = 0; i < count; ++i) V[size_t(i)] = c.V[size_t(i)], P += c.V[size_t(i)] / double(count);
        const glm::dvec3 n = glm::normalize(glm::cross(c.V[1] - c.V[0], c.V[2] - c.V[0])), N(0, 1, 0);
        const glm::dvec3 Fx(c.pixel, 0, 0), Fy(0, 0, c.pixel);
        int cheap = 0, all = 0;
        double worst = 0.0;
        for (int j = 0; j < 160; ++j)
            for (int i = 0; i < 240; ++i) {
                const glm::dvec3 F(c.x0 + (c.x1 - c.x0) * (i + 0.5) / 240, 0.0, c.z0 + (c.z1 - c.z0) * (j + 0.5) / 160);
                ++all;
                if (srefl::ref::floor_polygon_near(F, Fx, Fy, c.L, c.rho, c.V)) continue;
                ++cheap;
                const double rim = c.pixel > 0.0
                                       ? srefl::ref::polygon_irradiance_filtered(F, N, Fx, Fy, c.L, 1.0, c.rho, P, n, V, count, 0.9)
                                       : srefl::ref::polygon_irradiance_sized(F, N, c.L, 1.0, c.rho, P, n, V, count, 0.9);
                const double point = srefl::ref::polygon_irradiance_exact(F, c.L, 1.0, P, n, V, count, 0.9);
                if (rim != point) worst = std::max(worst, point == 0.0 ? INFINITY : std::abs(rim - point) / std::abs(point));
            }
        std::printf("%-40s cheap side %5.1f %% of %d points, worst relative difference %.2e\n", c.name,
                    100.0 * cheap / all, all, worst);
        EXPECT_LE(worst, 1e-12) << c.name;
        EXPECT_GE(cheap, all / 2) << c.name;
    }
}

}  // namespace
