// The double ray tracer's faces (host/reference/camera_view.hpp): rays worked out by hand in an
// open tube (its inner wall by the cylinder's side: the reflections inside, the third mirror's
// environment, the faces that are not mirrors black), and the cone's hits against its ray roots
// (host/reference/cone.hpp's cone_ray_roots, which share the camera view's quadratic) held to the
// frustum's own equation.
#include "reference/camera_view.hpp"
#include "reference/cone.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <random>

namespace {

using glm::dvec3;
using namespace srefl;

const dvec3 kEnvironment(0.1, 0.2, 0.3);

// A vertical tube: axis y through (0, 2, 0), radius 0.5, from y = 1.5 to 2.5; no light (the floor
// is black), so a ray's radiance is the environment times the reflectances it met.
Scene tube(Side side) {
    Scene s;
    Object o;
    o.type = ObjectType::cylinder;
    o.center = dvec3(0.0, 2.0, 0.0), o.axis = dvec3(0.0, 1.0, 0.0), o.radius = 0.5, o.height = 1.0;
    o.reflectance = 0.7, o.side = side;
    s.objects = {o};
    s.environment = kEnvironment;
    return s;
}

void expect_radiance(const Scene& s, dvec3 o, dvec3 d, dvec3 want, const char* what) {
    const dvec3 got = ref::view_ray_radiance(s, Method::exact, o, glm::normalize(d));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-15) << what << " channel " << c;
}

TEST(CameraViewFaces, OpenTubeInnerWall) {
    const double R = 0.7;
    for (Side side : {Side::outer, Side::inner, Side::both}) {
        const Scene s = tube(side);
        const double inner = side == Side::outer ? 0.0 : 1.0, outer = side == Side::inner ? 0.0 : 1.0;
        // Up through the bottom opening (x = 0.39 at y = 1.5), the wall x = 0.5 at y = 1.867, then
        // out of the top: one reflection.
        expect_radiance(s, dvec3(0.0, 0.2, 0.0), dvec3(0.3, 1.0, 0.0), inner * R * kEnvironment, "one reflection");
        // From just under the bottom rim: x = 0.5 at y = 1.75, x = -0.5 at 2.35, out at the top.
        expect_radiance(s, dvec3(0.0, 1.45, 0.0), dvec3(1.0, 0.6, 0.0), inner * R * R * kEnvironment, "two reflections");
        // Flatter: walls at y = 1.6, 1.9, 2.2: the third mirror takes the environment times two.
        expect_radiance(s, dvec3(0.0, 1.45, 0.0), dvec3(1.0, 0.3, 0.0), inner * R * R * kEnvironment, "a third mirror");
        // The outer face from outside, straight on: back along +x to the environment.
        expect_radiance(s, dvec3(2.0, 2.0, 0.0), dvec3(-1.0, 0.0, 0.0), outer * R * kEnvironment, "outer face");
    }
}

// A frustum narrowing upward (axis y, radius 0.6 at y = 1.5, 0.4 at y = 2.5) with each side: its
// inner face mirrors where the side says so, as the tube's.
TEST(CameraViewFaces, ConeInnerWall) {
    const double R = 0.7;
    for (Side side : {Side::outer, Side::inner, Side::both}) {
        Scene s;
        Object o;
        o.type = ObjectType::cone;
        o.center = dvec3(0.0, 2.0, 0.0), o.axis = dvec3(0.0, 1.0, 0.0), o.height = 1.0;
        o.radius = 0.6, o.radius1 = 0.4, o.reflectance = R, o.side = side;
        s.objects = {o};
        s.environment = kEnvironment;
        const double inner = side == Side::outer ? 0.0 : 1.0, outer = side == Side::inner ? 0.0 : 1.0;
        // Up through the bottom opening (x = 0.39 at y = 1.5), the wall x = 0.516 at y = 1.92 (its
        // radius there 0.9 - 0.2 y), reflected to (-0.66, 0.81), out of the top at x = 0.04.
        expect_radiance(s, dvec3(0.0, 0.2, 0.0), dvec3(0.3, 1.0, 0.0), inner * R * kEnvironment, "one reflection");
        // The outer face from outside at y = 2 (x = 0.5): reflected up to the environment.
        expect_radiance(s, dvec3(2.0, 2.0, 0.0), dvec3(-1.0, 0.0, 0.0), outer * R * kEnvironment, "outer face");
    }
}

