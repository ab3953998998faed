// The scene: what a scene file describes (docs/usage.md, "Scene file").
// y is up, the floor is the plane y = 0. Lengths in scene units, intensity in W/sr.
#pragma once
#include <glm/vec3.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl {

struct Light {
    glm::dvec3 position{0.0, 1.0, 0.0};
    double intensity = 1.0;  // isotropic radiant intensity I
    double radius = 0.0;     // rho: a sphere of radiance I/(pi rho^2); 0 is a point (docs/physics.md, "Lights with a size")
};

enum class ObjectType { circle, sphere, polygon, cylinder };

struct Object {
    ObjectType type = ObjectType::circle;
    glm::dvec3 center{0.0, 2.0, 0.0};  // P for a circle, C for a sphere
    double radius = 0.5;
    double reflectance = 1.0;           // R in [0, 1]
    glm::dvec3 normal{0.0, -1.0, 0.0};  // circles only; unit length after loading
    // Polygons (docs/physics.md "Polygon"): the vertices in order, 3 to 16, coplanar and convex.
    // After loading, center is their centroid (the mean vertex), normal the plane's unit normal
    // for which they run counter-clockwise, and radius the largest vertex distance from center
    // (a bounding radius, for the photon tracer's cone and culling).
    std::vector<glm::dvec3> vertices;
    // Cylinders (docs/physics.md "Cylinder"): the outer side surface around the unit axis through
    // center, radius `radius`, reaching height/2 to either side of center along the axis.
    glm::dvec3 axis{0.0, 1.0, 0.0};
    double height = 1.0;
};

struct Camera {
    glm::dvec3 position{0.0, 4.0, 8.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    double fov_deg = 45.0;
};

struct Scene {
    std::vector<Light> lights;
    std::vector<Object> objects;
    double floor_albedo = 0.8;
    Camera camera;
    // Objects block each other's reflected light in the exact method (docs/physics.md
    // "Occlusion"); false: every term is added as if the others were not there.
    bool occlusion = true;
};

// Bad scene input. what() is "FIELD: what is wrong", e.g. "objects[1].radius: must be > 0".
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parses and validates a scene's JSON text; throws SceneError on any violation of the contract.
Scene parse_scene(const std::string& json_text);
// Reads the file, then parse_scene; a missing or unreadable file is a SceneError too.
Scene load_scene(const std::string& path);

const char* to_string(ObjectType type);

// The distance from point L to the nearest point of object o (0 on it, negative inside a sphere).
// A light of radius rho meets o iff this is < rho (a sphere: |L - C| - r, i.e. |L - C| < r + rho;
// touching is allowed; a disc: the distance to the disc's nearest point, the foot of L on its plane
// clamped to the rim). Other shapes add their own nearest-point distance here and nothing else.
double light_object_distance(glm::dvec3 L, const Object& o);

}  // namespace srefl
