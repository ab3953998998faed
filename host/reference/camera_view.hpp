// The camera's view traced in double precision (docs/physics.md "The camera's view"): what
// `srefl render -o OUT.pfm` must show. A pinhole camera, K x K rays a pixel averaged; each ray
// meets the floor (albedo/pi times the direct irradiance with the objects' shadows plus the
// reflected irradiance of floor_map.hpp), a light sphere (its radiance), a mirror (the reflected
// ray's radiance times the reflectance, at most 2 reflections), or the environment. GL-free.
#pragma once
#include "method.hpp"
#include "scene.hpp"

#include <glm/vec3.hpp>
#include <vector>

namespace srefl::ref {

// The camera's frame: forward towards the target, right = forward x +y normalized (a camera
// looking straight up or down, where that cross product vanishes, takes +x), up = right x forward.
struct CameraFrame {
    glm::dvec3 eye, right, up, forward;
    double tan_half_fov = 1.0;  // tan(fov_deg/2): the vertical half-extent at unit distance
    double aspect = 1.0;        // width/height (square pixels)
    // The unit direction through window point (x, y): x in [0, width] from the left, y in
    // [0, height] from the top (pixel (i, j) covers [i, i + 1] x [j, j + 1]).
    glm::dvec3 direction(double x, double y, int width, int height) const;
};
CameraFrame camera_frame(const Camera& camera, int width, int height);

// The largest number of reflections a ray takes (contract: at most 2 in all); at the next
// mirror it takes the environment times the reflectances so far.
constexpr int kViewMaxReflections = 2;

// Direct irradiance [W/m^2] at floor point F (y = 0) from every light above the floor, the
// objects' shadows always on (the lights block nothing): a point light I cos(theta)/d^2 where no
// object meets the segment F -> L; a light of radius rho: Le times the integral of cos(theta) over
// the directions of its sphere that no object blocks, = the point formula (exact for a sphere
// wholly above the plane) times the cosine-weighted visible fraction, which a stratified
// kShadowDirections^2 rule over the light's cone takes where some object's bounding sphere
// meets that cone (elsewhere it is 1).
constexpr int kShadowDirections = 32;
double view_direct_irradiance(const Scene& scene, glm::dvec3 F);

// The radiance [W/(sr m^2)] per channel along the ray from o in the unit direction d (channels
// equal for a grey scene). Method: the floor's reflected irradiance (floor_irradiance; splat is
// evaluated as exact).
glm::dvec3 view_ray_radiance(const Scene& scene, Method method, glm::dvec3 o, glm::dvec3 d);

// The index in scene.objects of the object the ray from o along d meets first (its mirror face or
// not), -1 where it meets the floor, a light sphere or nothing first: which mirror a pixel shows.
int view_first_object(const Scene& scene, glm::dvec3 o, glm::dvec3 d);

// The camera's view, width x height, rows top-first, 3 floats a pixel (linear RGB radiance): each
// pixel the mean over K x K rays at the centers of a K x K grid of its sub-squares (both cores).
std::vector<float> view_reference(const Scene& scene, Method method, int width, int height, int K);

}  // namespace srefl::ref
