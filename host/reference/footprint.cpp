#include "reference/footprint.hpp"

#include "reference/reach.hpp"

#include <algorithm>

namespace srefl::ref {
namespace {

double turn(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

}  // namespace

std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> p) {
    // Andrew's monotone chain.
    std::sort(p.begin(), p.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    std::vector<glm::dvec2> hull(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
        hull[k++] = p[i];
    }
    for (size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && turn(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
        hull[k++] = p[i];
    }
    hull.resize(k - 1);
    return hull;
}

bool convex_polygon_contains(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
    if (poly.size() < 3) return false;
    for (size_t i = 0; i < poly.size(); ++i)
        if (turn(poly[i], poly[(i + 1) % poly.size()], p) < 0.0) return false;
    return true;
}

std::optional<std::vector<glm::dvec2>> patch_footprint(const Light& light, const Object& object, bool paper_model,
                                                       double margin) {
    std::vector<glm::dvec2> outline;
    if (!patch_outline(light, object, paper_model, outline)) return std::nullopt;
    const double g = patch_outline_growth(outline, margin);
    std::vector<glm::dvec2> grown;
    grown.reserve(4 * outline.size());
    for (glm::dvec2 q : convex_hull(outline))
        for (glm::dvec2 s : {glm::dvec2(-g, -g), glm::dvec2(g, -g), glm::dvec2(g, g), glm::dvec2(-g, g)}) grown.push_back(q + s);
    std::vector<glm::dvec2> hull = convex_hull(grown);
    if (hull.size() < 3) return std::nullopt;
    return hull;
}

}  // namespace srefl::ref
