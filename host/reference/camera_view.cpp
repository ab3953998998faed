#include "reference/camera_view.hpp"

#include "reference/circle.hpp"
#include "reference/cone.hpp"
#include "reference/floor_map.hpp"
#include "reference/fresnel.hpp"
#include "reference/occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <thread>

namespace srefl::ref {
namespace {

// What a ray meets first.
enum class HitKind { nothing, floor, light, mirror, dark };  // dark: a face that is not a mirror

struct Hit {
    HitKind kind = HitKind::nothing;
    double t = INFINITY;
    glm::dvec3 normal{0.0};  // a mirror's unit normal on the ray's side
    int index = -1;          // the object or the light
    bool inner = false;      // the object's inner (concave) face: a cylinder's or a cone's inside
};

// Rays start this far along from their surface (relative to the scene's scale), and a mirror's
// reflected ray skips the mirror itself: a flat mirror cannot meet its own ray again, and the
// convex outer faces (sphere, cylinder, cone) send it away from themselves. A ray reflected by an
// inner face stays inside the solid (the infinite cylinder, the cone's nappe) until it leaves it:
// it can meet that object again only on its inner face, so that object's outer roots are skipped
// (the root at the reflection point itself is one, whatever its rounding).
constexpr double kRayStart = 1e-9;

// Whether a side surface's face mirrors: `outer` where the ray meets it from outside.
bool face_mirrors(const Object& o, bool outer) { return outer ? o.side != Side::inner : o.side != Side::outer; }

// The nearest root t > t0 of |o + t d - C|^2 = r^2, and whether o is outside.
bool sphere_root(glm::dvec3 o, glm::dvec3 d, glm::dvec3 C, double r, double t0, double& t, bool& outside) {
    const glm::dvec3 oc = o - C;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - r * r;
    const double disc = b * b - c;
    if (disc < 0.0) return false;
    const double s = std::sqrt(disc);
    // Without cancellation (Ray Tracing Gems ch. 7): the roots are c/q and q with q = -b - sign(b) s.
    const double q = -b - std::copysign(s, b);
    double t1 = q, t2 = q != 0.0 ? c / q : 0.0;
    if (t1 > t2) std::swap(t1, t2);
    outside = c > 0.0;
    if (t1 > t0) return t = t1, true;
    if (t2 > t0) return t = t2, true;
    return false;
}

// The object's first hit along the ray past t0: its distance, its unit normal on the ray's side
// and whether that is its inner face; mirror false for a face that is not a mirror (a sphere's
// inside, the inner face of a cylinder whose side is "outer", the outer face of one whose side is
// "inner"). inner_only: the inner face's roots alone (a ray leaving this object's inner face).
bool object_hit(const Object& o, glm::dvec3 p, glm::dvec3 d, double t0, double& t, glm::dvec3& n, bool& mirror,
                bool& inner, bool inner_only = false) {
    mirror = true;
    inner = false;
    // A curved side's root t with its outward unit normal N: its outer face or its inner one (each
    // a mirror where the side says so), the normal turned to the ray; inner_only skips the outer.
    auto take = [&](double root, glm::dvec3 N) {
        inner = !(glm::dot(N, d) < 0.0);
        if (inner_only && !inner) return false;
        t = root, n = inner ? -N : N, mirror = face_mirrors(o, !inner);
        return true;
    };
    switch (o.type) {
    case ObjectType::circle:
    case ObjectType::polygon: {
        const double dn = glm::dot(d, o.normal);
        if (dn == 0.0) return false;
        t = glm::dot(o.center - p, o.normal) / dn;
        if (!(t > t0)) return false;
        const glm::dvec3 S = p + t * d;
        if (o.type == ObjectType::circle) {
            const glm::dvec3 q = S - o.center;
            if (glm::dot(q, q) > o.radius * o.radius) return false;
        } else {
            // Convex, counter-clockwise about the normal: S is inside iff left of every edge.
            const size_t m = o.vertices.size();
            for (size_t i = 0; i < m; ++i) {
                const glm::dvec3 a = o.vertices[i], b = o.vertices[(i + 1) % m];
                if (glm::dot(glm::cross(b - a, S - a), o.normal) < 0.0) return false;
            }
        }
        n = dn < 0.0 ? o.normal : -o.normal;  // both faces mirror
        return true;
    }
    case ObjectType::sphere: {
        bool outside = true;
        if (!sphere_root(p, d, o.center, o.radius, t0, t, outside)) return false;
        n = (p + t * d - o.center) / o.radius;
        mirror = glm::dot(n, d) < 0.0;
        if (!mirror) n = -n;
        return true;
    }
    case ObjectType::cylinder: {
        const glm::dvec3 a = o.axis, oc = p - o.center;
        const glm::dvec3 dp = d - glm::dot(d, a) * a, op = oc - glm::dot(oc, a) * a;
        const double A = glm::dot(dp, dp), B = glm::dot(op, dp), C = glm::dot(op, op) - o.radius * o.radius;
        if (A == 0.0) return false;  // along the axis: the side is never met
        const double disc = B * B - A * C;
        if (disc < 0.0) return false;
        const double s = std::sqrt(disc);
        const double q = -B - std::copysign(s, B);
        double t1 = q / A, t2 = q != 0.0 ? C / q : 0.0;
        if (t1 > t2) std::swap(t1, t2);
        for (double root : {t1, t2}) {
            if (!(root > t0)) continue;
            const glm::dvec3 S = oc + root * d;
            const double along = glm::dot(S, a);
            if (std::abs(along) > 0.5 * o.height) continue;
            if (take(root, (S - along * a) / o.radius)) return true;
        }
        return false;
    }
    case ObjectType::cone: {
        double roots[2];
        const int count = cone_line_roots(p, d, o.center, o.axis, o.radius, o.radius1, o.height, roots);
        if (count == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
        const glm::dvec3 a = o.axis, oc = p - o.center;
        const glm::dvec3 op = oc - glm::dot(oc, a) * a, dp = d - glm::dot(d, a) * a;
        for (int i = 0; i < count; ++i) {
            const double root = roots[i];
            if (!(root > t0)) continue;
            if (!(glm::dot(op + root * dp, op + root * dp) > 0.0)) continue;  // the apex: no normal
            if (take(root, cone_normal_at(p + root * d, o.center, a, o.radius, o.radius1, o.height))) return true;
        }
        return false;
    }
    }
    return false;
}

// skip: the mirror the ray leaves (-1: none); skip_inner: it leaves that mirror's inner face,
// whose inner face it may meet again.
Hit nearest_hit(const Scene& scene, glm::dvec3 p, glm::dvec3 d, int skip, double t0, bool skip_inner = false) {
    Hit h;
    if (d.y != 0.0) {
        const double t = -p.y / d.y;
        if (t > t0) h.kind = HitKind::floor, h.t = t;
    }
    for (size_t k = 0; k < scene.lights.size(); ++k) {
        const Light& l = scene.lights[k];
        if (!(l.radius > 0.0)) continue;  // a point light has no image
        double t = 0.0;
        bool outside = true;
        if (sphere_root(p, d, l.position, l.radius, t0, t, outside) && t < h.t)
            h.kind = HitKind::light, h.t = t, h.index = int(k);
    }
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const bool self = int(i) == skip;
        if (self && !skip_inner) continue;
        double t = 0.0;
        glm::dvec3 n;
        bool mirror = true, inner = false;
        if (object_hit(scene.objects[i], p, d, t0, t, n, mirror, inner, self) && t < h.t)
            h.kind = mirror ? HitKind::mirror : HitKind::dark, h.t = t, h.normal = n, h.index = int(i), h.inner = inner;
    }
    return h;
}

// The object's bounding sphere: center and radius.
void bounding_sphere(const Object& o, glm::dvec3& c, double& r) {
    c = o.center;
    r = o.type == ObjectType::cylinder ? std::sqrt(o.radius * o.radius + 0.25 * o.height * o.height)
        : o.type == ObjectType::cone   ? std::hypot(std::max(o.radius, o.radius1), 0.5 * o.height)
                                       : o.radius;
}

double scene_scale(const Scene& scene) {
    double s = glm::length(scene.camera.position);
    for (const Object& o : scene.objects) s = std::max(s, glm::length(o.center) + o.radius);
    for (const Light& l : scene.lights) s = std::max(s, glm::length(l.position) + l.radius);
    return std::max(s, 1e-30);
}

// An orthonormal pair across the unit w.
void across(glm::dvec3 w, glm::dvec3& u, glm::dvec3& v) {
    u = glm::normalize(glm::cross(std::abs(w.x) < 0.6 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0), w));
    v = glm::cross(w, u);
}

}  // namespace

