#include "scene_file.hpp"
#include "constants.hpp"

#include "polygon_pack.hpp"
#include "shader_interface.hpp"
#include "io/printable.hpp"
#include "reference/reach.hpp"

#include <nlohmann/json.hpp>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace srefl {
namespace {

using json = nlohmann::json;

// Keys and values quoted from the input are escaped here: the message stays one printable line.
[[noreturn]] void fail(const std::string& field, const std::string& what) {
    throw SceneError(printable(field + ": " + what));
}

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

void allow_only(const json& j, const std::string& field, std::initializer_list<const char*> keys) {
    if (!j.is_object()) fail(field, "must be an object");
    for (const auto& item : j.items()) {
        bool known = false;
        for (const char* k : keys) known = known || item.key() == k;
        if (!known) fail(field.empty() ? shortened(item.key()) : field + "." + shortened(item.key()), "unknown key");
    }
}

// Stands in for a number too large for a double (see parse_json), so the field can be named.
const char* kNonFinite = "srefl: non-finite number";

double number(const json& j, const std::string& field) {
    if (j.is_string() && j.get<std::string>() == kNonFinite) fail(field, "must be finite");
    if (!j.is_number()) fail(field, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "must be finite");
    return v;
}

// A number within the range srefl supports (docs/usage.md, "Limits"): |v| <= limit.
double bounded(const json& j, const std::string& field, double limit) {
    const double v = number(j, field);
    if (!(std::abs(v) <= limit)) fail(field, "must be in [-" + fmt(limit) + ", " + fmt(limit) + "], is " + fmt(v));
    return v;
}

// A position (every coordinate within kSceneMaxLength) or, with limit = infinity, a direction.
glm::dvec3 vec3(const json& j, const std::string& field, double limit = kSceneMaxLength) {
    if (!j.is_array() || j.size() != 3) fail(field, "must be an array of 3 numbers");
    if (!std::isfinite(limit))
        return {number(j[0], field + "[0]"), number(j[1], field + "[1]"), number(j[2], field + "[2]")};
    return {bounded(j[0], field + "[0]", limit), bounded(j[1], field + "[1]", limit), bounded(j[2], field + "[2]", limit)};
}

// A unit vector from a non-zero vec3: scaled by its largest component first, so a tiny one
// (1e-300, or a denormal) neither underflows to a zero length nor a huge one overflows.
glm::dvec3 unit_vector(const json& j, const std::string& field, double limit = kSceneMaxLength) {
    const glm::dvec3 v = vec3(j, field, limit);
    const double big = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(big > 0.0)) fail(field, "must not be zero");
    return glm::normalize(v / big);
}

const json& required(const json& j, const char* key, const std::string& field) {
    if (!j.contains(key)) fail(field.empty() ? key : field + "." + key, "missing");
    return j.at(key);
}

// A number or [r, g, b] (colour becomes true), each in [lo, hi]; a number is repeated.
glm::dvec3 channel_values(const json& j, const std::string& field, double lo, double hi, bool& colour) {
    const auto one = [&](const json& v, const std::string& f) {
        const double x = number(v, f);
        if (!(x >= lo && x <= hi)) fail(f, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], is " + fmt(x));
        return x;
    };
    if (j.is_array()) {
        if (j.size() != 3) fail(field, "must be a number or an array of 3 numbers [r, g, b]");
        colour = true;
        return {one(j[0], field + "[0]"), one(j[1], field + "[1]"), one(j[2], field + "[2]")};
    }
    if (!j.is_number() && !j.is_string()) fail(field, "must be a number or an array of 3 numbers [r, g, b]");
    return glm::dvec3(one(j, field));
}

// The largest Fresnel index n or k srefl takes: (n^2 + k^2)^2 stays far inside float32's range
// in the shader's formula (glsl/lib/fresnel_complex.glsl).
constexpr double kMaxFresnelIndex = 1e6;

