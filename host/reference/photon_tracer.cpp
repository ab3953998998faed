#include "reference/photon_tracer.hpp"
#include "constants.hpp"
#include "reference/fresnel.hpp"

#include "reference/cone.hpp"
#include "reference/reach.hpp"
#include "reference/rough_mirror.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace srefl::ref {

namespace {

// splitmix64 (Steele, Lea, Flood 2014): seeds the generator's state from one 64-bit value.
std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// xoshiro256** (Blackman, Vigna 2018), written out so every platform draws the same numbers.
struct Rng {
    std::uint64_t s[4];
    explicit Rng(std::uint64_t seed) {
        for (auto& w : s) w = splitmix64(seed);
    }
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t next() {
        const std::uint64_t result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
        s[2] ^= s[0], s[3] ^= s[1], s[1] ^= s[2], s[0] ^= s[3], s[2] ^= t, s[3] = rotl(s[3], 45);
        return result;
    }
    double uniform() { return (next() >> 11) * 0x1.0p-53; }  // [0, 1), 53 random bits
};

// The photons' streams: fixed, so the sum (and its rounding) does not depend on the core count.
constexpr int kStreams = 4;

// One light x object pair: the cone of directions that covers the object.
struct Pair {
    Light light;
    Object object;
    glm::dvec3 axis, e1, e2;  // the cone's axis (light -> center) and two perpendiculars
    double one_minus_cos;     // 1 - cos(half-angle); 2 for all directions
};

// The cone from `from` that covers the object (sphere: half-angle asin(r/D); disc: its bounding
// sphere of radius r, or all directions within r of its center).
struct Cone {
    glm::dvec3 axis, e1, e2;
    double one_minus_cos;  // 1 - cos(half-angle); 2 for all directions
};

Cone object_cone(glm::dvec3 from, const Object& object) {
    Cone c{{}, {}, {}, 2.0};
    const glm::dvec3 V = object.center - from;
    const double D = glm::length(V);
    c.axis = D > 0.0 ? V / D : glm::dvec3(0, -1, 0);
    const glm::dvec3 helper = std::abs(c.axis.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    c.e1 = glm::normalize(glm::cross(c.axis, helper));
    c.e2 = glm::cross(c.axis, c.e1);
    // The bounding sphere: a polygon's radius bounds its vertices around their centroid; a
    // cylinder's is its half-diagonal.
    const double r = object.type == ObjectType::cylinder ? std::hypot(object.radius, 0.5 * object.height)
                     : object.type == ObjectType::cone
                         ? std::hypot(std::max(object.radius, object.radius1), 0.5 * object.height)
                         : object.radius;
    if (D > r) {  // the cone of the (bounding) sphere: sin(half-angle) = r/D
        const double k = r * r / (D * D);
        c.one_minus_cos = k / (1.0 + std::sqrt(1.0 - k));  // 1 - sqrt(1 - k) without cancellation
    }
    return c;
}

Pair make_pair(const Light& light, const Object& object) {
    const Cone c = object_cone(light.position, object);
    return Pair{light, object, c.axis, c.e1, c.e2, c.one_minus_cos};
}

// A direction uniform over the cone's solid angle: cos(theta) uniform in [1 - one_minus_cos, 1],
// the azimuth uniform. A point (x, y) uniform in the unit disc (by rejection) gives both without
// trigonometry: q = x^2 + y^2 is uniform in [0, 1] and (x, y)/sqrt(q) is the azimuth's direction.
// With u = q one_minus_cos = 1 - cos(theta), sin(theta) (x, y)/sqrt(q) = sqrt(one_minus_cos (2 - u)) (x, y).
glm::dvec3 cone_direction(glm::dvec3 axis, glm::dvec3 e1, glm::dvec3 e2, double one_minus_cos, Rng& rng) {
    double x, y, q;
    do {
        x = 2.0 * rng.uniform() - 1.0, y = 2.0 * rng.uniform() - 1.0, q = x * x + y * y;
    } while (q > 1.0);
    const double u = q * one_minus_cos;
    const double sin_scale = std::sqrt(one_minus_cos * (2.0 - u));
    return (1.0 - u) * axis + sin_scale * (x * e1 + y * e2);
}

// The first hit of the ray origin + t d (t > 0) with the object: point and reflected direction.
bool hit_object(const Pair& p, glm::dvec3 origin, glm::dvec3 d, glm::dvec3& hit, glm::dvec3& reflected) {
    const Object& o = p.object;
    const glm::dvec3 oc = origin - o.center;
    if (o.type == ObjectType::sphere) {
        // Ray Tracing Gems ch. 7: the discriminant as r^2 - |oc - b d|^2 (no b^2 - c cancellation),
        // the near root as c/q (no -b - sqrt cancellation). Outside the sphere, b < 0 in the cone.
        const double b = glm::dot(oc, d);
        const glm::dvec3 h = oc - b * d;
        const double disc = o.radius * o.radius - glm::dot(h, h);
        if (disc < 0.0 || b >= 0.0) return false;
        const double c = glm::dot(oc, oc) - o.radius * o.radius;
        const double t = c / (-b + std::sqrt(disc));
        const glm::dvec3 rel = oc + t * d;
        const glm::dvec3 m = rel / o.radius;
        hit = o.center + rel;
        reflected = d - 2.0 * glm::dot(d, m) * m;
        return true;
    }
    if (o.type == ObjectType::cylinder) {
        // The outer side surface: the near root of |oc_perp + t d_perp| = r (perpendicular to the
        // axis), in the form of the sphere's above (no cancellation), then within the height. A
        // ray whose near root is off the finite surface passes (the inside is no mirror); a
        // light within r of the axis sees no outer surface.
        const glm::dvec3 a = o.axis;
        const glm::dvec3 op = oc - glm::dot(oc, a) * a, dp = d - glm::dot(d, a) * a;
        const double A = glm::dot(dp, dp), B = glm::dot(op, dp);
        const double c = glm::dot(op, op) - o.radius * o.radius;
        if (!(A > 0.0) || !(c > 0.0) || B >= 0.0) return false;
        const glm::dvec3 h = op - (B / A) * dp;
        const double disc = o.radius * o.radius - glm::dot(h, h);
        if (disc < 0.0) return false;
        const double t = c / (-B + std::sqrt(A * disc));
        const glm::dvec3 rel = oc + t * d;
        if (std::abs(glm::dot(rel, a)) > 0.5 * o.height) return false;
        const glm::dvec3 m = (op + t * dp) / o.radius;
        hit = o.center + rel;
        reflected = d - 2.0 * glm::dot(d, m) * m;
        return true;
    }
    if (o.type == ObjectType::cone) {
        // The first crossing of the side surface; a mirror only where the ray meets it from outside.
        double t[2];
        if (cone_ray_roots(origin, d, o.center, o.axis, o.radius, o.radius1, o.height, t) == 0) return false;
        hit = origin + t[0] * d;
        const glm::dvec3 m = cone_normal_at(hit, o.center, o.axis, o.radius, o.radius1, o.height);
        if (!(glm::dot(d, m) < 0.0)) return false;
        reflected = d - 2.0 * glm::dot(d, m) * m;
        return true;
    }
    if (o.type == ObjectType::polygon) {
        // The plane, then the hit inside the outline: every edge's cross product on one side.
        const double dn = glm::dot(d, o.normal);
        if (dn == 0.0) return false;
        const double t = -glm::dot(oc, o.normal) / dn;
        if (!(t > 0.0)) return false;
        const glm::dvec3 q = o.center + (oc + t * d);
        const size_t n = o.vertices.size();
        bool pos = false, neg = false;
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3& v0 = o.vertices[i];
            const double side = glm::dot(glm::cross(o.vertices[(i + 1) % n] - v0, q - v0), o.normal);
            pos = pos || side > 0.0, neg = neg || side < 0.0;
        }
        if (pos && neg) return false;
        hit = q;
        reflected = d - 2.0 * dn * o.normal;
        return true;
    }
    // A disc, mirror on both faces.
    const double dn = glm::dot(d, o.normal);
    if (dn == 0.0) return false;
    const double t = -glm::dot(oc, o.normal) / dn;
    if (!(t > 0.0)) return false;
    const glm::dvec3 q = oc + t * d;  // hit - center
    if (glm::dot(q, q) > o.radius * o.radius) return false;
    hit = o.center + q;
    reflected = d - 2.0 * dn * o.normal;
    return true;
}

// A rough mirror (docs/physics.md "Rough mirrors"): the microfacet normal m from GGX's
// distribution of visible normals seen from wi (Heitz 2018, "Sampling the GGX Distribution of
// Visible Normals", written for the isotropic case), the photon reflected about m. The density of
// wo is D_wi(m) / (4 |wi.m|) with D_wi = G1(wi) max(0, wi.m) D(m) / (n.wi), so the estimator of
// f (n.wo) / pdf is F G2 / G1(wi). Returns that weight, 0 where wo leaves below the face.
double rough_reflection(const Object& o, glm::dvec3 d, glm::dvec3 normal, glm::dvec3& out, Rng& rng) {
    const double alpha = o.roughness;
    glm::dvec3 n = normal;
    const glm::dvec3 wi = -glm::normalize(d);
    if (glm::dot(n, wi) < 0.0) n = -n;
    const double ci = glm::dot(n, wi);
    if (!(ci > 0.0)) return 0.0;
    const glm::dvec3 helper = std::abs(n.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 bx = glm::normalize(glm::cross(n, helper)), by = glm::cross(n, bx);
    const glm::dvec3 ve(glm::dot(wi, bx), glm::dot(wi, by), ci);
    // The view direction stretched to the hemisphere configuration of unit roughness.
    const glm::dvec3 vh = glm::normalize(glm::dvec3(alpha * ve.x, alpha * ve.y, ve.z));
    const double lensq = vh.x * vh.x + vh.y * vh.y;
    const glm::dvec3 t1 = lensq > 0.0 ? glm::dvec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : glm::dvec3(1, 0, 0);
    const glm::dvec3 t2 = glm::cross(vh, t1);
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const double rr = std::sqrt(u1), phi = 2.0 * M_PI * u2;
    const double p1 = rr * std::cos(phi);
    double p2 = rr * std::sin(phi);
    const double sh = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - sh) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + sh * p2;
    const glm::dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    const glm::dvec3 me = glm::normalize(glm::dvec3(alpha * nh.x, alpha * nh.y, std::max(0.0, nh.z)));
    const glm::dvec3 m = me.x * bx + me.y * by + me.z * n;
    const double im = glm::dot(wi, m);
    out = 2.0 * im * m - wi;
    const double co = glm::dot(n, out);
    if (!(co > 0.0) || !(im > 0.0)) return 0.0;
    // F(wi.m) / R: the tracer's weight already holds R; a Fresnel law's ratio plugs in here.
    const double fresnel_ratio = o.reflectance > 0.0 ? rough_fresnel(o, im) / o.reflectance : 0.0;
    return fresnel_ratio * ggx_g2(alpha, ci, co) / ggx_g1(alpha, ci);
}

// A cylinder with a concave face (docs/physics.md "Concave faces"): the ray's hits on its side
// surface within the height, each on the face it meets (from outside: the outer face; from
// inside: the inner one), kept where that face mirrors. With occlusion the first hit alone stops
// the ray (a face that does not mirror absorbs it); without, every mirror hit reflects a copy.
int cylinder_face_hits(const Object& o, glm::dvec3 origin, glm::dvec3 d, bool first_only, glm::dvec3 hits[2],
                       glm::dvec3 outs[2]) {
    const glm::dvec3 a = o.axis, oc = origin - o.center;
    const glm::dvec3 op = oc - glm::dot(oc, a) * a, dp = d - glm::dot(d, a) * a;
    const double A = glm::dot(dp, dp), B = glm::dot(op, dp), c = glm::dot(op, op) - o.radius * o.radius;
    if (!(A > 0.0)) return 0;
    const double disc = B * B - A * c;
    if (disc < 0.0) return 0;
    const double sq = std::sqrt(disc);
    // The roots of A t^2 + 2 B t + c, each from the form without cancellation.
    const double q = B >= 0.0 ? -(B + sq) : -(B - sq);
    double t[2] = {q / A, q != 0.0 ? c / q : 0.0};
    if (t[0] > t[1]) std::swap(t[0], t[1]);
    int n = 0;
    for (double tk : t) {
        if (!(tk > 0.0)) continue;
        const glm::dvec3 rel = oc + tk * d;
        if (std::abs(glm::dot(rel, a)) > 0.5 * o.height) continue;
        const glm::dvec3 m = (op + tk * dp) / o.radius;  // outward
        const bool inner = glm::dot(d, m) > 0.0;
        const bool mirrors = inner ? o.side != Side::outer : o.side != Side::inner;
        if (mirrors) {
            hits[n] = o.center + rel;
            outs[n] = d - 2.0 * glm::dot(d, m) * m;
            ++n;
        }
        if (first_only) break;
    }
    return n;
}

// A cone with a concave face: as cylinder_face_hits, on the frustum's side surface (the apex,
// which has no normal, reflects nothing).
int cone_face_hits(const Object& o, glm::dvec3 origin, glm::dvec3 d, bool first_only, glm::dvec3 hits[2],
                   glm::dvec3 outs[2]) {
    double t[2];
    const int count = cone_ray_roots(origin, d, o.center, o.axis, o.radius, o.radius1, o.height, t);
    int n = 0;
    for (int k = 0; k < count; ++k) {
        const glm::dvec3 hit = origin + t[k] * d, w = hit - o.center;
        const glm::dvec3 off = w - glm::dot(w, o.axis) * o.axis;
        if (!(glm::dot(off, off) > 0.0)) continue;
        const glm::dvec3 m = cone_normal_at(hit, o.center, o.axis, o.radius, o.radius1, o.height);  // outward
        const bool inner = glm::dot(d, m) > 0.0;
        const bool mirrors = inner ? o.side != Side::outer : o.side != Side::inner;
        if (mirrors) {
            hits[n] = hit;
            outs[n] = d - 2.0 * glm::dot(d, m) * m;
            ++n;
        }
        if (first_only) break;
    }
    return n;
}

// Nearest-hit tracing (docs/physics.md "Occlusion"): whether the ray origin + t d meets object o
// at some t in (0, t_max) -- a sphere's or a cylinder's side surface at a root of its quadratic
// (the cylinder's within its height), a disc's or polygon's plane inside its outline. Written
// from the ray's roots, not from reference/occlusion.cpp's closest approach, so that the two
// are independent.
bool ray_meets(const Object& o, glm::dvec3 origin, glm::dvec3 d, double t_max) {
    const glm::dvec3 oc = origin - o.center;
    auto root_in_range = [&](double A, double B, double C, auto&& accept) {
        // A t^2 + B t + C = 0, A > 0.
        const double disc = B * B - 4.0 * A * C;
        if (!(A > 0.0) || disc < 0.0) return false;
        const double sq = std::sqrt(disc);
        for (double t : {(-B - sq) / (2.0 * A), (-B + sq) / (2.0 * A)})
            if (t > 0.0 && t < t_max && accept(t)) return true;
        return false;
    };
    if (o.type == ObjectType::sphere)
        return root_in_range(glm::dot(d, d), 2.0 * glm::dot(oc, d), glm::dot(oc, oc) - o.radius * o.radius,
                             [](double) { return true; });
    if (o.type == ObjectType::cylinder) {
        const glm::dvec3 a = o.axis;
        const glm::dvec3 op = oc - glm::dot(oc, a) * a, dp = d - glm::dot(d, a) * a;
        return root_in_range(glm::dot(dp, dp), 2.0 * glm::dot(op, dp), glm::dot(op, op) - o.radius * o.radius,
                             [&](double t) { return std::abs(glm::dot(oc + t * d, a)) <= 0.5 * o.height; });
    }
    if (o.type == ObjectType::cone) {
        double t[2];
        return cone_ray_roots(origin, d, o.center, o.axis, o.radius, o.radius1, o.height, t) > 0 && t[0] < t_max;
    }
    const double dn = glm::dot(d, o.normal);
    if (dn == 0.0) return false;
    const double t = -glm::dot(oc, o.normal) / dn;
    if (!(t > 0.0 && t < t_max)) return false;
    const glm::dvec3 q = o.center + (oc + t * d);
    if (o.type == ObjectType::circle) return glm::dot(q - o.center, q - o.center) < o.radius * o.radius;
    const size_t n = o.vertices.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3& v0 = o.vertices[i];
        if (glm::dot(glm::cross(o.vertices[(i + 1) % n] - v0, q - v0), o.normal) < 0.0) return false;
    }
    return true;
}