glm::dvec3 CameraFrame::direction(double x, double y, int width, int height) const {
    const double sx = (2.0 * x / width - 1.0) * tan_half_fov * aspect, sy = (1.0 - 2.0 * y / height) * tan_half_fov;
    return glm::normalize(forward + sx * right + sy * up);
}

CameraFrame camera_frame(const Camera& camera, int width, int height) {
    CameraFrame f;
    f.eye = camera.position;
    f.forward = glm::normalize(camera.target - camera.position);
    const glm::dvec3 side = glm::cross(f.forward, glm::dvec3(0.0, 1.0, 0.0));
    f.right = glm::dot(side, side) > 0.0 ? glm::normalize(side) : glm::dvec3(1.0, 0.0, 0.0);
    f.up = glm::cross(f.right, f.forward);
    f.tan_half_fov = std::tan(camera.fov_deg * M_PI / 360.0);
    f.aspect = double(width) / double(height);
    return f;
}

double view_direct_irradiance(const Scene& scene, glm::dvec3 F) {
    double E = 0.0;
    for (const Light& l : scene.lights) {
        if (!(l.position.y > 0.0)) continue;
        const double E0 = point_irradiance(F, l.position, l.intensity);
        if (!(E0 > 0.0)) continue;
        const glm::dvec3 toward = l.position - F;
        const double D = glm::length(toward);
        const glm::dvec3 w = toward / D;
        if (!(l.radius > 0.0)) {
            bool blocked = false;
            for (const Object& o : scene.objects) blocked = blocked || segment_meets_object(F, l.position, o);
            if (!blocked) E += E0;
            continue;
        }
        // The light's cone from F: half-angle beta. An object can block only where its bounding
        // sphere meets the cone short of the light.
        const double sin_beta = std::min(1.0, l.radius / D), cos_beta = std::sqrt(1.0 - sin_beta * sin_beta);
        std::vector<const Object*> near;
        for (const Object& o : scene.objects) {
            glm::dvec3 c;
            double r = 0.0;
            bounding_sphere(o, c, r);
            const glm::dvec3 oc = c - F;
            const double dc = glm::length(oc);
            if (dc - r >= D) continue;
            if (dc <= r) {
                near.push_back(&o);
                continue;
            }
            const double angle = std::acos(std::clamp(glm::dot(oc, w) / dc, -1.0, 1.0));
            if (angle <= std::asin(sin_beta) + std::asin(std::min(1.0, r / dc)) + 1e-9) near.push_back(&o);
        }
        if (near.empty()) {
            E += E0;
            continue;
        }
        // Directions uniform in solid angle over the cone (cos from 1 to cos beta), stratified
        // N x N, each weighted by its cosine to the floor's normal; the visible share of that
        // weight scales the exact unshadowed E0.
        glm::dvec3 u, v;
        across(w, u, v);
        const int N = kShadowDirections;
        double all = 0.0, seen = 0.0;
        for (int a = 0; a < N; ++a)
            for (int b = 0; b < N; ++b) {
                const double c = 1.0 - (a + 0.5) / N * (1.0 - cos_beta), s = std::sqrt(std::max(0.0, 1.0 - c * c));
                const double phi = 2.0 * M_PI * (b + 0.5) / N;
                const glm::dvec3 dir = c * w + s * (std::cos(phi) * u + std::sin(phi) * v);
                const double weight = std::max(0.0, dir.y);
                if (weight == 0.0) continue;
                all += weight;
                // Where this direction meets the light sphere: nearer blockers block it.
                double tl = 0.0;
                bool outside = true;
                if (!sphere_root(F, dir, l.position, l.radius, 0.0, tl, outside)) tl = D;
                bool blocked = false;
                for (const Object* o : near) {
                    double t = 0.0;
                    glm::dvec3 n;
                    bool mirror = true, inner = false;
                    if (object_hit(*o, F, dir, 0.0, t, n, mirror, inner) && t < tl) {
                        blocked = true;
                        break;
                    }
                }
                if (!blocked) seen += weight;
            }
        if (all > 0.0) E += E0 * seen / all;
    }
    return E;
}