// reflectance (a number or [r, g, b] in [0, 1], default 1) and fresnel (docs/usage.md, "Fresnel").
void parse_optics(const json& j, const std::string& field, Object& o, bool& colour) {
    o.channels.reflectance =
        j.contains("reflectance") ? channel_values(j["reflectance"], field + ".reflectance", 0.0, 1.0, colour) : glm::dvec3(1.0);
    if (j.contains("fresnel")) {
        const json& f = j["fresnel"];
        const std::string ff = field + ".fresnel";
        if (f.is_string()) {
            if (f.get<std::string>() != "schlick")
                fail(ff, "must be \"schlick\" or {\"ior\": n, \"k\": k}, not \"" + shortened(f.get<std::string>()) + "\"");
            // Schlick's R0 is the reflectance; the constant factor is then 1.
            o.fresnel.kind = FresnelKind::schlick;
            o.channels.r0 = o.channels.reflectance;
            o.channels.reflectance = glm::dvec3(1.0);
        } else if (f.is_object()) {
            allow_only(f, ff, {"ior", "k"});
            o.fresnel.kind = FresnelKind::complex;
            o.channels.n = channel_values(required(f, "ior", ff), ff + ".ior", 0.0, kMaxFresnelIndex, colour);
            for (int c = 0; c < 3; ++c)
                if (!(o.channels.n[c] > 0.0)) fail(ff + ".ior", "must be > 0");
            if (f.contains("k")) o.channels.k = channel_values(f["k"], ff + ".k", 0.0, kMaxFresnelIndex, colour);
        } else {
            fail(ff, "must be \"schlick\" or {\"ior\": n, \"k\": k}");
        }
    }
    // The grey pipeline's values: channel 0 (a grey scene's three are equal; a colour scene is
    // split into its channels before any of them is read, colour/channel_scenes.hpp).
    o.reflectance = o.channels.reflectance[0];
    o.fresnel.r0 = o.channels.r0[0], o.fresnel.n = o.channels.n[0], o.fresnel.k = o.channels.k[0];
}

Light parse_light(const json& j, const std::string& field, bool& colour) {
    allow_only(j, field, {"position", "intensity", "radius", "color"});
    Light light;
    light.position = vec3(required(j, "position", field), field + ".position");
    if (j.contains("intensity")) {
        light.intensity = number(j["intensity"], field + ".intensity");
        if (!(light.intensity >= 0.0 && light.intensity <= kSceneMaxIntensity))
            fail(field + ".intensity", "must be in [0, " + fmt(kSceneMaxIntensity) + "], is " + fmt(light.intensity));
    }
    if (j.contains("radius")) {
        light.radius = number(j["radius"], field + ".radius");
        if (light.radius < 0.0) fail(field + ".radius", "must be >= 0, is " + fmt(light.radius));
    }
    if (j.contains("color")) {
        const json& c = j["color"];
        if (!c.is_array() || c.size() != 3) fail(field + ".color", "must be an array of 3 numbers [r, g, b]");
        light.color = vec3(c, field + ".color", INFINITY);
        for (int i = 0; i < 3; ++i)
            if (!(light.color[i] >= 0.0)) fail(field + ".color[" + std::to_string(i) + "]", "must be >= 0, is " + fmt(light.color[i]));
        const double most = std::max({light.color.x, light.color.y, light.color.z});
        if (!(most > 0.0)) fail(field + ".color", "must not be all 0");
        if (!(light.intensity * most <= kSceneMaxIntensity))
            fail(field + ".color", "intensity x color must be <= " + fmt(kSceneMaxIntensity) + ", is " + fmt(light.intensity * most));
        colour = true;
    }
    return light;
}

Object parse_polygon(const json& j, const std::string& field, bool& colour);
Object parse_cylinder(const json& j, const std::string& field, bool& colour);
Object parse_cone(const json& j, const std::string& field, bool& colour);

