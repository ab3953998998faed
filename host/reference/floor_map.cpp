#include "reference/floor_map.hpp"

#include "reference/circle.hpp"
#include "reference/cone.hpp"
#include "reference/cone_faces.hpp"
#include "reference/cylinder.hpp"
#include "reference/cylinder_faces.hpp"
#include "reference/fresnel.hpp"
#include "reference/occlusion.hpp"
#include "reference/polygon.hpp"
#include "reference/quadrature.hpp"
#include "reference/reach.hpp"
#include "reference/rough_mirror.hpp"
#include "reference/sized_light.hpp"
#include "reference/sized_light_exact.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

namespace srefl::ref {
namespace {

// A light with a size (docs/physics.md, "Lights with a size"). Exact: the disc by the cone
// quadrature, the sphere by its surface integral (kSphereSurfaceNodes). Paper: the disc's closed
// form; the paper's sphere model is its tangency disc, so the same closed form on that disc.
constexpr int kSpherePolarNodes = 12, kSphereAzimuthNodes = 24;
// The cylinder's surface integral: its rims cut the light, so the error falls as 1/n there
// (measured on whole maps in tests/unit/test_cylinder_sized.cpp).
constexpr int kCylinderPolarNodes = 16, kCylinderAzimuthNodes = 32;

double sized_object_irradiance(const Object& o, const Light& light, Method method, glm::dvec3 F, glm::dvec3 N) {
    const glm::dvec3 L = light.position;
    const double I = light.intensity, rho = light.radius;
    if (o.type == ObjectType::circle)
        return method == Method::paper ? circle_irradiance_sized(F, N, L, I, rho, o.center, o.normal, o.radius, o.reflectance)
                                       : circle_irradiance_sized_cone(F, N, L, I, rho, o.center, o.normal, o.radius, o.reflectance);
    if (o.type == ObjectType::polygon) {
        const PolygonVertices V = polygon_vertices(o.vertices);
        const int count = static_cast<int>(o.vertices.size());
        return method == Method::paper ? polygon_irradiance_sized(F, N, L, I, rho, o.center, o.normal, V, count, o.reflectance)
                                       : polygon_irradiance_sized_cone(F, N, L, I, rho, o.center, o.normal, V, count, o.reflectance);
    }
    // The cylinder: the surface integral under the exact method; the GPU's form (the field's
    // 7-point rule times the rims' strip, cylinder.hpp) under the paper's, as the disc's closed form.
    if (o.type == ObjectType::cylinder)
        return method == Method::paper
                   ? cylinder_irradiance_sized(F, N, L, I, rho, o.center, o.axis, o.radius, o.height, o.reflectance)
                   : cylinder_irradiance_sized_surface(F, N, L, I, rho, o.center, o.axis, o.radius, o.height,
                                                       o.reflectance, kCylinderPolarNodes, kCylinderAzimuthNodes);
    // The cone: the centre path's point formula (docs/physics.md "Cones", its error stated there).
    if (o.type == ObjectType::cone)
        return cone_irradiance_exact_at(F, N, L, I, o.center, o.axis, o.radius, o.radius1, o.height, o.reflectance);
    if (method == Method::paper) return sphere_irradiance_paper_sized(F, N, L, I, rho, o.center, o.radius, o.reflectance);
    return sphere_irradiance_sized_surface(F, N, L, I, rho, o.center, o.radius, o.reflectance, kSpherePolarNodes,
                                           kSphereAzimuthNodes);
}

// One light x object term at the receiver (F, N) (docs/physics.md, "Any receiver"), at the
// object's constant reflectance.
double constant_irradiance(const Object& o, const Light& light, Method method, glm::dvec3 F, glm::dvec3 N) {
    const glm::dvec3 L = light.position;
    const double I = light.intensity;
    if (light.radius > 0.0) return sized_object_irradiance(o, light, method, F, N);
    if (o.type == ObjectType::polygon) {
        // The paper's construction is exact for a flat mirror; where its patch is unbounded it has
        // none, and polygon_irradiance_paper falls back to the exact test.
        const PolygonVertices V = polygon_vertices(o.vertices);
        const int count = static_cast<int>(o.vertices.size());
        // The patch polygon is the floor's; off the floor (or facing elsewhere) the exact test,
        // for a flat mirror the same lit set.
        const bool floor = F.y == 0.0 && N == glm::dvec3(0.0, 1.0, 0.0);
        return method == Method::paper && floor
                   ? polygon_irradiance_paper(F, L, I, o.center, o.normal, V, count, o.reflectance)
                   : polygon_irradiance_exact_at(F, N, L, I, o.center, o.normal, V, count, o.reflectance);
    }
    if (o.type == ObjectType::cylinder)  // the paper has no construction: every method is exact
        return cylinder_irradiance_exact_at(F, N, L, I, o.center, o.axis, o.radius, o.height, o.reflectance);
    if (o.type == ObjectType::cone)  // as the cylinder: the paper has none, every method is exact
        return cone_irradiance_exact_at(F, N, L, I, o.center, o.axis, o.radius, o.radius1, o.height, o.reflectance);
    if (o.type == ObjectType::circle) {
        // The paper's closed form exists for horizontal discs only; tilted ones are exact.
        const bool horizontal = std::abs(o.normal.y) == 1.0;
        return method == Method::paper && horizontal
                   ? circle_irradiance_paper_at(F, N, L, I, o.center, o.radius, o.reflectance)
                   : circle_irradiance_exact_at(F, N, L, I, o.center, o.normal, o.radius, o.reflectance);
    }
    return method == Method::paper ? sphere_irradiance_paper_at(F, N, L, I, o.center, o.radius, o.reflectance)
                                   : sphere_irradiance_exact_at(F, N, L, I, o.center, o.radius, o.reflectance);
}

// One light x object term at the receiver (F, N), Fresnel's factor included (docs/physics.md,
// "Fresnel"): a point light's at the reflection point; a light with a size, for a sphere or a
// cylinder under the exact method (whose reference integrates over the light's surface), per
// light point, otherwise (the disc's and polygon's cone routes, the paper's forms) the factor at
// the light's center, the centre path the GPU's closed forms take.
double object_irradiance(const Object& o, const Light& light, Method method, glm::dvec3 F, glm::dvec3 N) {
    if (o.fresnel.kind == FresnelKind::none) return constant_irradiance(o, light, method, F, N);
    if (light.radius > 0.0 && method != Method::paper && (o.type == ObjectType::sphere || o.type == ObjectType::cylinder)) {
        const bool sphere = o.type == ObjectType::sphere;
        return object_irradiance_sized_fresnel(o, F, N, light.position, light.intensity, light.radius,
                                               sphere ? kSpherePolarNodes : kCylinderPolarNodes,
                                               sphere ? kSphereAzimuthNodes : kCylinderAzimuthNodes);
    }
    const double e = constant_irradiance(o, light, method, F, N);
    return e > 0.0 ? e * object_fresnel(o, light.position, F) : e;
}

// F inside a solid object (contract, "Light on any surface"): a sphere's ball, a cylinder's
// (closer to its axis than r, within its height). Discs and polygons have no inside.
bool inside_object(const Object& o, glm::dvec3 F) {
    const glm::dvec3 w = F - o.center;
    if (o.type == ObjectType::sphere) return glm::dot(w, w) < o.radius * o.radius;
    if (o.type == ObjectType::cylinder && !has_inner_face(o)) {  // a ring's or a cup's inside is lit
        const double along = glm::dot(w, o.axis);
        const glm::dvec3 off = w - along * o.axis;
        return std::abs(along) <= 0.5 * o.height && glm::dot(off, off) < o.radius * o.radius;
    }
    if (o.type == ObjectType::cone && !has_inner_face(o)) {  // a shade's inside is lit
        const double along = glm::dot(w, o.axis);
        const glm::dvec3 off = w - along * o.axis;
        const double r = o.radius + (o.radius1 - o.radius) * (along / o.height + 0.5);
        return std::abs(along) <= 0.5 * o.height && glm::dot(off, off) < r * r;
    }
    return false;
}

}  // namespace

double cylinder_faces_term(const Scene& scene, size_t k, const Light& light, Method method, glm::dvec3 F,
                           glm::dvec3 N, int* lit_paths) {
    // The outer face's term where the side has it and the light sees it, plus each inner path;
    // the inner paths' own wall blocks them where occlusion is on, the other objects each one. A
    // light with a size lights the inner face from its center (its caustic stays sharp).
    const Object& o = scene.objects[k];
    const glm::dvec3 L = light.position;
    const bool occlusion = scene.occlusion && method != Method::paper && scene.objects.size() > 1;
    double e = 0.0;
    int outer_lit = 0;
    if (o.side == Side::both && sees_outer_face(L, o.center, o.axis, o.radius)) {
        e = object_irradiance(o, light, method, F, N);
        if (occlusion && e > 0.0 && term_blocked(scene, k, L, F)) e = 0.0;
        outer_lit = e > 0.0;
    }
    const PathBlocked others = [&](glm::dvec3 S) { return occlusion && path_blocked(scene, k, L, S, F); };
    int paths = 0;
    // Fresnel's factor at each path's own angle of incidence, as the outer face's at its own.
    CylinderPathFactor fresnel;
    if (o.fresnel.kind != FresnelKind::none)
        fresnel = [&](const CylinderPath&, double cos_incidence) { return fresnel_factor(o.fresnel, cos_incidence); };
    e += cylinder_inner_irradiance_unblocked(F, N, L, light.intensity, o.center, o.axis, o.radius, o.height,
                                             o.reflectance, scene.occlusion && method != Method::paper, others, &paths,
                                             fresnel);
    if (lit_paths) *lit_paths = paths + outer_lit;
    return e;
}

double cone_faces_term(const Scene& scene, size_t k, const Light& light, Method method, glm::dvec3 F, glm::dvec3 N,
                       int* lit_paths) {
    // As cylinder_faces_term: the outer face's term where the side has it (0 where the light sees
    // no outer point), plus each inner path, blocked by its own wall and the other objects.
    const Object& o = scene.objects[k];
    const glm::dvec3 L = light.position;
    const bool occlusion = scene.occlusion && method != Method::paper && scene.objects.size() > 1;
    double e = 0.0;
    int outer_lit = 0;
    if (o.side == Side::both) {
        e = object_irradiance(o, light, method, F, N);
        if (occlusion && e > 0.0 && term_blocked(scene, k, L, F)) e = 0.0;
        outer_lit = e > 0.0;
    }
    const PathBlocked others = [&](glm::dvec3 S) { return occlusion && path_blocked(scene, k, L, S, F); };
    int paths = 0;
    // Fresnel's factor at each path's own angle of incidence, as the outer face's at its own.
    ConePathFactor fresnel;
    if (o.fresnel.kind != FresnelKind::none)
        fresnel = [&](const ConePath&, double cos_incidence) { return fresnel_factor(o.fresnel, cos_incidence); };
    e += cone_inner_irradiance_unblocked(F, N, L, light.intensity, o.center, o.axis, o.radius, o.radius1, o.height,
                                         o.reflectance, scene.occlusion && method != Method::paper, others, &paths,
                                         fresnel);
    if (lit_paths) *lit_paths = paths + outer_lit;
    return e;
}

namespace {

// E at F, how many light x object terms are nonzero there (the twin of
// srefl_floor_reflected_terms) and which: a change of either over a pixel marks an edge of some
// term. The count alone misses a pixel where one term's patch ends as another's begins (a point
// light's and a sized light's over one plate): the count stays 1 across the two edges, and the
// lattice's trapezoid took a step for a smooth field (9 % off at such a pixel,
// tests/unit/test_floor_map.cpp).
struct Terms {
    double E = 0.0;
    int lit = 0;
    std::uint64_t which = 0;  // the sum over the lit terms of a hash of each one's index
};

std::uint64_t term_hash(std::uint64_t index) {  // splitmix64's finalizer: distinct sums for distinct sets
    std::uint64_t z = index + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// pixel: the map's pixel size (0 off a map), which decides whether a rough term's blur is narrow.
Terms receiver_terms(const Scene& scene, Method method, glm::dvec3 F, glm::dvec3 N, bool floor_only, double pixel = 0.0) {
    Terms t;
    // docs/physics.md "Occlusion": the exact method drops a blocked term (a sized light is tested
    // from its center); the paper's additive model never does.
    const bool occlusion = scene.occlusion && method != Method::paper && scene.objects.size() > 1;
    std::uint64_t term = 0;
    for (const Light& light : scene.lights)
        for (size_t k = 0; k < scene.objects.size(); ++k, ++term) {
            const Object& o = scene.objects[k];
            // The host's one decision (reference/reach.hpp) is the floor's: a disc lit from above
            // lights no floor, but it does light a ceiling.
            if (floor_only && !reflects(light, o)) continue;
            if (o.roughness > 0.0 && method != Method::paper) {
                // A rough mirror (docs/physics.md "Rough mirrors"): the surface integral (and the
                // light sphere's, for a light with a size), each path tested for occlusion. Its tails reach everywhere; where its blur on the
                // floor (reflected rays spread by ~2 alpha: 2 alpha |F - center|) is narrower
                // than 2 pixels, the pixel's edge test takes the perfect mirror's lit set, so that
                // the blurred edge gets the fine grid. Wider, the lattice resolves it.
                const RoughBlockers blockers{occlusion ? &scene : nullptr, k};
                const double e =
                    rough_irradiance(o, light.position, light.intensity, F, N, kRoughNodes, blockers, light.radius);
                t.E += e;
                bool lit = e > 0.0;
                if (2.0 * o.roughness * glm::length(F - o.center) < 2.0 * pixel) {
                    Object perfect = o;
                    perfect.roughness = 0.0;
                    lit = object_irradiance(perfect, light, method, F, N) > 0.0;
                }
                t.lit += lit;
                if (lit) t.which += term_hash(term);
                continue;
            }
            double e = 0.0;
            std::uint64_t folds = 0;
            if ((o.type == ObjectType::cylinder || o.type == ObjectType::cone) && has_inner_face(o)) {
                int paths = 0;
                e = o.type == ObjectType::cone ? cone_faces_term(scene, k, light, method, F, N, &paths)
                                               : cylinder_faces_term(scene, k, light, method, F, N, &paths);
                folds = std::uint64_t(paths) << 40;
            } else {
                e = object_irradiance(o, light, method, F, N);
                if (occlusion && e > 0.0 && term_blocked(scene, k, light.position, F)) e = 0.0;
            }
            t.E += e;
            t.lit += e > 0.0;
            if (e > 0.0) t.which += term_hash(term + folds);
        }
    return t;
}

Terms floor_terms(const Scene& scene, Method method, glm::dvec3 F, double pixel = 0.0) {
    return receiver_terms(scene, method, F, {0.0, 1.0, 0.0}, true, pixel);
}

glm::dvec3 floor_point(const FloorGrid& grid, double u, double v) {
    const glm::dvec2 xz = grid.at(u, v);
    return {xz.x, 0.0, xz.y};
}

double pixel_size(const FloorGrid& grid) { return std::max(grid.dx(), grid.dz()); }

// The midpoint mean of E over a k x k grid of pixel (i, j).
double grid_mean(const Scene& scene, Method method, const FloorGrid& grid, int i, int j, int k) {
    double sum = 0.0;
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a)
            sum += floor_terms(scene, method, floor_point(grid, i + (a + 0.5) / k, j + (b + 0.5) / k), pixel_size(grid)).E;
    return sum / (k * k);
}

// A pixel that a fold of a concave face's caustic crosses (docs/physics.md "Concave faces"): E
// has a 1/sqrt singularity on the fold's lit side, which a midpoint grid converges to slowly (its
// 32 x 32 grid is 5-15 % off in such pixels, and the 5 x 5 lattice beside them). So the mean is taken row by row: Gauss-Legendre over
// the rows (kFoldRows), and along each row the places where the lit paths change (the folds, the
// rims' edges: a change of `which`, 64 samples then bisection) split it into pieces, each
// integrated after u = a + (b - a)(1 - cos(pi t))/2, whose du vanishes like the square root's
// pole grows at both ends, by Gauss-Legendre (kFoldNodes). A row that meets the fold twice within
// 1/64 of the pixel (near the fold's tangent point) merges the two.
constexpr int kFoldRows = 24, kFoldNodes = 16, kFoldSamples = 64;

double fold_mean(const Scene& scene, Method method, const FloorGrid& grid, int i, int j) {
    static const GaussLegendre rows = gauss_legendre(kFoldRows), nodes = gauss_legendre(kFoldNodes);
    double sum = 0.0;
    for (int r = 0; r < kFoldRows; ++r) {
        const double v = 0.5 * (rows.nodes[size_t(r)] + 1.0);
        auto at = [&](double u) { return floor_terms(scene, method, floor_point(grid, i + u, j + v)); };
        std::vector<double> cuts{0.0};
        Terms prev = at(0.0);
        for (int m = 1; m <= kFoldSamples; ++m) {
            const double u = double(m) / kFoldSamples;
            const Terms cur = at(u);
            if (cur.which != prev.which || cur.lit != prev.lit) {
                double a = double(m - 1) / kFoldSamples, b = u;
                for (int it = 0; it < 48; ++it) {
                    const double c = 0.5 * (a + b);
                    const Terms t = at(c);
                    (t.which == prev.which && t.lit == prev.lit ? a : b) = c;
                }
                cuts.push_back(0.5 * (a + b));
            }
            prev = cur;
        }
        cuts.push_back(1.0);
        double row = 0.0;
        for (size_t p = 0; p + 1 < cuts.size(); ++p) {
            const double a = cuts[p], b = cuts[p + 1];
            for (int n = 0; n < kFoldNodes; ++n) {
                const double t = 0.5 * (nodes.nodes[size_t(n)] + 1.0);
                const double u = a + (b - a) * 0.5 * (1.0 - std::cos(M_PI * t));
                const double du = (b - a) * 0.5 * M_PI * std::sin(M_PI * t) * 0.5;  // 0.5: t's [-1, 1] -> [0, 1]
                row += nodes.weights[size_t(n)] * du * at(u).E;
            }
        }
        sum += 0.5 * rows.weights[size_t(r)] * row;
    }
    return sum;
}

bool has_concave_face(const Scene& scene) {
    return std::any_of(scene.objects.begin(), scene.objects.end(),
                       [](const Object& o) {
                           return (o.type == ObjectType::cylinder || o.type == ObjectType::cone) && has_inner_face(o);
                       });
}

// The trapezoidal mean over the (k+1)^2 lattice u, v = a/k, b/k, and whether the lit terms (their
// count or which they are) vary over it.
struct LatticeMean {
    double mean;
    bool edge;
    bool steep;  // E varies by more than 2x over the lattice (a pixel beside a caustic's fold)
};

LatticeMean lattice_mean(const Scene& scene, Method method, const FloorGrid& grid, int i, int j, int k) {
    double sum = 0.0;
    int lo = 1 << 30, hi = -1;
    bool changes = false;
    std::uint64_t first = 0;
    double e_lo = INFINITY, e_hi = 0.0;
    for (int b = 0; b <= k; ++b)
        for (int a = 0; a <= k; ++a) {
            const Terms t = floor_terms(scene, method, floor_point(grid, i + double(a) / k, j + double(b) / k), pixel_size(grid));
            const double w = (a == 0 || a == k ? 0.5 : 1.0) * (b == 0 || b == k ? 0.5 : 1.0);
            sum += w * t.E;
            e_lo = std::min(e_lo, t.E), e_hi = std::max(e_hi, t.E);
            lo = std::min(lo, t.lit), hi = std::max(hi, t.lit);
            if (a == 0 && b == 0) first = t.which;
            changes = changes || t.which != first;
        }
    return {sum / (k * k), lo != hi || changes, e_hi > 2.0 * e_lo};
}

}  // namespace

double receiver_irradiance(const Scene& scene, Method method, glm::dvec3 F, glm::dvec3 N) {
    for (const Object& o : scene.objects)
        if (inside_object(o, F)) return 0.0;
    return receiver_terms(scene, method, F, N, false).E;
}

double floor_irradiance(const Scene& scene, Method method, glm::dvec3 F) { return floor_terms(scene, method, F).E; }

Image floor_map(const Scene& scene, Method method, const FloorGrid& grid) {
    Image image(grid.width, grid.height);
    const bool folds = has_concave_face(scene);
    auto rows = [&](int first, int step) {
        for (int j = first; j < grid.height; j += step)
            for (int i = 0; i < grid.width; ++i) {
                const LatticeMean m = lattice_mean(scene, method, grid, i, j, kBaseSubsamples);
                // Beside a fold the 1/sqrt tail is steep for the lattice's trapezoids too.
                image.at(i, j) = float(folds && (m.edge || m.steep) ? fold_mean(scene, method, grid, i, j)
                                       : m.edge                   ? grid_mean(scene, method, grid, i, j, kEdgeSubsamples)
                                                                  : m.mean);
            }
    };
    const int n = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
    std::vector<std::thread> workers;
    for (int t = 1; t < n; ++t) workers.emplace_back(rows, t, n);
    rows(0, n);
    for (auto& w : workers) w.join();
    return image;
}

}  // namespace srefl::ref
