#include "reference/floor_map.hpp"

#include "reference/circle.hpp"
#include "reference/sphere.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace srefl::ref {
namespace {

double object_irradiance(const Object& o, const Light& light, Method method, glm::dvec3 F) {
    const glm::dvec3 L = light.position;
    const double I = light.intensity;
    if (o.type == ObjectType::circle) {
        // The paper's closed form exists for horizontal discs only; tilted ones are exact.
        const bool horizontal = std::abs(o.normal.y) == 1.0;
        return method == Method::paper && horizontal
                   ? circle_irradiance_paper(F, L, I, o.center, o.normal, o.radius, o.reflectance)
                   : circle_irradiance_exact(F, L, I, o.center, o.normal, o.radius, o.reflectance);
    }
    return method == Method::paper ? sphere_irradiance_paper(F, L, I, o.center, o.radius, o.reflectance)
                                   : sphere_irradiance_exact(F, L, I, o.center, o.radius, o.reflectance);
}

struct GridMean {
    double mean;
    int lit;
};

GridMean grid_mean(const Scene& scene, Method method, const FloorGrid& grid, int i, int j, int k) {
    double sum = 0.0;
    int lit = 0;
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) {
            const glm::dvec2 xz = grid.at(i + (a + 0.5) / k, j + (b + 0.5) / k);
            const double E = floor_irradiance(scene, method, {xz.x, 0.0, xz.y});
            sum += E;
            lit += E > 0.0;
        }
    return {sum / (k * k), lit};
}

// The trapezoidal mean over the (k+1)^2 lattice u, v = a/k, b/k, a, b = 0..k.
GridMean lattice_mean(const Scene& scene, Method method, const FloorGrid& grid, int i, int j, int k) {
    double sum = 0.0;
    int lit = 0;
    for (int b = 0; b <= k; ++b)
        for (int a = 0; a <= k; ++a) {
            const glm::dvec2 xz = grid.at(i + double(a) / k, j + double(b) / k);
            const double E = floor_irradiance(scene, method, {xz.x, 0.0, xz.y});
            const double w = (a == 0 || a == k ? 0.5 : 1.0) * (b == 0 || b == k ? 0.5 : 1.0);
            sum += w * E;
            lit += E > 0.0;
        }
    return {sum / (k * k), lit};
}

}  // namespace

double floor_irradiance(const Scene& scene, Method method, glm::dvec3 F) {
    double E = 0.0;
    for (const Light& light : scene.lights)
        for (const Object& o : scene.objects) E += object_irradiance(o, light, method, F);
    return E;
}

Image floor_map(const Scene& scene, Method method, const FloorGrid& grid) {
    Image image(grid.width, grid.height);
    auto rows = [&](int first, int step) {
        for (int j = first; j < grid.height; j += step)
            for (int i = 0; i < grid.width; ++i) {
                GridMean m = lattice_mean(scene, method, grid, i, j, kBaseSubsamples);
                if (m.lit > 0 && m.lit < (kBaseSubsamples + 1) * (kBaseSubsamples + 1))
                    m = grid_mean(scene, method, grid, i, j, kEdgeSubsamples);
                image.at(i, j) = static_cast<float>(m.mean);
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