Object parse_object(const json& j, const std::string& field, bool& colour) {
    if (!j.is_object()) fail(field, "must be an object");
    const json& type = required(j, "type", field);
    if (!type.is_string()) fail(field + ".type", "must be \"circle\", \"sphere\", \"polygon\", \"cylinder\" or \"cone\"");
    if (type != "cylinder" && type != "cone" && j.contains("side"))
        fail(field + ".side", "only cylinders and cones have a side (an outer and an inner face)");
    if (type == "polygon") return parse_polygon(j, field, colour);
    if (type == "cylinder") return parse_cylinder(j, field, colour);
    if (type == "cone") return parse_cone(j, field, colour);
    Object o;
    if (type == "circle") {
        o.type = ObjectType::circle;
        allow_only(j, field, {"type", "center", "radius", "reflectance", "normal", "roughness", "fresnel"});
    } else if (type == "sphere") {
        o.type = ObjectType::sphere;
        if (j.contains("normal")) fail(field + ".normal", "only circles have a normal");
        allow_only(j, field, {"type", "center", "radius", "reflectance", "roughness", "fresnel"});
    } else {
        fail(field + ".type", "must be \"circle\", \"sphere\", \"polygon\", \"cylinder\" or \"cone\", not \"" + shortened(type.get<std::string>()) + "\"");
    }
    o.center = vec3(required(j, "center", field), field + ".center");
    o.radius = number(required(j, "radius", field), field + ".radius");
    if (!(o.radius > 0.0)) fail(field + ".radius", "must be > 0, is " + fmt(o.radius));
    if (!(o.radius <= kSceneMaxLength)) fail(field + ".radius", "must be <= " + fmt(kSceneMaxLength) + ", is " + fmt(o.radius));
    parse_optics(j, field, o, colour);
    if (j.contains("normal")) {
        o.normal = unit_vector(j["normal"], field + ".normal", INFINITY);  // any finite length
    }
    return o;
}

// roughness: optional, in [0, kSceneMaxRoughness] (default 0, a perfect mirror).
double parse_roughness(const json& j, const std::string& field) {
    if (!j.contains("roughness")) return 0.0;
    const double a = number(j["roughness"], field + ".roughness");
    if (!(a >= 0.0 && a <= kSceneMaxRoughness))
        fail(field + ".roughness", "must be in [0, " + fmt(kSceneMaxRoughness) + "], is " + fmt(a));
    return a;
}

// A flat convex polygon (docs/usage.md "More mirrors"). The tolerances are relative to its size
// (the largest vertex distance from the centroid): a vertex off the plane by more than 1e-6 of it,
// or closer than 1e-6 of it to another vertex (repeated) or to the line through its neighbours
// (collinear), is an error; so is an outline that turns both ways or winds more than once.
Object parse_polygon(const json& j, const std::string& field, bool& colour) {
    allow_only(j, field, {"type", "vertices", "reflectance", "roughness", "fresnel"});
    const std::string vfield = field + ".vertices";
    const json& list = required(j, "vertices", field);
    if (!list.is_array() || list.size() < 3 || list.size() > 16)
        fail(vfield, "must be an array of 3 to 16 vertices");
    Object o;
    o.type = ObjectType::polygon;
    for (size_t i = 0; i < list.size(); ++i) o.vertices.push_back(vec3(list[i], vfield + "[" + std::to_string(i) + "]"));
    const size_t n = o.vertices.size();
    const PolygonPlane plane = polygon_plane(o.vertices);
    const glm::dvec3 c = plane.centroid;
    double size = 0.0;
    for (const glm::dvec3& v : o.vertices) size = std::max(size, glm::length(v - c));
    if (!(size > 0.0) || !std::isfinite(size)) fail(vfield, "the vertices are all the same point");
    const double tol = 1e-6 * size;
    for (size_t i = 0; i < n; ++i)
        for (size_t k = i + 1; k < n; ++k)
            if (glm::length(o.vertices[i] - o.vertices[k]) <= tol)
                fail(vfield, "vertices " + std::to_string(i) + " and " + std::to_string(k) + " are repeated");
    // Newell's normal: twice the area vector, exact for a planar outline, robust for a near one.
    const glm::dvec3 area = plane.area;
    const double area_len = glm::length(area);
    if (!(area_len > tol * size)) fail(vfield, "the vertices are collinear");
    const glm::dvec3 normal = area / area_len;
    for (size_t i = 0; i < n; ++i) {
        const double off = std::abs(glm::dot(o.vertices[i] - c, normal));
        if (off > tol) fail(vfield, "vertex " + std::to_string(i) + " is off the polygon's plane by " + fmt(off));
    }
    double turning = 0.0;
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3 prev = o.vertices[(i + n - 1) % n], v = o.vertices[i], next = o.vertices[(i + 1) % n];
        const glm::dvec3 e0 = v - prev, e1 = next - v;
        const double turn = glm::dot(glm::cross(e0, e1), normal);  // > 0: a left turn about normal
        // Distance of v from the line prev-next: |(v - prev) x (next - prev)| / |next - prev|.
        const double dist = std::abs(turn) / glm::length(next - prev);
        if (dist <= tol) fail(vfield, "vertex " + std::to_string(i) + " is collinear with its neighbours");
        if (turn < 0.0) fail(vfield, "the outline is not convex (it turns back at vertex " + std::to_string(i) + ")");
        turning += std::atan2(turn, glm::dot(e0, e1));
    }
    if (turning > 3.0 * kPi) fail(vfield, "the outline is not convex (it winds more than once)");
    o.center = c;
    o.normal = normal;
    o.radius = size;
    parse_optics(j, field, o, colour);
    return o;
}