glm::dvec3 view_ray_radiance(const Scene& scene, Method method, glm::dvec3 o, glm::dvec3 d) {
    const double t0 = kRayStart * scene_scale(scene);
    glm::dvec3 throughput(1.0);
    int skip = -1;
    bool skip_inner = false;
    for (int reflections = 0;; ++reflections) {
        const Hit h = nearest_hit(scene, o, d, skip, reflections == 0 ? 0.0 : t0, skip_inner);
        switch (h.kind) {
        case HitKind::nothing: return throughput * scene.environment;
        case HitKind::dark: return glm::dvec3(0.0);
        case HitKind::light: {
            const Light& l = scene.lights[size_t(h.index)];
            return throughput * (l.intensity / (M_PI * l.radius * l.radius));
        }
        case HitKind::floor: {
            if (!(o.y > 0.0)) return glm::dvec3(0.0);  // the floor from below is not lit
            glm::dvec3 F = o + h.t * d;
            F.y = 0.0;
            const double E = view_direct_irradiance(scene, F) +
                             floor_irradiance(scene, method == Method::splat ? Method::exact : method, F);
            return throughput * (scene.floor_albedo / M_PI * E);
        }
        case HitKind::mirror: {
            if (reflections == kViewMaxReflections) return throughput * scene.environment;
            // Fresnel at the angle between the ray and the mirror's normal (1 without "fresnel").
            const Object& m = scene.objects[size_t(h.index)];
            throughput *= m.reflectance * fresnel_factor(m.fresnel, std::abs(glm::dot(d, h.normal)));
            o += h.t * d;
            d = glm::normalize(d - 2.0 * glm::dot(d, h.normal) * h.normal);
            skip = h.index;
            skip_inner = h.inner;
            break;
        }
        }
    }
}

