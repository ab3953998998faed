#include "stability/filtered_map.hpp"

#include "reference/cone.hpp"
#include "reference/cylinder.hpp"
#include "reference/filtered_edge.hpp"
#include "reference/occlusion.hpp"
#include "reference/polygon.hpp"
#include "reference/reach.hpp"
#include "reference/sphere.hpp"

#include <thread>
#include <vector>

namespace srefl::stability {
namespace {

double filtered_term(const Object& o, const Light& light, Method method, glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy) {
    const glm::dvec3 L = light.position, N{0.0, 1.0, 0.0};
    const double I = light.intensity, rho = light.radius;
    switch (o.type) {
        case ObjectType::circle:
            return ref::circle_irradiance_filtered(F, N, Fx, Fy, L, I, rho, o.center, o.normal, o.radius, o.reflectance);
        case ObjectType::polygon:
            return ref::polygon_irradiance_filtered(F, N, Fx, Fy, L, I, rho, o.center, o.normal,
                                                    ref::polygon_vertices(o.vertices), int(o.vertices.size()),
                                                    o.reflectance);
        case ObjectType::sphere:
            return method == Method::paper
                       ? ref::sphere_irradiance_paper_filtered(F, Fx, Fy, L, I, 0.0, o.center, o.radius, o.reflectance)
                       : ref::sphere_irradiance_exact(F, L, I, o.center, o.radius, o.reflectance);
        case ObjectType::cylinder:  // a light with a size: the shader's sized form, as the floor shader
            return rho > 0.0 ? ref::cylinder_irradiance_sized(F, N, L, I, rho, o.center, o.axis, o.radius, o.height,
                                                              o.reflectance)
                             : ref::cylinder_irradiance_exact(F, L, I, o.center, o.axis, o.radius, o.height, o.reflectance);
        case ObjectType::cone:  // the centre path's point formula, as the reference
            return ref::cone_irradiance_exact(F, L, I, o.center, o.axis, o.radius, o.radius1, o.height, o.reflectance);
    }
    return 0.0;
}

}  // namespace

double filtered_irradiance(const Scene& scene, Method method, glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy) {
    const bool occlusion = scene.occlusion && method != Method::paper && scene.objects.size() > 1;
    double E = 0.0;
    for (const Light& light : scene.lights)
        for (size_t k = 0; k < scene.objects.size(); ++k) {
            const Object& o = scene.objects[k];
            if (!ref::reflects(light, o)) continue;
            const double e = filtered_term(o, light, method, F, Fx, Fy);
            if (e > 0.0 && !(occlusion && ref::term_blocked(scene, k, light.position, F))) E += e;
        }
    return E;
}

Image filtered_map(const Scene& scene, Method method, const FloorGrid& grid) {
    Image map(grid.width, grid.height);
    const glm::dvec3 Fx{grid.dx(), 0.0, 0.0}, Fy{0.0, 0.0, grid.dz()};
    auto rows = [&](int first, int step) {
        for (int j = first; j < grid.height; j += step)
            for (int i = 0; i < grid.width; ++i) {
                const glm::dvec2 xz = grid.at(i + 0.5, j + 0.5);
                map.at(i, j) = float(filtered_irradiance(scene, method, {xz.x, 0.0, xz.y}, Fx, Fy));
            }
    };
    std::thread other(rows, 1, 2);
    rows(0, 2);
    other.join();
    return map;
}

}  // namespace srefl::stability