// "side": "outer" (the default), "inner" or "both" (docs/usage.md "Concave faces").
Side parse_side(const json& j, const std::string& field) {
    if (!j.contains("side")) return Side::outer;
    const json& s = j["side"];
    if (s.is_string()) {
        const std::string v = s.get<std::string>();
        if (v == "outer") return Side::outer;
        if (v == "inner") return Side::inner;
        if (v == "both") return Side::both;
    }
    fail(field + ".side", "must be \"outer\", \"inner\" or \"both\"");
}

// The outer side surface of a right circular cylinder (docs/usage.md "More mirrors").
Object parse_cylinder(const json& j, const std::string& field, bool& colour) {
    allow_only(j, field, {"type", "center", "axis", "radius", "height", "reflectance", "roughness", "side", "fresnel"});
    Object o;
    o.type = ObjectType::cylinder;
    o.side = parse_side(j, field);
    o.center = vec3(required(j, "center", field), field + ".center");
    o.axis = unit_vector(required(j, "axis", field), field + ".axis");
    o.normal = o.axis;  // unused by cylinders; kept a unit vector
    o.radius = number(required(j, "radius", field), field + ".radius");
    if (!(o.radius > 0.0)) fail(field + ".radius", "must be > 0, is " + fmt(o.radius));
    o.height = number(required(j, "height", field), field + ".height");
    if (!(o.height > 0.0)) fail(field + ".height", "must be > 0, is " + fmt(o.height));
    parse_optics(j, field, o, colour);
    return o;
}

// The outer side surface of a right circular frustum (docs/usage.md "More mirrors"): the
// cylinder's center, axis and height, and "radii": [r0, r1], r0 at center - axis h/2.
Object parse_cone(const json& j, const std::string& field, bool& colour) {
    allow_only(j, field, {"type", "center", "axis", "height", "radii", "reflectance", "roughness", "side", "fresnel"});
    Object o;
    o.type = ObjectType::cone;
    o.side = parse_side(j, field);
    o.center = vec3(required(j, "center", field), field + ".center");
    o.axis = unit_vector(required(j, "axis", field), field + ".axis");
    o.normal = o.axis;  // unused by cones; kept a unit vector
    o.height = number(required(j, "height", field), field + ".height");
    if (!(o.height > 0.0)) fail(field + ".height", "must be > 0, is " + fmt(o.height));
    if (!(o.height <= kSceneMaxLength)) fail(field + ".height", "must be <= " + fmt(kSceneMaxLength) + ", is " + fmt(o.height));
    const json& radii = required(j, "radii", field);
    if (!radii.is_array() || radii.size() != 2) fail(field + ".radii", "must be an array of 2 numbers [r0, r1]");
    double r[2];
    for (int i = 0; i < 2; ++i) {
        const std::string f = field + ".radii[" + std::to_string(i) + "]";
        r[i] = number(radii[i], f);
        if (!(r[i] >= 0.0)) fail(f, "must be >= 0, is " + fmt(r[i]));
        if (!(r[i] <= kSceneMaxLength)) fail(f, "must be <= " + fmt(kSceneMaxLength) + ", is " + fmt(r[i]));
    }
    if (!(r[0] > 0.0 || r[1] > 0.0)) fail(field + ".radii", "must not both be 0");
    o.radius = r[0], o.radius1 = r[1];
    parse_optics(j, field, o, colour);
    return o;
}

