#include "draw/shadow_pairs.hpp"

#include "draw/occlusion_pairs.hpp"

namespace srefl {

bool blocker_may_shadow_floor(const Light& light, const Object& blocker, double x0, double z0, double x1, double z1) {
    // The points (1 - t) X + t F, X in the light's ball (L, rho), F in the rectangle: the floor fan
    // of a mirror's paths, with the light's sphere as the mirror.
    return ball_meets_floor_fan(blocker.center, bounding_radius(blocker), light.position, light.radius, x0, z0, x1, z1);
}

bool scene_may_shadow_floor(const Scene& scene, double x0, double z0, double x1, double z1) {
    for (const Light& light : scene.lights)
        for (const Object& o : scene.objects)
            if (light.intensity > 0.0 && blocker_may_shadow_floor(light, o, x0, z0, x1, z1)) return true;
    return false;
}

}  // namespace srefl