// Whether an object other than `self` meets the ray within (0, t_max).
bool ray_blocked(const std::vector<Object>& objects, size_t self, glm::dvec3 origin, glm::dvec3 d, double t_max) {
    for (size_t k = 0; k < objects.size(); ++k)
        if (k != self && ray_meets(objects[k], origin, d, t_max)) return true;
    return false;
}

// Photons [first, last) of pair p, binned into acc (power per pixel, W). With `blockers` (the
// scene's objects, p's own at index self), a photon counts only if its first hit is p's object
// and its reflected ray reaches the floor before any other object.
void trace_range(const Pair& p, long long first, long long last, double power, Rng& rng,
                 const FloorGrid& grid, std::vector<double>& acc, const std::vector<Object>* blockers, size_t self,
                 bool occlusion) {
    const bool concave =
        (p.object.type == ObjectType::cylinder || p.object.type == ObjectType::cone) && has_inner_face(p.object);
    const glm::dvec3 L = p.light.position;
    const double weight = power * p.object.reflectance;
    const double inv_dx = 1.0 / grid.dx(), inv_dz = 1.0 / grid.dz();
    const double rho = p.light.radius;
    for (long long k = first; k < last; ++k) {
        glm::dvec3 origin = L, d;
        double w = weight;
        if (rho > 0.0) {
            // A light with a size (docs/physics.md, "Lights with a size"): a point x uniform on
            // the sphere (4 pi rho^2), then a direction uniform in the cone from x that covers
            // the object (solid angle Omega_x), weighted by Le cos_e Omega_x 4 pi rho^2 = 4 I
            // Omega_x cos_e (the caller's power is 4 I / N). Unbiased: directions outside that
            // cone miss the object, and cos_e <= 0 (the back of the sphere) carries nothing.
            const glm::dvec3 m = glm::normalize(cone_direction({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 2.0, rng));
            origin = L + rho * m;
            const Cone c = object_cone(origin, p.object);
            d = cone_direction(c.axis, c.e1, c.e2, c.one_minus_cos, rng);
            const double cos_e = glm::dot(m, d);
            if (!(cos_e > 0.0)) continue;
            w *= 2.0 * kPi * c.one_minus_cos * cos_e;
        } else {
            d = cone_direction(p.axis, p.e1, p.e2, p.one_minus_cos, rng);
        }
        glm::dvec3 hits[2], outs[2];
        const int n_hits = !concave ? int(hit_object(p, origin, d, hits[0], outs[0]))
                           : p.object.type == ObjectType::cone ? cone_face_hits(p.object, origin, d, occlusion, hits, outs)
                                                               : cylinder_face_hits(p.object, origin, d, occlusion, hits, outs);
        for (int h = 0; h < n_hits; ++h) {
            const glm::dvec3 hit = hits[h];
            glm::dvec3 out = outs[h];
            double wh = w;
            if (p.object.roughness > 0.0) {
                // The surface normal is along d - out (out = d - 2 (d.m) m).
                const glm::dvec3 normal = glm::normalize(d - out);
                wh *= rough_reflection(p.object, d, normal, out, rng);
                if (!(wh > 0.0)) continue;
            }
            // From L above the floor to a hit above it, the straight path stays above: anything else
            // met the floor first (or hit the mirror under the floor).
            if (!(origin.y > 0.0) || !(hit.y > 0.0) || !(out.y < 0.0)) continue;
            const double s = -hit.y / out.y;
            if (blockers) {
                const double t_hit = glm::dot(hit - origin, d) / glm::dot(d, d);
                if (ray_blocked(*blockers, self, origin, d, t_hit) || ray_blocked(*blockers, self, hit, out, s)) continue;
            }
            // A concave face's own wall: the reflected ray meets it again before the floor.
            if (concave && occlusion && ray_meets(p.object, hit + 1e-9 * s * out, out, s)) continue;
            const double fx = hit.x + s * out.x, fz = hit.z + s * out.z;
            const double fi = std::floor((fx - grid.x0) * inv_dx), fj = std::floor((fz - grid.z0) * inv_dz);
            if (fi < 0.0 || fj < 0.0 || fi >= grid.width || fj >= grid.height) continue;
            // Fresnel at the photon's own angle of incidence (a light with a size: per light point):
            // d - out = 2 (d.m) m, so cos(theta) = |d - out| / (2 |d|) for any kind.
            const double f = p.object.fresnel.kind == FresnelKind::none
                                 ? 1.0
                                 : fresnel_factor(p.object.fresnel, glm::length(d - out) / (2.0 * glm::length(d)));
            acc[static_cast<size_t>(fj) * grid.width + static_cast<size_t>(fi)] += wh * f;
        }
    }
}

}  // namespace

