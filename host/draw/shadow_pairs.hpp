// Which objects can shadow a light's direct light on a part of the floor (docs/physics.md
// "Occlusion"), decided on the host before composing the camera view's floor shader, so that a
// scene where no object can stands between a light and the visible floor compiles none of the
// shadow code (FloorVariant::direct_shadows). GL-free.
#pragma once
#include "scene.hpp"

namespace srefl {

// Whether `blocker` can meet a segment from the light (any point of its sphere, radius rho) to a
// floor point in [x0, x1] x [z0, z1]. Conservative (false only where it cannot): the fan from the
// ball (L, rho) to the rectangle against the blocker's bounding ball (bounding_radius), as
// blocker_may_meet_term's floor fan (draw/occlusion_pairs.hpp) with the light's sphere as the mirror.
bool blocker_may_shadow_floor(const Light& light, const Object& blocker, double x0, double z0, double x1, double z1);

// Some (light, object) pair of the scene may shadow that rectangle; false without objects or lights.
bool scene_may_shadow_floor(const Scene& scene, double x0, double z0, double x1, double z1);

}  // namespace srefl