// A light inside (or on) a cone: its axial coordinate within the height and its distance from
// the axis at most the radius there (the same rule as the cylinder's).
void check_lights_outside_cones(const Scene& scene, bool single_light) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        // A bulb in a lamp shade lights its inner face (contract: valid for inner and both).
        if (o.type != ObjectType::cone || has_inner_face(o)) continue;
        for (size_t k = 0; k < scene.lights.size(); ++k) {
            const glm::dvec3 d = scene.lights[k].position - o.center;
            const double along = glm::dot(d, o.axis);
            const double across = glm::length(d - along * o.axis);
            const double r = o.radius + (o.radius1 - o.radius) * (along / o.height + 0.5);
            if (!(across > r) && !(std::abs(along) > 0.5 * o.height)) {
                const std::string light = single_light ? "light" : "lights[" + std::to_string(k) + "]";
                fail("objects[" + std::to_string(i) + "]", light + ".position is inside the cone (distance " +
                                                               fmt(across) + " from the axis <= radius " + fmt(r) +
                                                               " there, within its height)");
            }
        }
    }
}

// A light inside (or on) a cylinder, closer to the axis than r and within its height, has no
// outside to reflect; the same rule as for spheres (on the surface counts as inside).
void check_lights_outside_cylinders(const Scene& scene, bool single_light) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        // A bulb inside a reflector lights its inner face (contract: valid for inner and both).
        if (o.type != ObjectType::cylinder || has_inner_face(o)) continue;
        for (size_t k = 0; k < scene.lights.size(); ++k) {
            const glm::dvec3 d = scene.lights[k].position - o.center;
            const double along = glm::dot(d, o.axis);
            const double across = glm::length(d - along * o.axis);
            if (!(across > o.radius) && !(std::abs(along) > 0.5 * o.height)) {
                const std::string light = single_light ? "light" : "lights[" + std::to_string(k) + "]";
                fail("objects[" + std::to_string(i) + "]", light + ".position is inside the cylinder (distance " +
                                                               fmt(across) + " from the axis <= radius " + fmt(o.radius) +
                                                               ", within its height)");
            }
        }
    }
}

Camera parse_camera(const json& j) {
    allow_only(j, "camera", {"position", "target", "fov_deg"});
    Camera c;
    if (j.contains("position")) c.position = vec3(j["position"], "camera.position");
    if (j.contains("target")) c.target = vec3(j["target"], "camera.target");
    if (j.contains("fov_deg")) {
        c.fov_deg = number(j["fov_deg"], "camera.fov_deg");
        if (!(c.fov_deg > 0.0 && c.fov_deg < 180.0)) fail("camera.fov_deg", "must be in (0, 180)");
    }
    if (glm::length(c.target - c.position) == 0.0) fail("camera.target", "must differ from camera.position");
    return c;
}

// nlohmann rejects a number that overflows a double (1e999) with no path to it. One pass over
// the text, outside strings, replaces each such number token by the string kNonFinite, so that
// `number` can name the field; a token that is not a whole number (1e999x) is left for the parser
// to report. Linear in the text; keys and strings ("k1e999") are never touched.
std::string mark_overflowing_numbers(const std::string& text) {
    std::string out;
    size_t copied = 0;  // text[0, copied) is in out (out stays empty while nothing is replaced)
    const auto is_number_char = [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
    };
    for (size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == '"') {  // a string: skip to its closing quote, past escaped ones
            for (++i; i < text.size() && text[i] != '"'; ++i)
                if (text[i] == '\\') ++i;
            ++i;
            continue;
        }
        // The non-finite words some writers emit (Python's json: NaN, Infinity, -Infinity) are
        // no JSON either; marked likewise, so that the field is named.
        bool word_marked = false;
        for (const char* word : {"NaN", "-Infinity", "Infinity"}) {
            const size_t n = std::strlen(word);
            const bool starts = text.compare(i, n, word) == 0 && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])));
            if (starts && (i + n == text.size() || !std::isalnum(static_cast<unsigned char>(text[i + n])))) {
                out.append(text, copied, i - copied);
                out += std::string("\"") + kNonFinite + "\"";
                copied = i + n;
                i += n;
                word_marked = true;
                break;
            }
        }
        if (word_marked) continue;
        if (!(c == '-' || std::isdigit(static_cast<unsigned char>(c)))) {
            ++i;
            continue;
        }
        size_t end = i;
        while (end < text.size() && is_number_char(text[end])) ++end;
        const std::string token = text.substr(i, end - i);
        char* stop = nullptr;
        errno = 0;
        const double v = std::strtod(token.c_str(), &stop);
        if (*stop == '\0' && errno == ERANGE && std::isinf(v)) {
            out.append(text, copied, i - copied);
            out += std::string("\"") + kNonFinite + "\"";
            copied = end;
        }
        i = end;
    }
    if (copied == 0) return text;
    out.append(text, copied, std::string::npos);
    return out;
}

