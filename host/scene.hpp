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
    // Its intensity in channel c is intensity * color[c] (docs/physics.md, "Colour"); the grey
    // pipeline reads intensity only (colour/channel_scenes.hpp puts a channel's product there).
    glm::dvec3 color{1.0, 1.0, 1.0};
};

enum class ObjectType { circle, sphere, polygon, cylinder, cone };

// Which face of a cylinder mirrors (docs/physics.md "Concave faces"): the convex outer face, the
// concave inner one (a ring, a cup), or both. Discs, polygons and spheres have no `side`.
enum class Side { outer, inner, both };

// The reflectance's dependence on the angle of incidence theta (docs/physics.md, "Fresnel"):
// none (the constant reflectance), Schlick's R0 + (1 - R0)(1 - cos)^5, or the unpolarized
// Fresnel reflectance of the complex index n + ik seen from air.
enum class FresnelKind { none, schlick, complex };
struct Fresnel {
    FresnelKind kind = FresnelKind::none;
    double r0 = 0.0;  // Schlick's R(0)
    double n = 1.0;   // the complex index n + ik: n > 0, k >= 0
    double k = 0.0;
};

// An object's optical values per channel (r, g, b) as the scene gave them, a number repeated
// three times; colour/channel_scenes.hpp puts channel c into Object::reflectance and ::fresnel.
struct ObjectChannels {
    glm::dvec3 reflectance{1.0};
    glm::dvec3 r0{0.0}, n{1.0}, k{0.0};
};

struct Object {
    ObjectType type = ObjectType::circle;
    glm::dvec3 center{0.0, 2.0, 0.0};  // P for a circle, C for a sphere
    double radius = 0.5;
    // R in [0, 1], the constant factor of every formula; with Fresnel the term is also scaled by
    // F(theta) (with Schlick's, R is 1 and the scene's reflectance is Fresnel's r0).
    double reflectance = 1.0;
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
    // alpha in [0, 0.5]: GGX width of a rough (microfacet) mirror (docs/physics.md "Rough
    // mirrors"); 0 is the perfect mirror.
    double roughness = 0.0;
    Side side = Side::outer;
    // Cones (docs/physics.md "Cones"): the outer side surface of a frustum about axis and height
    // as a cylinder's, radius r0 = `radius` at center - axis height/2 and r1 = `radius1` at
    // center + axis height/2.
    double radius1 = 0.0;
    Fresnel fresnel;          // none: the constant reflectance
    ObjectChannels channels;  // the optical values per channel (colour/channel_scenes.hpp)
};

// Whether the object's inner (concave) face mirrors: a floor point may then see several
// reflection points of it, and the light may stand inside it.
inline bool has_inner_face(const Object& o) { return o.side != Side::outer; }

struct Camera {
    glm::dvec3 position{0.0, 4.0, 8.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    double fov_deg = 45.0;
};

struct Scene {
    std::vector<Light> lights;
    std::vector<Object> objects;
    double floor_albedo = 0.8;
    glm::dvec3 floor_albedo_rgb{0.8};
    // Something has three channels (a light's color, a reflectance, a Fresnel index, the floor's
    // albedo): every output is then RGB (docs/usage.md, "Colour"); false: grey, today's outputs.
    bool colour = false;
    Camera camera;
    // Objects block each other's reflected light in the exact method (docs/physics.md
    // "Occlusion"); false: every term is added as if the others were not there.
    bool occlusion = true;
    // The radiance [W/(sr m^2)] per channel a camera ray meets where it hits nothing, and at a
    // third mirror (docs/physics.md "The camera's view"); `render` and `view` only.
    glm::dvec3 environment{0.0, 0.0, 0.0};
};

// Bad scene input. what() is "FIELD: what is wrong", e.g. "objects[1].radius: must be > 0".
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The ranges srefl supports (docs/usage.md, "Limits"); past them, exit 2 naming the field.
// Lengths: |coordinate| and radius <= kSceneMaxLength, so squared and fourth-power lengths stay
// far inside double and float32 range. Intensity (W/sr) <= kSceneMaxIntensity, so the irradiance
// of a valid scene fits a float32 map. A scene file: at most kSceneMaxBytes.
constexpr double kSceneMaxLength = 1e7;
constexpr double kSceneMaxIntensity = 1e12;
// The peak reflected irradiance of a light x object pair (W/m2, a bound from the geometry, any
// kind, any light size: scene.cpp peak_irradiance), far inside float32's 3.4e38.
constexpr double kSceneMaxIrradiance = 1e30;
constexpr size_t kSceneMaxBytes = 16u << 20;

const char* to_string(ObjectType type);

// The largest roughness srefl accepts (docs/physics.md "Rough mirrors").
constexpr double kSceneMaxRoughness = 0.5;
// Whether some object of the scene is a rough mirror (roughness > 0).
bool has_rough_objects(const Scene& scene);

// The distance from point L to the nearest point of object o (0 on it, negative inside a sphere).
// A light of radius rho meets o iff this is < rho (a sphere: |L - C| - r, i.e. |L - C| < r + rho;
// touching is allowed; a disc: the distance to the disc's nearest point, the foot of L on its plane
// clamped to the rim). Other shapes add their own nearest-point distance here and nothing else.
double light_object_distance(glm::dvec3 L, const Object& o);

}  // namespace srefl
