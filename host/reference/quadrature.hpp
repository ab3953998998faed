// Numerical quadrature for the references of lights with a size (docs/physics.md, "Lights with a
// size"): Gauss-Legendre nodes and an adaptive Simpson rule. Nothing here knows the physics.
#pragma once
#include <functional>
#include <vector>

namespace srefl::ref {

// The n-point Gauss-Legendre rule on [-1, 1] (exact for polynomials of degree 2n - 1): nodes by
// Newton's method on P_n from Chebyshev guesses, converged to ~1e-15.
struct GaussLegendre {
    std::vector<double> nodes, weights;
};
GaussLegendre gauss_legendre(int n);

// The integral of f over [a, b] by adaptive Simpson (Lyness' stopping rule |S2 - S1| <= 15 tol,
// Richardson-corrected) on `panels` equal panels first, each refined to depth max_depth at most.
// For an integrand that is continuous with a few kinks, the error is below tol (absolute).
double adaptive_simpson(const std::function<double(double)>& f, double a, double b, double tol,
                        int panels = 16, int max_depth = 40);

}  // namespace srefl::ref
