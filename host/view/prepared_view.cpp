#include "view/prepared_view.hpp"

#include "draw/footprint_terms.hpp"
#include "draw/shadow_pairs.hpp"
#include "view/view_geometry.hpp"

#include <algorithm>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <utility>

namespace srefl {
namespace {

// Equal bit for bit: what the blocks would hold is then the same (-0 is not 0 here).
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(glm::dvec3 a, glm::dvec3 b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }
bool same(const Light& a, const Light& b);
bool same(const Object& a, const Object& b);
template <class T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (!same(a[i], b[i])) return false;
    return true;
}

// A new field of these must be compared below: the sizes catch one added (LP64).
static_assert(sizeof(void*) != 8 || (sizeof(Light) == 64 && sizeof(Object) == 280 && sizeof(Camera) == 56 &&
                                     sizeof(Scene) == 176 && sizeof(ViewSettings) == 64),
              "a new field of Light, Object, Camera, Scene or ViewSettings: compare it in prepared_view.cpp");

bool same(const Light& a, const Light& b) {
    return same(a.position, b.position) && same(a.intensity, b.intensity) && same(a.radius, b.radius) &&
           same(a.color, b.color);
}

bool same(const Object& a, const Object& b) {
    return a.type == b.type && same(a.center, b.center) && same(a.radius, b.radius) &&
           same(a.reflectance, b.reflectance) && same(a.normal, b.normal) && same(a.vertices, b.vertices) &&
           same(a.axis, b.axis) && same(a.height, b.height) && same(a.roughness, b.roughness) && a.side == b.side &&
           same(a.radius1, b.radius1) && a.fresnel.kind == b.fresnel.kind && same(a.fresnel.r0, b.fresnel.r0) &&
           same(a.fresnel.n, b.fresnel.n) && same(a.fresnel.k, b.fresnel.k) &&
           same(a.channels.reflectance, b.channels.reflectance) && same(a.channels.r0, b.channels.r0) &&
           same(a.channels.n, b.channels.n) && same(a.channels.k, b.channels.k);
}

bool same(const Camera& a, const Camera& b) {
    return same(a.position, b.position) && same(a.target, b.target) && same(a.fov_deg, b.fov_deg);
}

// Everything but the camera, the albedo and the environment (each of which rebuilds less).
bool same_objects_and_lights(const Scene& a, const Scene& b) {
    return same(a.lights, b.lights) && same(a.objects, b.objects) && same(a.floor_albedo_rgb, b.floor_albedo_rgb) &&
           a.colour == b.colour && a.occlusion == b.occlusion;
}

}  // namespace

bool operator==(const ViewSettings& a, const ViewSettings& b) {
    return a.method == b.method && a.reflection_only == b.reflection_only && same(a.exposure, b.exposure) &&
           same(a.sphere_cutoff, b.sphere_cutoff) && a.footprints == b.footprints &&
           same(a.footprint_margin_pixels, b.footprint_margin_pixels) && a.shadows == b.shadows &&
           a.sphere_table == b.sphere_table && a.sized_sphere_table == b.sized_sphere_table &&
           a.filtered_edges == b.filtered_edges && a.shading_samples == b.shading_samples && a.linear == b.linear;
}

ViewFloor view_trace(const Scene& scene, const ViewSettings& settings) {
    DrawListOptions options;
    options.method = settings.method == Method::splat ? Method::exact : settings.method;
    options.cull = false;
    options.every_light = true;
    ViewFloor f{make_draw_list(scene, options), {}};
    f.variant = variant_of(f.drawn, options.method, 1);
    f.variant.direct_shadows = !scene.objects.empty();
    return f;
}

