#include "reference/polygon_edge_cover.hpp"
#include "constants.hpp"

#include "reference/circle.hpp"
#include "reference/disc_polygon_overlap.hpp"
#include "reference/sized_light.hpp"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

ConeTraceEllipse polygon_cone_trace(glm::dvec3 F, glm::dvec3 S, double rho, glm::dvec3 P, glm::dvec3 n) {
    const double vn = std::abs(glm::dot(S - F, n));
    return cone_trace_ellipse(F - P, S - P, vn - rho > 1e-6 * vn ? rho : 0.0, glm::dvec3(0.0), n);
}

PolygonMirrorLit polygon_mirror_lit(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double rho, glm::dvec3 P,
                                    glm::dvec3 n) {
    PolygonMirrorLit m;
    m.a = glm::dot(L - P, n), m.b = glm::dot(F - P, n);
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n);
    m.v = Lv - F;
    if (m.a * m.b <= 0.0 || L.y <= 0.0 || !(glm::dot(N, m.v) > 0.0)) return m;
    const glm::dvec3 q = (F - P) + (m.b / (m.a + m.b)) * m.v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return m;
    m.e = polygon_cone_trace(F, Lv, rho, P, n);
    m.lit = true;
    return m;
}

PolygonEdgeCover polygon_edge_cover(const ConeTraceEllipse& e, glm::dvec3 qx, glm::dvec3 qy, glm::dvec3 P,
                                    glm::dvec3 n, const PolygonVertices& V, int count) {
    const double orientation = polygon_orientation(P, n, V, count);
    PolygonEdgeCover c;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 m = orientation * glm::cross(n, V[(i + 1) % count] - V[i]);  // inward, |edge| long
        const glm::dvec3 u = m / glm::length(m);
        const double t = glm::dot(u, e.center - (V[i] - P));
        const double um = glm::dot(u, e.major), uv = glm::dot(u, e.minor), ux = glm::dot(u, qx), uy = glm::dot(u, qy);
        const double h = std::sqrt(um * um + uv * uv + (ux * ux + uy * uy) / 3.0);
        if (t <= -h) {
            c.outside = true;
            return c;
        }
        if (std::abs(t) < h) ++c.straddling, c.lone_t = t, c.lone_h = h, c.lone_u = u;
        c.lost += 1.0 - halfplane_disc_fraction(t, h);
    }
    return c;
}

double polygon_trace_share(const ConeTraceEllipse& e, glm::dvec3 g, const PolygonEdgeCover& c, glm::dvec3 P,
                           const PolygonVertices& V, int count) {
    if (c.straddling == 0) return 1.0;
    const glm::dvec2 gz(glm::dot(g, e.major), glm::dot(g, e.minor));
    if (c.straddling == 1) {
        const double x = c.lone_t / c.lone_h, w2 = std::max(0.0, (1.0 - x) * (1.0 + x));
        const glm::dvec2 uz = glm::dvec2(glm::dot(c.lone_u, e.major), glm::dot(c.lone_u, e.minor)) / c.lone_h;
        return 1.0 - c.lost + glm::dot(gz, uz) * (2.0 / 3.0) * w2 * std::sqrt(w2) / kPi;
    }
    const double major2 = glm::dot(e.major, e.major), minor2 = glm::dot(e.minor, e.minor);
    std::array<glm::dvec2, 16> W{};
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 x = (V[i] - P) - e.center;
        W[i] = glm::dvec2(glm::dot(x, e.major) / major2, glm::dot(x, e.minor) / minor2);
    }
    const glm::dvec3 o = disc_polygon_overlap(W, count);
    return o.x + glm::dot(gz, glm::dvec2(o.y, o.z));
}

}  // namespace srefl::ref
