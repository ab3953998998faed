#include "bench/suite.hpp"

#include <cmath>

namespace srefl::bench {
namespace {

Object circle(glm::dvec3 center, double r) {
    Object o;
    o.type = ObjectType::circle, o.center = center, o.radius = r;
    return o;
}

Object sphere(glm::dvec3 center, double r) {
    Object o;
    o.type = ObjectType::sphere, o.center = center, o.radius = r;
    return o;
}

// A horizontal square plate of half-side a at height y (the loaded polygon's fields: centroid,
// normal for counter-clockwise vertices, bounding radius).
Object square_plate(double y, double a) {
    Object o;
    o.type = ObjectType::polygon;
    o.vertices = {{a, y, 0}, {0, y, -a}, {-a, y, 0}, {0, y, a}};  // a diamond: a square turned 45 degrees
    o.center = {0, y, 0}, o.normal = {0, 1, 0}, o.radius = a;
    return o;
}

Object lying_can(glm::dvec3 center, double r, double h) {
    Object o;
    o.type = ObjectType::cylinder, o.center = center, o.axis = {1, 0, 0}, o.radius = r, o.height = h;
    return o;
}

BenchScene make(std::string name, std::string kind, std::string note, glm::dvec3 light, std::vector<Object> objects,
                double cx, double cz, double half_z) {
    BenchScene b{std::move(name), std::move(kind), std::move(note), Scene{}, cx, cz, half_z, 0, 0};
    b.scene.lights = {Light{light, 1.0}};
    b.scene.objects = std::move(objects);
    return b;
}

}  // namespace

std::vector<BenchScene> accuracy_suite(bool quick) {
    std::vector<BenchScene> s;
    // Fig. 3a: d = 2, yl = 1, h = 1: patch center 0, r1 = r (1 + d/h) = 1.5 (docs/physics.md).
    s.push_back(make("circle_fig3a", "circle", "Fig. 3a: disc r 0.5 at height 2, light straight below at 1",
                     {0, 1, 0}, {circle({0, 2, 0}, 0.5)}, 0.0, 0.0, 1.8));
    // Fig. 4a: the docs/physics.md example (only 0.41 of 0.59 units of power land within 8 radii).
    s.push_back(make("sphere_fig4a", "sphere", "Fig. 4a: sphere r 0.5 at height 2, light straight below at 0.8",
                     {0, 0.8, 0}, {sphere({0, 2, 0}, 0.5)}, 0.0, 0.0, 1.8));
    // Fig. 3a with a light of radius 0.1 (rho/D = 0.1): the sized closed form, its penumbra, against
    // the exact cone integral; the point light's rows are circle_fig3a's. Its exact reference costs
    // ~10 ms a pixel (minutes at the error grid's 384x216): --quick measures its error on a 48x27
    // grid (~10 s). (A sized sphere's exact reference, the surface integral, costs ~25 ms a pixel:
    // not in the accuracy suite; edge_suite() has its real-time rows.)
    s.push_back(make("circle_fig3a_sized", "circle", "Fig. 3a with a light of radius 0.1 (rho/D = 0.1)", {0, 1, 0},
                     {circle({0, 2, 0}, 0.5)}, 0.0, 0.0, 1.8));
    s.back().scene.lights[0].radius = 0.1;
    s.back().quick_error_width = 48, s.back().quick_error_height = 27;
    if (quick) return s;
    // Fig. 3b: h = 0.8: patch center x = -d xl/h = -1.5, r1 = 1.75.
    s.push_back(make("circle_fig3b", "circle", "Fig. 3b: the same disc, light offset to (0.6, 1.2, 0)",
                     {0.6, 1.2, 0}, {circle({0, 2, 0}, 0.5)}, -1.5, 0.0, 2.0));
    // Hard: the light 1e-3 under the disc's plane: r1 = 1000.5, center (-600, -200); the paper's
    // forward form divides by h (docs/physics.md, "Two ways to evaluate it").
    s.push_back(make("circle_near_plane", "circle", "hard: light 0.001 under the disc's plane, offset (0.3, 0.1)",
                     {0.3, 1.999, 0.1}, {circle({0, 2, 0}, 0.5)}, -600.0, -200.0, 1100.0));
    // Fig. 4b: |xl| < r, the paper's condition (6).
    s.push_back(make("sphere_fig4b", "sphere", "Fig. 4b: the same sphere, light offset to (0.3, 1.0, 0)",
                     {0.3, 1.0, 0}, {sphere({0, 2, 0}, 0.5)}, -0.6, 0.0, 1.8));
    // Hard: the light beside the sphere, near its surface (D = 2.01 r): the paper's tangency
    // disc is steep and its projected patch is no longer an ellipse.
    // Issue 12: a square plate (the paper's method is exact: its characteristic points) and a
    // horizontal can (exact under both methods: the sphere's in-plane solver, 2 Halley steps).
    s.push_back(make("polygon_plate", "polygon", "square plate (diagonal 1) at height 2, light below at (0.2, 1, 0.1)",
                     {0.2, 1.0, 0.1}, {square_plate(2.0, 0.5)}, 0.2, 0.1, 2.0));
    s.push_back(make("cylinder_can", "cylinder", "horizontal can r 0.4, length 2 at height 2, light below at (0.1, 1, 0.05)",
                     {0.1, 1.0, 0.05}, {lying_can({0, 2, 0}, 0.4, 2.0)}, 0.0, 0.0, 3.0));
    // A wide floor (107 x 60 units) under Fig. 4a: where the spheres' early-out (E < 1e-3 of the
    // peak, ref::sphere_cutoff_radius) skips the solve on most fragments.
    s.push_back(make("sphere_wide", "sphere", "Fig. 4a on a wide floor, 30 units each side of the sphere in z",
                     {0, 0.8, 0}, {sphere({0, 2, 0}, 0.5)}, 0.0, 0.0, 30.0));
    s.push_back(make("sphere_beside", "sphere", "hard: light beside the sphere at (0.9, 1.6, 0.2), D = 2.01 r",
                     {0.9, 1.6, 0.2}, {sphere({0, 2, 0}, 0.5)}, -1.5, 0.0, 2.0));
    return s;
}

std::vector<BenchScene> edge_suite() {
    std::vector<BenchScene> s;
    for (double rho : {0.0, 0.1}) {
        const std::string light = rho > 0.0 ? "sized" : "point";
        const std::string size = rho > 0.0 ? "a light of radius 0.1 (rho/D = 0.1)" : "a point light";
        s.push_back(make("edge_circle_" + light, "edge", "Fig. 3a's disc, " + size, {0, 1, 0}, {circle({0, 2, 0}, 0.5)},
                         0.0, 0.0, 1.8));
        s.back().scene.lights[0].radius = rho;
        // Fig. 4b: the paper's model has the tangency disc's hard edge; the exact field none.
        s.push_back(make("edge_sphere_" + light, "edge", "Fig. 4b's sphere, " + size, {0.3, 1.0, 0},
                         {sphere({0, 2, 0}, 0.5)}, -0.6, 0.0, 1.8));
        s.back().scene.lights[0].radius = rho;
    }
    return s;
}

std::vector<BenchScene> composition_suite(const std::vector<int>& counts) {
    std::vector<BenchScene> s;
    for (int n : counts) {
        const int side = int(std::ceil(std::sqrt(double(n))));
        std::vector<Object> objects;
        int circles = 0;
        for (int k = 0; k < n; ++k) {
            const double x = 1.4 * (k % side - (side - 1) / 2.0), z = 1.4 * (k / side - (side - 1) / 2.0);
            if (k % 2 == 0) {
                // Every second circle under the light (y 0.6 < 1): its reflection goes up; culled.
                objects.push_back(circle({x, circles++ % 2 == 0 ? 2.0 : 0.6, z}, 0.4));
            } else {
                objects.push_back(sphere({x, 2.0, z}, 0.4));
            }
        }
        s.push_back(make("multi_" + std::to_string(n), "multi",
                         std::to_string(n) + " objects, kinds alternating, every second circle under the light",
                         {0.1, 1.0, 0.05}, objects, 0.0, 0.0, 4.5));
        // These rows measure the cost of composing additive terms; the low circles would block
        // some of the spheres' light (docs/physics.md "Occlusion": its own rows, occlusion_suite).
        s.back().scene.occlusion = false;
    }
    return s;
}

std::vector<BenchScene> occlusion_suite() {
    Object disc = circle({0, 2, 0}, 0.5);
    disc.normal = {0, -1, 0};
    return {make("occlusion_beam", "occlusion", "a sphere r 0.3 under a disc's reflected beam (the disc of Fig. 3a)",
                 {0.05, 1.0, 0.02}, {disc, sphere({0.7, 0.6, 0.1}, 0.3)}, 0.0, 0.0, 2.0)};
}

FloorGrid grid_of(const BenchScene& s, int width, int height) {
    const double half_x = s.half_z * width / height;
    return FloorGrid{s.cx - half_x, s.cz - s.half_z, s.cx + half_x, s.cz + s.half_z, width, height};
}

}  // namespace srefl::bench
