#include "reference/sphere_cutoff.hpp"
#include "constants.hpp"

#include "reference/sphere.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srefl::ref {

double sphere_cutoff_radius(glm::dvec3 L, double I, glm::dvec3 C, double r, double R, double epsilon) {
    if (!(epsilon > 0.0)) return std::numeric_limits<double>::infinity();
    // 32 directions, steps of 10 % from r/50 to 1e4 r: 2 x 32 x 97 exact evaluations, a few ms,
    // paid when the scene changes. The answer is the last radius seen above the threshold,
    // grown by one step (the march can have stepped over the crossing) and 10 %.
    constexpr int kDirections = 32;
    constexpr double kStep = 1.1, kMax = 1e4;
    auto E_at = [&](double rho, int k) {
        const double a = 2.0 * kPi * k / kDirections;
        return sphere_irradiance_exact({C.x + rho * std::cos(a), 0.0, C.z + rho * std::sin(a)}, L, I, C, r, R);
    };
    double peak = sphere_irradiance_exact({C.x, 0.0, C.z}, L, I, C, r, R);
    for (int k = 0; k < kDirections; ++k)
        for (double rho = 0.02 * r; rho < kMax * r; rho *= kStep) peak = std::max(peak, E_at(rho, k));
    if (!(peak > 0.0)) return 0.0;
    double last = 0.0;
    for (int k = 0; k < kDirections; ++k)
        for (double rho = 0.02 * r; rho < kMax * r; rho *= kStep)
            if (E_at(rho, k) >= epsilon * peak) last = std::max(last, rho);
    return last >= kMax * r / kStep ? std::numeric_limits<double>::infinity() : 1.1 * last * kStep;
}

}  // namespace srefl::ref