json parse_json(const std::string& text) {
    try {
        return json::parse(mark_overflowing_numbers(text));
    } catch (const json::exception& e) {
        throw SceneError(printable(std::string("not valid JSON: ") + shortened_json_error(e.what())));
    }
}

// The lowest height of an object's surface (clamped at the floor): where a convex mirror's
// reflected path leaves for the floor, |S - F| >= S.y >= this.
double lowest_height(const Object& o) {
    double low = o.center.y;
    if (o.type == ObjectType::sphere) low -= o.radius;
    if (o.type == ObjectType::cylinder)
        low -= 0.5 * o.height * std::abs(o.axis.y) + o.radius * std::sqrt(std::max(0.0, 1.0 - o.axis.y * o.axis.y));
    if (o.type == ObjectType::cone) {  // y is linear along a generator: the lower rim's lowest point
        const double across = std::sqrt(std::max(0.0, 1.0 - o.axis.y * o.axis.y));
        low = std::min(o.center.y - 0.5 * o.height * o.axis.y - o.radius * across,
                       o.center.y + 0.5 * o.height * o.axis.y - o.radius1 * across);
    }
    return std::max(0.0, low);
}

// The peak reflected irradiance a light x object pair can give the floor, bounded so that a
// float32 map holds every valid scene (past kSceneMaxIrradiance: refused at load, not an Inf map).
// A flat mirror (disc, polygon): E = R I cos/|F - L'|^2 <= R I / h'^2, h' the virtual light's
// height over the floor; a light with a size gives no more (its radiance I/(pi rho^2) times the
// projected solid angle of the virtual sphere, <= pi rho^2/|F - L'|^2; the closed form is the
// point formula times a fraction <= 1). A convex mirror (sphere, cylinder) spreads the beam
// more than a flat one (Coddington's s_t, s_s < s; the cylinder's E_perp <= R I / p^2), so
// E <= R I / p^2, p = |L - S| + |S - F| the path's length, and p >= max(yl, gap + low): gap
// the light's distance to the surface, low the surface's lowest height. A light with a size is
// bounded from its nearest surface point (yl - rho, gap - rho), which covers the sized exact
// integral as well as the point formula at its center.
struct PeakBound {
    double peak;
    std::string why;
};
PeakBound peak_irradiance(const Light& l, const Object& o) {
    // Every channel's (Fresnel's factor is <= 1): the largest reflectance times the largest intensity.
    const glm::dvec3 R = o.channels.reflectance, c = l.color;
    const double RI = std::max({R.x, R.y, R.z}) * l.intensity * std::max({c.x, c.y, c.z});
    if (o.type == ObjectType::circle || o.type == ObjectType::polygon) {
        const double a = glm::dot(l.position - o.center, o.normal);
        const double height = l.position.y - 2.0 * a * o.normal.y;  // L'.y
        return {RI / (height * height), "R I / h'^2, h' = " + fmt(height) + " the virtual light's height"};
    }
    const double rho = l.radius;
    const double gap = light_object_distance(l.position, o) - rho;
    const double path = std::max(l.position.y - rho, gap + lowest_height(o));
    return {RI / (path * path), "R I / p^2, p = " + fmt(path) + " the shortest path from the light by the " +
                                    to_string(o.type) + " to the floor"};
}

void check_peak_irradiance(const Scene& scene, bool single_light) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        // A concave face focuses: its E is infinite on the caustic, its pixel means finite.
        if (has_inner_face(o)) continue;
        if (!(std::max({o.channels.reflectance.x, o.channels.reflectance.y, o.channels.reflectance.z}) > 0.0)) continue;
        for (size_t k = 0; k < scene.lights.size(); ++k) {
            const Light& l = scene.lights[k];
            if (!(l.intensity > 0.0) || !ref::reflects(l, o)) continue;
            const PeakBound b = peak_irradiance(l, o);
            if (!(b.peak <= kSceneMaxIrradiance)) {
                const std::string light = single_light ? "light" : "lights[" + std::to_string(k) + "]";
                fail("objects[" + std::to_string(i) + "]", "the reflection of " + light + " peaks at " + fmt(b.peak) +
                                                               " W/m2 (" + b.why + "), past the " +
                                                               fmt(kSceneMaxIrradiance) + " srefl supports");
            }
        }
    }
}

}  // namespace

