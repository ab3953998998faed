#include "reference/light_visibility.hpp"

#include "reference/sized_light.hpp"
#include "reference/polygon.hpp"
#include "reference/polygon_edge_cover.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

double sphere_light_visibility(glm::dvec3 F, glm::dvec3 L, double rho, glm::dvec3 C, double r) {
    const glm::dvec3 u = L - F, w = C - F;
    const double du = glm::length(u), dw = glm::length(w);
    if (dw >= du || dw <= r || glm::dot(u, w) <= 0.0) return 1.0;
    const double g = glm::length(glm::cross(u, w)) / (du * dw);
    return 1.0 - disc_overlap_fraction(g, std::min(rho / du, 1.0), r / dw);
}

namespace {

// The trace of the cone from F to the light sphere on the plane (P, n): Q0 - P, and the values
// the support circle needs (k, v's in-plane part and normal part), as circle_irradiance_sized.
struct Trace {
    glm::dvec3 q, vt;
    double k, vn;
};

Trace cone_trace(glm::dvec3 F, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n, double a, double b) {
    const glm::dvec3 v = L - F;
    const double d2 = glm::dot(v, v);
    const double s = b / (b - a);
    Trace t;
    t.q = (F - P) + s * v;
    t.vn = glm::dot(v, n);
    t.vt = v - t.vn * n;
    t.k = s * rho / std::sqrt(std::max(1e-300, 1.0 - rho * rho / d2));
    return t;
}

}  // namespace

double disc_light_visibility(glm::dvec3 F, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n, double r) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b >= 0.0) return 1.0;
    const Trace t = cone_trace(F, L, rho, P, n, a, b);
    const double q2 = glm::dot(t.q, t.q);
    const double uvt2 = q2 > 0.0 ? glm::dot(t.q, t.vt) * glm::dot(t.q, t.vt) / q2 : 0.0;
    const double h = t.k * std::sqrt(1.0 + uvt2 / (t.vn * t.vn));
    return 1.0 - disc_overlap_fraction(std::sqrt(q2), h, r);
}

double polygon_light_visibility(glm::dvec3 F, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n,
                                const std::array<glm::dvec3, 16>& V, int count) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b >= 0.0) return 1.0;
    const ConeTraceEllipse e = polygon_cone_trace(F, L, rho, P, n);
    const PolygonEdgeCover c = polygon_edge_cover(e, glm::dvec3(0.0), glm::dvec3(0.0), P, n, V, count);
    if (c.outside) return 1.0;
    // The light's directions weigh by their solid angle, |n.D|/|D|^3 per unit area of the plane
    // (D = X - F, n.D fixed), taken linear about the trace's center: gradient -3 D/|D|^2.
    const glm::dvec3 D = e.center - (F - P);
    return std::clamp(1.0 - polygon_trace_share(e, (-3.0 / glm::dot(D, D)) * D, c, P, V, count), 0.0, 1.0);
}

}  // namespace srefl::ref