// Random rays at a frustum from around it: the first object matches the cone's own roots, and
// the radiance is the reflected ray's times R on the outer face, 0 on the inner (a cone's inside
// is no mirror).
TEST(CameraViewFaces, ConeHitsMatchItsRayRoots) {
    Scene s;
    Object c;
    c.type = ObjectType::cone;
    c.center = dvec3(0.2, 2.5, -0.1), c.axis = glm::normalize(dvec3(0.3, 1.0, 0.2)), c.height = 1.2;
    c.radius = 0.2, c.radius1 = 0.7, c.reflectance = 0.6;
    s.objects = {c};
    s.environment = kEnvironment;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hits = 0, inside = 0;
    for (int k = 0; k < 4000; ++k) {
        const dvec3 o = c.center + 3.0 * glm::normalize(dvec3(u(rng), u(rng), u(rng)));
        if (!(o.y > 0.0)) continue;
        const dvec3 d = glm::normalize(c.center + 0.9 * dvec3(u(rng), u(rng), u(rng)) - o);
        double t[2];
        const int n = ref::cone_ray_roots(o, d, c.center, c.axis, c.radius, c.radius1, c.height, t);
        const double floor_t = d.y < 0.0 ? -o.y / d.y : INFINITY;
        const bool hit = n > 0 && t[0] < floor_t;
        ASSERT_EQ(ref::view_first_object(s, o, d), hit ? 0 : -1) << "ray " << k;
        if (!hit) continue;
        ++hits;
        const dvec3 X = o + t[0] * d, N = ref::cone_normal_at(X, c.center, c.axis, c.radius, c.radius1, c.height);
        // The hit is on the frustum, by its own equation (the roots share cone.cpp's quadratic with
        // the camera view): its distance from the axis is the radius at its height, within the height.
        const double z = glm::dot(X - c.center, c.axis);
        EXPECT_LE(std::abs(z), 0.5 * c.height + 1e-12) << "ray " << k;
        EXPECT_NEAR(glm::length(X - c.center - z * c.axis), c.radius + (c.radius1 - c.radius) * (z / c.height + 0.5), 1e-12)
            << "ray " << k;
        dvec3 want(0.0);
        if (glm::dot(N, d) < 0.0) {
            const dvec3 r = d - 2.0 * glm::dot(d, N) * N;
            // The reflected ray leaves the convex outer face: the environment, or the black floor.
            want = r.y > 0.0 ? c.reflectance * kEnvironment : dvec3(0.0);
        } else {
            ++inside;
        }
        const dvec3 got = ref::view_ray_radiance(s, Method::exact, o, d);
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got[ch], want[ch], 1e-15) << "ray " << k;
    }
    std::printf("CameraViewFaces: %d of 4000 rays meet the cone, %d on its inside\n", hits, inside);
    EXPECT_GT(hits, 1000);
    EXPECT_GT(inside, 20);
}

}  // namespace

// A mirror's Fresnel factor in the camera view, by hand: a horizontal disc at y = 2 facing up,
// no light, the ray from above at angle theta to the normal; it sees the environment times
// R F(theta) (Schlick's r0 + (1 - r0)(1 - c)^5 written out here, and glass's unpolarized
// dielectric Fresnel from Snell's law, not the library's complex-index form).
TEST(CameraViewFaces, MirrorsTakeFresnelAtTheRaysAngle) {
    Scene s;
    Object disc;
    disc.type = ObjectType::circle, disc.center = dvec3(0.0, 2.0, 0.0), disc.radius = 1.0;
    disc.normal = dvec3(0.0, 1.0, 0.0), disc.reflectance = 0.9;
    s.environment = kEnvironment;
    for (double theta_deg : {0.0, 30.0, 60.0, 85.0}) {
        const double theta = theta_deg * M_PI / 180.0, c = std::cos(theta);
        const dvec3 d(std::sin(theta), -c, 0.0), o = dvec3(0.0, 2.0, 0.0) - 1.5 * d;
        disc.fresnel.kind = FresnelKind::schlick, disc.fresnel.r0 = 0.04;
        s.objects = {disc};
        const double schlick = 0.04 + 0.96 * std::pow(1.0 - c, 5.0);
        expect_radiance(s, o, d, 0.9 * schlick * kEnvironment, "Schlick");
        disc.fresnel.kind = FresnelKind::complex, disc.fresnel.n = 1.5, disc.fresnel.k = 0.0;
        s.objects = {disc};
        const double st = std::sin(theta) / 1.5, ct = std::sqrt(1.0 - st * st);
        const double rs = (c - 1.5 * ct) / (c + 1.5 * ct), rp = (1.5 * c - ct) / (1.5 * c + ct);
        const dvec3 got = ref::view_ray_radiance(s, Method::exact, o, d);
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(got[ch], 0.9 * 0.5 * (rs * rs + rp * rp) * kEnvironment[ch], 1e-14) << "glass at " << theta_deg;
    }
}