Image trace_photons(const Scene& scene, const FloorGrid& grid, long long photons_per_pair,
                    std::uint64_t seed) {
    std::vector<Pair> pairs;
    std::vector<size_t> object_of;  // pairs[k]'s object in scene.objects
    for (const Light& l : scene.lights)
        for (size_t i = 0; i < scene.objects.size(); ++i) {
            const Object& o = scene.objects[i];
            // A light inside a sphere (an invalid scene) sends nothing out of it (a cylinder's
            // inside likewise, in hit_object).
            if ((o.type != ObjectType::sphere || glm::length(l.position - o.center) > o.radius) && reflects(l, o)) {
                pairs.push_back(make_pair(l, o));
                object_of.push_back(i);
            }
        }
    const std::vector<Object>* blockers = scene.occlusion && scene.objects.size() > 1 ? &scene.objects : nullptr;

    const size_t n_pixels = static_cast<size_t>(grid.width) * grid.height;
    std::vector<std::vector<double>> acc(kStreams, std::vector<double>(n_pixels, 0.0));
    auto run_stream = [&](int stream) {
        for (size_t k = 0; k < pairs.size(); ++k) {
            std::uint64_t x = seed;  // a distinct, reproducible generator per (pair, stream)
            const std::uint64_t mix = splitmix64(x) ^ (k * 0xD1B54A32D192ED03ull) ^ stream;
            Rng rng(mix);
            const Pair& p = pairs[k];
            const double omega = 2.0 * kPi * p.one_minus_cos;  // the cone's solid angle
            const double power = (p.light.radius > 0.0 ? 4.0 * p.light.intensity : p.light.intensity * omega) /
                                 static_cast<double>(photons_per_pair);
            const long long first = photons_per_pair * stream / kStreams;
            const long long last = photons_per_pair * (stream + 1) / kStreams;
            trace_range(p, first, last, power, rng, grid, acc[stream], blockers, object_of[k], scene.occlusion);
        }
    };
    const int n_threads =
        std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kStreams);
    std::vector<std::thread> threads;
    for (int t = 0; t < n_threads; ++t)
        threads.emplace_back([&, t] {
            for (int stream = t; stream < kStreams; stream += n_threads) run_stream(stream);
        });
    for (auto& th : threads) th.join();

    Image img(grid.width, grid.height);
    const double inv_area = 1.0 / (grid.dx() * grid.dz());
    for (size_t i = 0; i < n_pixels; ++i) {
        double sum = 0.0;
        for (int s = 0; s < kStreams; ++s) sum += acc[s][i];  // fixed order: deterministic
        img.pixels[i] = static_cast<float>(sum * inv_area);
    }
    return img;
}

}  // namespace srefl::ref
