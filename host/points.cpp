#include "points.hpp"
#include "constants.hpp"

#include "reference/circle.hpp"
#include "reference/polygon.hpp"
#include "reference/reach.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <optional>

namespace srefl {
namespace {

using json = nlohmann::json;

json vec(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

// Where the ray from `from` through `through` meets the floor, if it goes down.
std::optional<glm::dvec3> floor_hit(glm::dvec3 from, glm::dvec3 through) {
    const glm::dvec3 d = through - from;
    if (!(d.y < 0.0) || !(through.y >= 0.0)) return std::nullopt;
    return through + d * (through.y / -d.y);
}

// The penumbra of a horizontal disc's patch from a light of radius rho (docs/physics.md, "Lights
// with a size"), in the plane through the disc's axis: the virtual sphere (center L' at height
// H = 2d - yl, h = H - d above the disc) seen past the rim point (r, d) along the lines tangent to
// it, at alpha +- asin(rho/sqrt(r^2 + h^2)) from the vertical, alpha = atan(r/h). The line past the
// sphere's far side lands at the outer radius (E = 0 beyond), the near side's at the inner one
// (the umbra: the whole light is seen, E is the point formula). Exact for a light on the disc's
// axis; for an offset light the patch circle's radius r1 is the same and the penumbra's width
// changes by O(offset/h) (a sheared cone). outer is null where the far line does not come down.
json circle_penumbra(const Light& light, const Object& o) {
    const double d = o.center.y, h = d - light.position.y, r = o.radius;
    const double alpha = std::atan2(r, h), beta = std::asin(std::min(1.0, light.radius / std::hypot(r, h)));
    json p;
    p["inner"] = std::max(0.0, r + d * std::tan(alpha - beta));
    p["outer"] = alpha + beta < kPi / 2 ? json(r + d * std::tan(alpha + beta)) : json(nullptr);
    return p;
}

json circle_points(const Light& light, const Object& o) {
    json j;
    const glm::dvec3 Lv = ref::mirror_virtual_light(light.position, o.center, o.normal);
    j["virtual_light"] = vec(Lv);
    if (std::abs(o.normal.y) == 1.0) {
        const glm::dvec3 patch = ref::circle_patch_paper(light.position, o.center, o.radius);  // eq. 2-3
        j["center"] = json::array({patch.x, 0.0, patch.y});
        j["radius"] = patch.z;
        if (light.radius > 0.0 && patch.z > 0.0) j["penumbra"] = circle_penumbra(light, o);
    } else {
        // A tilted disc's patch is a conic, not a circle: give where its center's ray lands.
        const auto c = floor_hit(Lv, o.center);
        j["center"] = c ? vec(*c) : json(nullptr);
        j["radius"] = nullptr;
        j["note"] = "tilted disc: the patch is a conic section; center is the disc center's image";
    }
    return j;
}

json sphere_points(const Light& light, const Object& o) {
    json j;
    const ref::TangencyCircle t = ref::sphere_tangency(light.position, o.center, o.radius);
    j["tangency"] = {{"center", vec(t.center)}, {"radius", t.radius}, {"normal", vec(t.normal)}};
    j["virtual_light"] = vec(ref::sphere_virtual_light_paper(light.position, o.center, o.radius));
    const ref::SpherePatchPaper patch = ref::sphere_patch_paper(light.position, o.center, o.radius, 16);
    json points = json::array();
    for (const glm::dvec3& p : patch.boundary) points.push_back(vec(p));
    j["paper_patch"] = {{"bounded", patch.bounded}, {"center", vec(patch.center)}, {"points", points}};
    return j;
}

// The paper's characteristic points (contract "More mirrors"): the vertices' floor images from L'.
json polygon_points(const Light& light, const Object& o) {
    json j;
    const ref::PolygonPatch patch = ref::polygon_patch_paper(light.position, o.center, o.normal,
                                                             ref::polygon_vertices(o.vertices),
                                                             static_cast<int>(o.vertices.size()));
    json points = json::array();
    for (int i = 0; i < patch.count; ++i) points.push_back(vec(patch.points[i]));
    j["virtual_light"] = vec(patch.virtual_light);
    j["bounded"] = patch.bounded;
    j["patch"] = points;
    if (!patch.bounded)
        j["note"] = "unbounded patch: some reflected ray never comes down; the paper method uses the exact test";
    return j;
}

// The paper has no construction for a cylinder (contract): both methods use the exact reflection,
// which needs nothing computed per frame; give the geometry it uses.
json cylinder_points(const Light& light, const Object& o) {
    json j;
    const glm::dvec3 d = light.position - o.center;
    const double along = glm::dot(d, o.axis);
    j["method"] = "exact";
    j["paper_method"] = "exact (the paper has no construction for a cylinder)";
    j["light_axial"] = along;
    j["light_distance_from_axis"] = glm::length(d - along * o.axis);
    j["ends"] = json::array({vec(o.center - 0.5 * o.height * o.axis), vec(o.center + 0.5 * o.height * o.axis)});
    if (has_inner_face(o)) {
        // docs/physics.md "Concave faces": every root of the in-plane law of reflection, summed;
        // its caustic makes no bounded patch the floor pass could cull to.
        j["side"] = o.side == Side::inner ? "inner" : "both";
        j["concave"] = "every reflection point per floor point (up to 4 on the inner face), their contributions "
                       "summed; infinite on the caustic, finite pixel means";
        j["bounded"] = false;
    }
    return j;
}

// A cone, as a cylinder: the exact reflection under both methods; the geometry it uses, with
// each end's radius and the half-angle beta (tan beta = (r1 - r0)/h).
json cone_points(const Light& light, const Object& o) {
    json j = cylinder_points(light, o);
    j["paper_method"] = "exact (the paper has no construction for a cone)";
    j["radii"] = json::array({o.radius, o.radius1});
    j["half_angle_deg"] = std::atan2(o.radius1 - o.radius, o.height) * 180.0 / M_PI;
    if (has_inner_face(o))
        j["concave"] = "every reflection point per floor point (each face's roots of the generator's residual), their "
                       "contributions summed; infinite on the caustic, finite pixel means";
    return j;
}

json object_points(const Light& light, const Object& o) {
    const ref::Reach reach = ref::reflection_reach(light, o);
    json j = o.type == ObjectType::circle    ? circle_points(light, o)
             : o.type == ObjectType::sphere  ? sphere_points(light, o)
             : o.type == ObjectType::polygon ? polygon_points(light, o)
             : o.type == ObjectType::cone    ? cone_points(light, o)
                                             : cylinder_points(light, o);
    j["reflects"] = reach.reflects;
    if (o.roughness > 0.0) {
        // docs/physics.md "Rough mirrors": the GGX lobe's tails reach past every edge.
        j["roughness"] = o.roughness;
        j["rough"] = "the patch and bounds above are the perfect mirror's (what the paper method draws); under the "
                     "exact method this rough mirror's light is not bounded: it has no edge and reaches past them";
    }
    if (!reach.reflects) {
        // Only what is drawn (issue 16): an object that does not reflect has no patch on the
        // floor, whatever its kind; its mirror geometry (virtual light, tangency) stays.
        for (const char* patch : {"center", "radius", "note", "paper_patch", "patch", "bounded"}) j.erase(patch);
        j["reason"] = reach.reason;
    }
    return j;
}

}  // namespace

nlohmann::json points_json(const Scene& scene) {
    json objects = json::array();
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        // The first light's points at the top level; every light's under "per_light" when many.
        json entry = object_points(scene.lights.front(), o);
        entry["index"] = i;
        entry["type"] = to_string(o.type);
        if (scene.lights.size() > 1) {
            json per_light = json::array();
            for (const Light& light : scene.lights) per_light.push_back(object_points(light, o));
            entry["per_light"] = per_light;
        }
        objects.push_back(entry);
    }
    return objects;
}

}  // namespace srefl