ViewSight view_sight(const Scene& scene, int width, int height, bool splits) {
    ViewSight v;
    v.origin = view_origin(scene);
    v.clip = glm::mat4(view_clip_matrix(scene.camera, v.origin, width, height));
    v.half = float(view_floor_half(scene, v.origin));
    v.seen = visible_floor(glm::dmat4(v.clip), v.half);
    if (v.seen) v.seen->x0 += v.origin.x, v.seen->x1 += v.origin.x, v.seen->z0 += v.origin.z, v.seen->z1 += v.origin.z;
    // view_splits_footprints, from the same clip and floor quad.
    v.has_splits = splits;
    v.splits = splits && view_footprint_aspect(glm::dmat4(v.clip), double(v.half), width, height) >
                             kFootprintStripAspect / 1.25;
    return v;
}

ViewFloor view_floor(const Scene& scene, const ViewSettings& settings, int width, int height) {
    return view_floor(scene, settings, view_sight(scene, width, height, settings.filtered_edges));
}

ViewFloor view_floor(const Scene& scene, const ViewSettings& settings, const ViewSight& sight) {
    // The reflection: only the objects whose reflection reaches the floor where the camera sees
    // it (the floor pass's culling, with the visible floor as extent); the direct light: every light.
    const glm::dvec3 origin = sight.origin;
    const float half = sight.half;
    const std::optional<FloorGrid>& seen = sight.seen;
    // The direct light's shadows: compiled in where some object may stand between a light and
    // the floor the camera sees (draw/shadow_pairs.hpp); then every object is drawn, as a blocker
    // need not reflect onto the floor (its reflection terms are 0 where culling would drop it).
    const bool shadows = settings.shadows && !settings.reflection_only &&
                         (seen ? scene_may_shadow_floor(scene, seen->x0, seen->z0, seen->x1, seen->z1)
                               : scene_may_shadow_floor(scene, origin.x - half, origin.z - half, origin.x + half,
                                                        origin.z + half));
    DrawListOptions options;
    options.method = settings.method;
    options.extent = seen ? &*seen : nullptr;
    options.every_light = true;
    options.cull = !shadows;
    ViewFloor f{make_draw_list(scene, options), {}};
    FloorVariant& variant = f.variant;
    variant = variant_of(f.drawn, settings.method, 1);
    variant.filtered_edges = settings.filtered_edges;
    variant.footprint_strips = settings.filtered_edges && sight.splits;
    variant.view_samples = std::max(1, settings.shading_samples);
    variant.direct_shadows = shadows;
    if (settings.method != Method::paper && variant.spheres > 0)
        variant.sphere_table = settings.sphere_table > 0 ? settings.sphere_table
                               : variant.sized_lights    ? settings.sized_sphere_table
                                                         : 0;
    return f;
}

