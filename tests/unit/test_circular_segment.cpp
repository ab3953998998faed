// The circular segment and the two overlap fractions built on it (host/reference/sized_light.hpp)
// against the textbook forms they replace, evaluated in long double (64-bit mantissa, so their
// cancellation costs ~1e-19 x the cancelled size instead of 1e-16): the new forms were chosen
// for float32 (their GLSL twins); here they must be the same functions.
#include "reference/sized_light.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using namespace srefl::ref;

// theta - sin(theta) cos(theta) = theta - sin(2 theta)/2; below 0.5 by its Taylor series
// sum_k>=1 (-1)^(k+1) (2 theta)^(2k+1)/(2 (2k+1)!) (the direct form cancels as 1/theta^2 even in
// long double: 1e-11 relative at theta = 1.2e-4), which converges to long double's epsilon in 12 terms.
long double segment_textbook(long double theta) {
    if (theta >= 0.5L) return theta - std::sin(theta) * std::cos(theta);
    const long double x = 2 * theta;
    long double term = x * x * x / 6, sum = 0;  // (2 theta)^3/3!
    for (int k = 1; k <= 12; ++k) {
        sum += (k % 2 ? 1 : -1) * term;
        term *= x * x / ((2 * k + 2) * (2 * k + 3));
    }
    return sum / 2;
}

TEST(CircularSegment, IsThetaMinusSinCos) {
    double worst = 0.0;
    for (int i = 1; i <= 20000; ++i) {
        const long double theta = std::pow(10.0L, -4.0L + 4.5L * i / 20000.0L) ;  // 1e-4 .. ~3.16 (pi clamps below)
        if (theta >= 3.14159265358979L) break;
        const long double want = segment_textbook(theta);
        const double got = circular_segment(double(std::sin(theta)), double(std::cos(theta)));
        worst = std::max(worst, double(std::abs(got - want) / want));
    }
    std::printf("circular_segment worst relative error %.2e\n", worst);
    // Inputs rounded to double carry 1e-16 relative (the segment's conditioning, 3 d theta/theta,
    // triples it); atan2 - s c cancels by 1.5e4 just past s = 0.01: <= 2e-12 (a float32-style
    // series to s = 0.3 would give 3.5e-7).
    EXPECT_LE(worst, 5e-12);
}

// disc_overlap_fraction against the acos lens formula, in long double; half-plane against
// 1/2 + (x sqrt(1 - x^2) + asin x)/pi in long double.
TEST(CircularSegment, OverlapFractionsAreTheTextbookOnes) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double lens_worst = 0.0, half_worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const double r2 = 1.0, r1 = std::pow(10.0, -3.0 + 6.0 * u(rng));
        const double d = std::abs(r1 - r2) + (r1 + r2 - std::abs(r1 - r2)) * u(rng);
        const long double D = d, R1 = r1, R2 = r2;
        const long double c1 = std::clamp((D * D + R1 * R1 - R2 * R2) / (2 * D * R1), -1.0L, 1.0L);
        const long double c2 = std::clamp((D * D + R2 * R2 - R1 * R1) / (2 * D * R2), -1.0L, 1.0L);
        const long double area = R1 * R1 * (std::acos(c1) - c1 * std::sqrt(1 - c1 * c1)) +
                                 R2 * R2 * (std::acos(c2) - c2 * std::sqrt(1 - c2 * c2));
        const long double want = std::clamp(area / (3.14159265358979323846L * R1 * R1), 0.0L, 1.0L);
        lens_worst = std::max(lens_worst, double(std::abs(disc_overlap_fraction(d, r1, r2) - want)));
        const double h = std::pow(10.0, -4.0 + 4.0 * u(rng)), t = h * (2.0 * u(rng) - 1.0);
        const long double x = (long double)t / h;
        const long double half = 0.5L + (x * std::sqrt(1 - x * x) + std::asin(x)) / 3.14159265358979323846L;
        half_worst = std::max(half_worst, double(std::abs(halfplane_disc_fraction(t, h) - half)));
    }
    std::printf("lens worst |error| %.2e, half-plane %.2e\n", lens_worst, half_worst);
    // The long double textbook lens loses digits of its own where the circles nearly touch (a
    // cosine near +-1: acos(c) - c sqrt(1 - c^2) cancels): the measured 6.6e-11 is at d = 1.0017119,
    // r1 = 0.0017120 (externally tangent to 1e-7), a fraction of ~1e-6. Bound 1e-10.
    EXPECT_LE(lens_worst, 1e-10);
    EXPECT_LE(half_worst, 1e-14);
}

}  // namespace