Scene parse_scene(const std::string& json_text) {
    const json j = parse_json(json_text);
    allow_only(j, "", {"light", "lights", "objects", "floor", "camera", "occlusion", "environment"});
    Scene scene;
    if (j.contains("light") && j.contains("lights")) fail("lights", "give either \"light\" or \"lights\", not both");
    if (j.contains("light")) {
        scene.lights.push_back(parse_light(j["light"], "light", scene.colour));
    } else if (j.contains("lights")) {
        const json& lights = j["lights"];
        if (!lights.is_array() || lights.empty()) fail("lights", "must be a non-empty array");
        if (lights.size() > kMaxLights)
            fail("lights", "at most " + std::to_string(kMaxLights) + " lights, has " + std::to_string(lights.size()));
        for (size_t i = 0; i < lights.size(); ++i)
            scene.lights.push_back(parse_light(lights[i], "lights[" + std::to_string(i) + "]", scene.colour));
    } else {
        fail("light", "missing");
    }
    const json& objects = required(j, "objects", "");
    if (!objects.is_array()) fail("objects", "must be an array");
    for (size_t i = 0; i < objects.size(); ++i) {
        scene.objects.push_back(parse_object(objects[i], "objects[" + std::to_string(i) + "]", scene.colour));
        const std::string field = "objects[" + std::to_string(i) + "]";
        Object& o = scene.objects.back();
        o.roughness = parse_roughness(objects[i], field);
        // The rough route integrates the outer face only (host/reference/rough_mirror.hpp): a rough
        // concave face would be drawn as its outer one, so it is refused rather than drawn wrong.
        if (o.roughness > 0.0 && has_inner_face(o))
            fail(field + ".roughness", "a rough inner face is not in this build: roughness 0 or \"side\": \"outer\"");
    }
    // The floor shader's arrays (gl/scene_uniforms.hpp): refused here, before any work.
    for (ObjectType kind : {ObjectType::circle, ObjectType::sphere}) {
        size_t n = 0;
        for (const Object& o : scene.objects) n += o.type == kind;
        if (n > kMaxObjectsPerKind)
            fail("objects", "at most " + std::to_string(kMaxObjectsPerKind) + " objects of a kind, has " +
                                std::to_string(n) + " of type \"" + to_string(kind) + "\"");
    }
    {
        // The floor shader's polygon and cylinder blocks stay within the 16 KiB uniform block
        // every GL 3.3 / WebGL 2 guarantees (host/shader_interface.hpp).
        const auto count = [&](ObjectType t) {
            return size_t(std::count_if(scene.objects.begin(), scene.objects.end(),
                                        [t](const Object& o) { return o.type == t; }));
        };
        const size_t polygons = count(ObjectType::polygon), cylinders = count(ObjectType::cylinder);
        if (polygons > kMaxPolygons)
            fail("objects", "at most " + std::to_string(kMaxPolygons) + " polygons (has " + std::to_string(polygons) + ")");
        if (polygons * scene.lights.size() > kMaxPolygonPairs)
            fail("objects", "at most " + std::to_string(kMaxPolygonPairs) + " light x polygon pairs (has " +
                                std::to_string(scene.lights.size()) + " x " + std::to_string(polygons) + ")");
        if (cylinders > kMaxCylinders)
            fail("objects", "at most " + std::to_string(kMaxCylinders) + " cylinders (has " + std::to_string(cylinders) + ")");
        const size_t cones = count(ObjectType::cone);
        if (cones > kMaxCones)
            fail("objects", "at most " + std::to_string(kMaxCones) + " cones (has " + std::to_string(cones) + ")");
    }
    if (j.contains("floor")) {
        allow_only(j["floor"], "floor", {"albedo"});
        if (j["floor"].contains("albedo")) {
            const json& a = j["floor"]["albedo"];
            if (a.is_array()) {
                scene.floor_albedo_rgb = channel_values(a, "floor.albedo", 0.0, 1.0, scene.colour);
            } else {
                scene.floor_albedo = number(a, "floor.albedo");
                if (scene.floor_albedo < 0.0 || scene.floor_albedo > 1.0) fail("floor.albedo", "must be in [0, 1]");
            }
            scene.floor_albedo = a.is_array() ? scene.floor_albedo_rgb[0] : scene.floor_albedo;
            scene.floor_albedo_rgb = a.is_array() ? scene.floor_albedo_rgb : glm::dvec3(scene.floor_albedo);
        }
    }
    if (j.contains("camera")) scene.camera = parse_camera(j["camera"]);
    if (j.contains("environment")) {
        // The radiance a camera ray meets where it hits nothing (docs/physics.md "The camera's view").
        const json& e = j["environment"];
        if (!e.is_array() || e.size() != 3) fail("environment", "must be [r, g, b], three numbers >= 0");
        for (int c = 0; c < 3; ++c) {
            const std::string field = "environment[" + std::to_string(c) + "]";
            scene.environment[c] = number(e[size_t(c)], field);
            if (!(scene.environment[c] >= 0.0)) fail(field, "must be >= 0");
            if (scene.environment[c] > kSceneMaxIntensity) fail(field, "must be <= 1e12");
        }
    }
    if (j.contains("occlusion")) {
        if (!j["occlusion"].is_boolean()) fail("occlusion", "must be true or false");
        scene.occlusion = j["occlusion"].get<bool>();
    }

    // A light inside (or on) a sphere has no outside to reflect: docs/physics.md needs D > r.
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        if (o.type != ObjectType::sphere) continue;
        for (size_t k = 0; k < scene.lights.size(); ++k) {
            const double D = glm::length(scene.lights[k].position - o.center);
            if (!(D > o.radius)) {
                const std::string light = j.contains("light") ? "light" : "lights[" + std::to_string(k) + "]";
                fail("objects[" + std::to_string(i) + "]", light + ".position is inside the sphere (distance " +
                                                               fmt(D) + " <= radius " + fmt(o.radius) + ")");
            }
        }
    }
    // A light sphere that meets an object or the floor (contract: "Lights with a size").
    for (size_t k = 0; k < scene.lights.size(); ++k) {
        const Light& light = scene.lights[k];
        if (!(light.radius > 0.0)) continue;
        const std::string field = (j.contains("light") ? std::string("light") : "lights[" + std::to_string(k) + "]") + ".radius";
        // Only a sphere that reaches across the floor meets it; one wholly under it lights nothing.
        if (!(std::abs(light.position.y) >= light.radius))
            fail(field, "the light sphere meets the floor (radius " + fmt(light.radius) + " > |height| " +
                            fmt(std::abs(light.position.y)) + ")");
        for (size_t i = 0; i < scene.objects.size(); ++i) {
            const double gap = light_object_distance(light.position, scene.objects[i]);
            if (!(gap >= light.radius))
                fail(field, "the light sphere meets objects[" + std::to_string(i) + "] (radius " + fmt(light.radius) +
                                " > distance " + fmt(gap) + ")");
        }
    }
    check_lights_outside_cylinders(scene, j.contains("light"));
    check_lights_outside_cones(scene, j.contains("light"));
    check_peak_irradiance(scene, j.contains("light"));
    return scene;
}

Scene load_scene(const std::string& path) {
    return parse_scene(read_scene_text(path));
}

std::string read_scene_text(const std::string& path, size_t limit) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(std::string("cannot open the file: ") + std::strerror(errno));
    // At most limit + 1 bytes are read, whatever the file is (/dev/zero, a FIFO).
    std::string text;
    char chunk[1 << 16];
    while (in && text.size() <= limit) {
        in.read(chunk, static_cast<std::streamsize>(std::min(sizeof chunk, limit + 1 - text.size())));
        text.append(chunk, static_cast<size_t>(in.gcount()));
    }
    if (in.bad()) throw SceneError("cannot read the file");
    if (text.size() > limit)
        throw SceneError("the file is larger than the limit of " + std::to_string(limit) + " bytes");
    return text;
}

}  // namespace srefl