unsigned PreparedView::update(const Scene& scene, const ViewSettings& settings) {
    const bool was_prepared = prepared_;
    const bool everything = !prepared_ || settings != settings_ || !same_objects_and_lights(scene, scene_);
    unsigned parts = everything ? unsigned(kViewPartsAll) : 0u;
    const bool camera_moved = !was_prepared || !same(scene.camera, scene_.camera);
    if (!everything) {
        if (camera_moved) parts |= kViewPartFloor | kViewPartViewBlock | kViewPartTraceBlock;
        if (!same(scene.floor_albedo, scene_.floor_albedo)) parts |= kViewPartViewBlock;
        if (!same(scene.environment, scene_.environment)) parts |= kViewPartTraceBlock;
    }
    if (settings.reflection_only) parts &= ~unsigned(kViewPartTrace | kViewPartTraceBlock);  // no rays drawn
    if (parts == 0) return 0;
    prepared_ = false;  // until every part is rebuilt
    ViewFrame& f = frame_;
    if (everything) f.sphere_cutoff = settings.sphere_cutoff;
    if (parts & kViewPartFloor) {
        const glm::dvec3 origin = view_origin(scene);
        const double half = double(float(view_floor_half(scene, origin)));
        if (camera_moved || !same(origin, f.sight.origin) || !same(half, double(f.sight.half)) ||
            (settings.filtered_edges && !f.sight.has_splits))
            f.sight = view_sight(scene, width_, height_, settings.filtered_edges);
        f.floor = view_floor(scene, settings, f.sight);
        const FloorVariant& variant = f.floor.variant;
        f.light_sizes.reset();
        if (variant.direct_shadows && variant.sized_lights && variant.circles == 0 && variant.polygons == 0 &&
            variant.spheres == 0 && variant.cylinders == 0)
            f.light_sizes = pack_light_sizes_block(f.floor.drawn);
        f.by_footprints = false;
        f.footprint_terms = 0;
        f.full_floor = ViewFloor{};
        f.footprints.clear();
        if (settings.footprints && footprints_apply(variant)) {
            // The margin: the footprint's largest pixel on the floor (at a corner: |F - eye|^2 is convex).
            const FootprintMargin margin = [&](const std::vector<glm::dvec2>& tight) {
                double m = 0.0;
                for (glm::dvec2 c : tight) m = std::max(m, pixel_floor_size(c, scene.camera, height_));
                return settings.footprint_margin_pixels * m;
            };
            FootprintSplit split = split_footprints(f.floor.drawn, settings.method, margin);
            f.footprint_terms = int(split.terms.size());
            f.by_footprints = !split.terms.empty() || settings.footprint_margin_pixels < 0.0;
            if (f.by_footprints) {
                f.full_floor.drawn = std::move(split.full_floor);
                // The exact spheres are never bounded: the full floor keeps all of the drawn list's,
                // in its order, so the tables filled for it serve.
                f.full_floor.variant = variant_of(f.full_floor.drawn, settings.method, 1);
                f.full_floor.variant.sphere_table = f.full_floor.variant.spheres > 0 ? variant.sphere_table : 0;
                for (FootprintTerm& t : split.terms) {
                    ViewFootprint d;
                    d.variant = variant_of(t.drawn, settings.method, 1);
                    d.block = pack_footprint_block(t.corners, glm::dmat4(f.sight.clip), f.sight.origin);
                    d.corners = int(t.corners.size());
                    d.drawn = std::move(t.drawn);
                    f.footprints.push_back(std::move(d));
                }
            }
        }
        ++rebuilds_.floor;
    }
    if (parts & kViewPartViewBlock) {
        const double exposure = settings.exposure > 0.0 ? settings.exposure : auto_exposure(scene);
        ViewStd140& block = f.view;
        block = ViewStd140{};
        std::copy(glm::value_ptr(f.sight.clip), glm::value_ptr(f.sight.clip) + 16, block.clip);
        const float floor[4] = {-f.sight.half, -f.sight.half, f.sight.half, f.sight.half};
        std::copy(floor, floor + 4, block.floor);
        block.shading[0] = float(scene.floor_albedo);
        block.shading[1] = float(exposure);
        block.shading[2] = settings.reflection_only ? 0.0f : 1.0f;
        block.shading[3] = settings.linear ? 1.0f : 0.0f;
        f.terms_view = block;
        f.terms_view.shading[2] = 0.0f;  // the object alone: no direct light
        ++rebuilds_.view_block;
    }
    if (parts & kViewPartTrace) {
        f.trace = view_trace(scene, settings);
        f.trace_light_sizes.reset();  // the light spheres' radii where no object's block holds them (cones' does not)
        const FloorVariant& v = f.trace.variant;
        if (v.sized_lights && v.circles == 0 && v.polygons == 0 && v.spheres == 0 && v.cylinders == 0)
            f.trace_light_sizes = pack_light_sizes_block(f.trace.drawn);
        ++rebuilds_.trace;
    }
    if (parts & kViewPartTraceBlock) {
        f.trace_block = pack_trace_block(scene, f.sight.origin, width_, height_);
        ++rebuilds_.trace_block;
    }
    scene_ = scene, settings_ = settings;
    prepared_ = true;
    return parts;
}

}  // namespace srefl
