#include "reference/disc_polygon_overlap.hpp"
#include "constants.hpp"

#include "reference/sized_light.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

namespace {
double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }
}  // namespace

glm::dvec3 disc_polygon_overlap(const std::array<glm::dvec2, 16>& V, int count) {
    double twice_area = 0.0;
    for (int i = 0; i < count; ++i) twice_area += cross2(V[i], V[(i + 1) % count]);
    const double sigma = twice_area > 0.0 ? 1.0 : -1.0;  // +1: counter-clockwise, inside on the left
    // One pass over the edges: the origin's distance inside each edge's line for the fast paths,
    // and the signed sum of the disc's overlaps with the triangles (origin, V_i, V_i+1).
    int straddling = 0;
    double lone_d = 0.0;
    glm::dvec2 lone_inward(0.0);
    double area = 0.0;
    glm::dvec2 moment(0.0);
    auto sector = [&](glm::dvec2 a, glm::dvec2 b, double sign) {  // a, b unit; the edge's sign
        const double s = 0.5 * glm::length(b - a), c = 0.5 * glm::length(a + b);
        area += sign * (circular_segment(s, c) + s * c);
        moment += (sigma / 3.0) * glm::dvec2(b.y - a.y, a.x - b.x);
    };
    for (int i = 0; i < count; ++i) {
        const glm::dvec2 a = V[i], b = V[(i + 1) % count], e = b - a;
        const double len = glm::length(e);
        if (!(len > 0.0)) continue;  // a repeated vertex: no edge, no term
        const glm::dvec2 normal = sigma * glm::dvec2(-e.y, e.x) / len;
        const double di = -glm::dot(normal, glm::dot(a, a) < glm::dot(b, b) ? a : b);  // rounded as the nearer end
        if (di <= -1.0) return glm::dvec3(0.0);
        if (di < 1.0) ++straddling, lone_d = di, lone_inward = normal;
        const glm::dvec2 tau = glm::normalize(e), inward = sigma * glm::dvec2(-tau.y, tau.x);
        const double sign = di > 0.0 ? 1.0 : di < 0.0 ? -1.0 : 0.0;
        const double xa = glm::dot(tau, a), xb = glm::dot(tau, b);
        const double w = std::abs(di) < 1.0 ? std::sqrt((1.0 - di) * (1.0 + di)) : 0.0;
        if (!(std::abs(di) < 1.0) || xb <= -w || xa >= w) {
            sector(glm::normalize(a), glm::normalize(b), sign);  // the edge misses the disc
            continue;
        }
        const double x0 = std::max(xa, -w), x1 = std::min(xb, w);
        const glm::dvec2 p0 = -di * inward + x0 * tau, p1 = -di * inward + x1 * tau;
        const double triangle = 0.5 * di * (x1 - x0);
        area += triangle;
        moment += triangle / 3.0 * (p0 + p1);
        if (xa < -w) sector(glm::normalize(a), p0, sign);
        if (xb > w) sector(p1, glm::normalize(b), sign);
    }
    if (straddling == 0) return glm::dvec3(1.0, 0.0, 0.0);
    if (straddling == 1) {
        const double w2 = std::max(0.0, (1.0 - lone_d) * (1.0 + lone_d));
        return glm::dvec3(halfplane_disc_fraction(lone_d, 1.0), lone_inward * (2.0 / 3.0 * w2 * std::sqrt(w2) / kPi));
    }
    return glm::dvec3(std::clamp(area / kPi, 0.0, 1.0), moment / kPi);
}

}  // namespace srefl::ref