int view_first_object(const Scene& scene, glm::dvec3 o, glm::dvec3 d) {
    const Hit h = nearest_hit(scene, o, d, -1, 0.0);
    return h.kind == HitKind::mirror || h.kind == HitKind::dark ? h.index : -1;
}

std::vector<float> view_reference(const Scene& scene, Method method, int width, int height, int K) {
    const CameraFrame frame = camera_frame(scene.camera, width, height);
    std::vector<float> rgb(size_t(width) * size_t(height) * 3, 0.0f);
    auto rows = [&](int first, int step) {
        for (int j = first; j < height; j += step)
            for (int i = 0; i < width; ++i) {
                glm::dvec3 sum(0.0);
                for (int b = 0; b < K; ++b)
                    for (int a = 0; a < K; ++a)
                        sum += view_ray_radiance(scene, method, frame.eye,
                                                 frame.direction(i + (a + 0.5) / K, j + (b + 0.5) / K, width, height));
                for (int c = 0; c < 3; ++c) rgb[(size_t(j) * width + i) * 3 + size_t(c)] = float(sum[c] / double(K * K));
            }
    };
    const int threads = int(std::max(1u, std::min(2u, std::thread::hardware_concurrency())));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(rows, t, threads);
    rows(0, threads);
    for (std::thread& t : pool) t.join();
    return rgb;
}

}  // namespace srefl::ref
