#include "reference/cone_trace_ellipse.hpp"

#include <glm/geometric.hpp>
#include <cmath>

namespace srefl::ref {

ConeTraceEllipse cone_trace_ellipse(glm::dvec3 F, glm::dvec3 S, double rho, glm::dvec3 P, glm::dvec3 n) {
    const double b = glm::dot(F - P, n);
    const glm::dvec3 v = S - F;
    const double vn = glm::dot(v, n);
    const glm::dvec3 vt = v - vn * n;
    const double vt2 = glm::dot(vt, vt);
    const double m2 = (std::abs(vn) - rho) * (std::abs(vn) + rho);  // v_n^2 - rho^2 > 0
    const double s = -b / vn;
    const double B = std::abs(b) * rho / std::sqrt(m2);
    const double A = B * std::sqrt((vt2 + m2) / m2);
    const glm::dvec3 e1 = vt2 > 1e-24 * vn * vn
                              ? vt / std::sqrt(vt2)
                              : glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    return {F + s * v + (s * rho * rho / m2) * vt, A * e1, B * glm::cross(n, e1)};
}

}  // namespace srefl::ref
