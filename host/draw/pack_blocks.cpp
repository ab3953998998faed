#include "draw/pack_blocks.hpp"

#include "draw/float_guard.hpp"
#include "reference/camera_view.hpp"
#include "reference/circle.hpp"
#include "reference/polygon.hpp"
#include "reference/sphere_cutoff.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <map>

namespace srefl {
namespace {

// ref::sphere_cutoff_radius costs a few ms a pair; the viewer builds its blocks every frame
// while the scene changes only on a key: remember the answers (one thread only).
double cached_cutoff_radius(const Light& l, const Object& o, double epsilon) {
    using Key = std::array<double, 10>;
    static std::map<Key, double> cache;
    const Key key{l.position.x, l.position.y, l.position.z, l.intensity, o.center.x, o.center.y, o.center.z,
                  o.radius, o.reflectance, epsilon};
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    if (cache.size() > 4096) cache.clear();
    return cache[key] = ref::sphere_cutoff_radius(l.position, l.intensity, o.center, o.radius, o.reflectance, epsilon);
}

void put3(float* out, glm::vec3 v) { out[0] = v.x, out[1] = v.y, out[2] = v.z; }

// Appends the elements' bytes to the block.
template <class T>
void append(std::vector<unsigned char>& bytes, const std::vector<T>& elements) {
    const size_t at = bytes.size();
    bytes.resize(at + elements.size() * sizeof(T));
    if (!elements.empty()) std::memcpy(bytes.data() + at, elements.data(), elements.size() * sizeof(T));
}

// SreflOcclusion: the terms' masks, then the blockers by kind, positions relative to the origin.
void pack_occlusion_block(const DrawList& d, glm::dvec3 origin, std::vector<unsigned char>& bytes) {
    const BlockCounts counts = block_counts(d);
    if (d.occlusion.too_many_blockers)
        throw BlockLimitError("the floor shader's occlusion takes at most " + std::to_string(kMaxBlockersPerKind) +
                              " objects of a kind that block another's light");
    if (std::size_t(counts.occlusion_terms + counts.blocker_vec4s) * 16 > kMaxUniformBlockBytes)
        throw BlockLimitError("the floor shader's occlusion takes at most " + std::to_string(kMaxUniformBlockBytes / 16) +
                              " light x object terms and blockers' vec4s together");
    std::vector<TermBlockersStd140> masks;
    for (const auto& m : d.occlusion.masks) masks.push_back({{m[0], m[1], m[2], m[3]}});
    masks.resize(size_t(counts.occlusion_terms));  // no light: one light's terms, never lit
    std::vector<BlockerStd140> blockers;
    auto put = [&](glm::dvec3 v, double w) {
        const glm::vec3 f(v);
        blockers.push_back({{f.x, f.y, f.z, float(w)}});
    };
    for (const Object& o : d.occlusion.blockers[int(OcclusionKind::circle)])
        put(o.center - origin, o.radius), put(o.normal, 0.0);
    for (const Object& o : d.occlusion.blockers[int(OcclusionKind::sphere)]) put(o.center - origin, o.radius);
    for (const Object& o : d.occlusion.blockers[int(OcclusionKind::polygon)]) {
        std::vector<glm::vec3> f;
        for (const glm::dvec3& v : o.vertices) f.push_back(glm::vec3(v - origin));
        for (size_t i = 0; i < size_t(ref::kPolygonMaxVertices); ++i)
            if (i < o.vertices.size()) put(o.vertices[i] - origin, 0.0);
            else blockers.push_back({{0.0f, 0.0f, 0.0f, 0.0f}});
        put(o.center - origin, double(o.vertices.size()));
        // An outline float32 cannot hold would block every segment through its plane: none.
        put(float_outline_holds(glm::vec3(o.center - origin), f, o.normal) ? o.normal : glm::dvec3(0.0), 0.0);
    }
    for (const Object& o : d.occlusion.blockers[int(OcclusionKind::cylinder)])
        put(o.center - origin, o.radius), put(o.axis, o.height);
    blockers.resize(size_t(counts.blocker_vec4s));
    append(bytes, masks);
    append(bytes, blockers);
}

}  // namespace

PackedBlock pack_trace_block(const Scene& scene, glm::dvec3 origin, int width, int height) {
    const ref::CameraFrame frame = ref::camera_frame(scene.camera, width, height);
    double size = glm::length(scene.camera.position - origin);
    for (const Object& o : scene.objects) size = std::max(size, glm::length(o.center - origin) + o.radius);
    for (const Light& l : scene.lights) size = std::max(size, glm::length(l.position - origin) + l.radius);
    TraceStd140 t{};
    put3(t.eye, glm::vec3(scene.camera.position - origin));
    t.eye[3] = float(kTraceRayStart * size);
    put3(t.right, glm::vec3(frame.right * (frame.tan_half_fov * frame.aspect)));
    t.right[3] = float(width);
    put3(t.up, glm::vec3(frame.up * frame.tan_half_fov));
    t.up[3] = float(height);
    put3(t.forward, glm::vec3(frame.forward));
    put3(t.environment, glm::vec3(scene.environment));
    PackedBlock out{kBindingTrace, kBlockTrace, std::vector<unsigned char>(sizeof t)};
    std::memcpy(out.bytes.data(), &t, sizeof t);
    return out;
}

PackedBlock pack_light_sizes_block(const DrawList& d) {
    std::vector<LightSizeStd140> sizes;
    for (const Light& l : d.lights) {
        LightSizeStd140 e{};
        e.radius = float(l.radius);
        sizes.push_back(e);
    }
    if (sizes.empty()) sizes.push_back(LightSizeStd140{});  // the block needs one element
    PackedBlock out{kBindingLightSizes, kBlockLightSizes, {}};
    append(out.bytes, sizes);
    return out;
}

BlockCounts block_counts(const DrawList& d) {
    BlockCounts c;
    c.lights = std::max<int>(1, int(d.lights.size()));
    c.circles = int(d.circles.size());
    c.horizontal_circles = d.horizontal_circles;
    c.spheres = int(d.spheres.size());
    c.polygons = int(d.polygons.size());
    c.polygon_patches = d.polygon_patches && !d.polygons.empty();
    c.cylinders = int(d.cylinders.size());
    c.cones = int(d.cones.size());
    c.sized_lights = has_sized_light(d);
    if (!d.occlusion.empty()) {
        c.occlusion_terms = c.lights * d.occlusion.mirrors;
        for (int k = 0; k < kOcclusionKinds; ++k)
            c.blocker_vec4s += int(d.occlusion.blockers[size_t(k)].size()) * kBlockerVec4s[k];
        c.blocker_vec4s = std::max(c.blocker_vec4s, 1);
    }
    const std::array<bool, kFresnelKinds> fresnel = fresnel_kinds(d);
    for (int kind = 0; kind < kFresnelKinds; ++kind)
        c.fresnel_objects += fresnel[size_t(kind)] ? int(fresnel_kind_objects(d, kind).size()) : 0;
    return c;
}

std::vector<PackedBlock> pack_floor_blocks(const DrawList& d, glm::dvec3 origin, double sphere_cutoff) {
    if (d.circles.size() > kMaxObjectsPerKind || d.spheres.size() > kMaxObjectsPerKind || d.lights.size() > kMaxLights)
        throw BlockLimitError("the floor shader takes at most " + std::to_string(kMaxObjectsPerKind) +
                              " objects of a kind and " + std::to_string(kMaxLights) + " lights");
    if (d.polygons.size() > kMaxPolygons || d.cylinders.size() > kMaxCylinders || d.cones.size() > kMaxCones ||
        (d.polygon_patches && std::max<size_t>(1, d.lights.size()) * d.polygons.size() > kMaxPolygonPairs))
        throw BlockLimitError("the floor shader takes at most " + std::to_string(kMaxPolygons) + " polygons, " +
                              std::to_string(kMaxPolygonPairs) + " light x polygon pairs and " +
                              std::to_string(kMaxCylinders) + " cylinders");
    std::vector<PackedBlock> out;
    auto block = [&](int binding, const char* name) -> std::vector<unsigned char>& {
        out.push_back({binding, name, {}});
        return out.back().bytes;
    };
    std::vector<glm::dvec3> lights_rel;
    for (const Light& l : d.lights) lights_rel.push_back(l.position - origin);

    std::vector<LightStd140> lights;
    for (const Light& l : d.lights) {
        LightStd140 e{};
        put3(e.position, glm::vec3(l.position - origin));
        e.intensity = float(l.intensity);
        lights.push_back(e);
    }
    if (lights.empty()) lights.push_back(LightStd140{});  // the block needs one element, never lit
    append(block(kBindingLights, kBlockLights), lights);

    if (!d.circles.empty()) {
        std::vector<CircleCenterStd140> centers;
        std::vector<CircleNormalStd140> normals;
        for (const Object& o : d.circles) {
            CircleCenterStd140 c{};
            // Rounding must not move a light across a disc's plane (docs/stability.md).
            put3(c.center, float_disc_center(o.center - origin, o.normal, lights_rel));
            c.radius = float(o.radius);
            centers.push_back(c);
            CircleNormalStd140 n{};
            put3(n.normal, glm::vec3(o.normal));
            n.reflectance = float(o.reflectance);
            normals.push_back(n);
        }
        auto& bytes = block(kBindingCircles, kBlockCircles);
        append(bytes, centers);
        append(bytes, normals);
    }
    if (!d.spheres.empty()) {
        std::vector<SphereCenterStd140> centers;
        std::vector<SphereMaterialStd140> materials;
        for (const Object& o : d.spheres) {
            SphereCenterStd140 c{};
            put3(c.center, glm::vec3(o.center - origin));
            // Rounding must not put a light inside a sphere (docs/stability.md).
            c.radius = float_sphere_radius(o.center - origin, o.radius, lights_rel);
            centers.push_back(c);
            SphereMaterialStd140 m{};
            m.reflectance = float(o.reflectance);
            materials.push_back(m);
        }
        auto& bytes = block(kBindingSpheres, kBlockSpheres);
        append(bytes, centers);
        append(bytes, materials);
    }
    // The paper's characteristic points of every light x horizontal circle pair
    // (glsl/floor/circle_patches.glsl), once, in double, relative to the origin: the shader's
    // per-fragment test is then one distance.
    if (d.horizontal_circles > 0) {
        std::vector<CirclePairStd140> pairs;
        for (const Light& l : d.lights)
            for (int k = 0; k < d.horizontal_circles; ++k) {
                const Object& o = d.circles[size_t(k)];
                const glm::dvec3 L = l.position - origin, P = o.center - origin;
                CirclePairStd140 p{};
                put3(p.patch, glm::vec3(ref::circle_patch_paper(L, P, o.radius)));
                put3(p.virtual_light, glm::vec3(ref::mirror_virtual_light(L, P, o.normal)));
                p.power = float(o.reflectance * l.intensity);
                pairs.push_back(p);
            }
        if (d.lights.empty()) pairs.resize(size_t(d.horizontal_circles));  // no light: one light's pairs, never lit
        append(block(kBindingCirclePairs, kBlockCirclePairs), pairs);
    }
    // The spheres' cutoff circles, per light x sphere: past rho_c the solve is skipped.
    if (!d.spheres.empty()) {
        std::vector<SpherePairStd140> cutoffs;
        for (const Light& l : d.lights)
            for (const Object& o : d.spheres) {
                const double rho = sphere_cutoff > 0.0 ? cached_cutoff_radius(l, o, sphere_cutoff) : INFINITY;
                SpherePairStd140 p{};
                p.center_xz[0] = float(o.center.x - origin.x);
                p.center_xz[1] = float(o.center.z - origin.z);
                p.cutoff2 = std::isfinite(rho) && rho * rho < 1e38 ? float(rho * rho) : kNoCutoff;
                p.table_scale = float(1.0 / std::max(o.center.y, o.radius));  // > 0 even for a sphere the floor cuts
                cutoffs.push_back(p);
            }
        if (d.lights.empty()) cutoffs.resize(d.spheres.size());  // no light: one light's pairs, never lit
        append(block(kBindingSpherePairs, kBlockSpherePairs), cutoffs);
    }
    // The lights' radii, where a disc, a polygon, a sphere or a cylinder reads them (the exact
    // sphere's integral and the probe's paper sphere; every cylinder's sized form).
    if (has_sized_light(d) && (!d.circles.empty() || !d.polygons.empty() || !d.spheres.empty() || !d.cylinders.empty()))
        out.push_back(pack_light_sizes_block(d));
    if (!d.polygons.empty()) {
        std::vector<PolygonVertexStd140> vertices;
        std::vector<PolygonPlaneStd140> planes;
        std::vector<PolygonNormalStd140> normals;
        for (const Object& o : d.polygons) {
            // Rounding must not move a light across a polygon's plane (docs/stability.md).
            std::vector<glm::dvec3> rel;
            for (const glm::dvec3& v : o.vertices) rel.push_back(v - origin);
            const FloatPolygon f = float_polygon(o.center - origin, o.normal, rel, lights_rel);
            for (size_t i = 0; i < size_t(ref::kPolygonMaxVertices); ++i) {
                PolygonVertexStd140 v{};
                if (i < f.vertices.size()) put3(v.position, f.vertices[i]);
                vertices.push_back(v);
            }
            PolygonPlaneStd140 p{};
            put3(p.center, f.center);
            p.count = float(o.vertices.size());
            planes.push_back(p);
            PolygonNormalStd140 n{};
            const bool holds = float_outline_holds(f.center, f.vertices, o.normal);
            put3(n.normal, holds ? glm::vec3(o.normal) : glm::vec3(0.0f));  // not held: draws nothing
            n.reflectance = float(o.reflectance);
            normals.push_back(n);
        }
        auto& bytes = block(kBindingPolygons, kBlockPolygons);
        append(bytes, vertices);
        append(bytes, planes);
        append(bytes, normals);
    }
    // The paper's characteristic points of every light x polygon pair (glsl/floor/polygon_patches.glsl),
    // once, in double, relative to the origin; count 0 where the patch is unbounded (the exact test).
    if (d.polygon_patches && !d.polygons.empty()) {
        std::vector<PolygonCornerStd140> corners;
        std::vector<PolygonPatchStd140> patches;
        for (const Light& l : d.lights)
            for (const Object& o : d.polygons) {
                std::vector<glm::dvec3> rel;
                for (const glm::dvec3& v : o.vertices) rel.push_back(v - origin);
                const int count = int(rel.size());
                const ref::PolygonPatch patch = ref::polygon_patch_paper(l.position - origin, o.center - origin, o.normal,
                                                                         ref::polygon_vertices(rel), count);
                for (int i = 0; i < ref::kPolygonMaxVertices; ++i) {
                    PolygonCornerStd140 c{};
                    if (patch.bounded && i < patch.count) put3(c.position, glm::vec3(patch.points[size_t(i)]));
                    corners.push_back(c);
                }
                // Where float32 cannot hold the plate, its patch is no better: the inverse test,
                // which its zero normal turns off (float_outline_holds).
                std::vector<glm::vec3> f;
                for (const glm::dvec3& v : rel) f.push_back(glm::vec3(v));
                const bool holds = float_outline_holds(glm::vec3(o.center - origin), f, o.normal);
                PolygonPatchStd140 p{};
                put3(p.virtual_light, glm::vec3(ref::mirror_virtual_light(l.position - origin, o.center - origin, o.normal)));
                p.power = float(o.reflectance * l.intensity);
                p.count = patch.bounded && holds ? float(patch.count) : 0.0f;
                patches.push_back(p);
            }
        if (d.lights.empty()) {  // no light: one light's pairs, never lit
            corners.resize(d.polygons.size() * size_t(ref::kPolygonMaxVertices));
            patches.resize(d.polygons.size());
        }
        auto& bytes = block(kBindingPolygonPairs, kBlockPolygonPairs);
        append(bytes, corners);
        append(bytes, patches);
    }
    // The cylinders' and the cones' blocks share one layout: per object C and a radius, the unit axis
    // and h, R and a value of the kind's own (a cone: r0 and r1 where a cylinder has r and its side).
    static_assert(offsetof(ConeCenterStd140, r0) == offsetof(CylinderCenterStd140, radius) &&
                      offsetof(ConeMaterialStd140, r1) == offsetof(CylinderMaterialStd140, side),
                  "the cones' block is the cylinders' layout");
    auto axial = [&](const std::vector<Object>& objects, int binding, const char* name, auto radius, auto own) {
        std::vector<CylinderCenterStd140> centers;
        std::vector<CylinderAxisStd140> axes;
        std::vector<CylinderMaterialStd140> materials;
        for (const Object& o : objects) {
            CylinderCenterStd140 c{};
            put3(c.center, glm::vec3(o.center - origin));
            c.radius = radius(o);
            centers.push_back(c);
            CylinderAxisStd140 a{};
            put3(a.axis, glm::vec3(o.axis));
            a.height = float(o.height);
            axes.push_back(a);
            CylinderMaterialStd140 m{};
            m.reflectance = float(o.reflectance);
            m.side = own(o);
            materials.push_back(m);
        }
        auto& bytes = block(binding, name);
        append(bytes, centers);
        append(bytes, axes);
        append(bytes, materials);
    };
    if (!d.cylinders.empty())
        axial(
            d.cylinders, kBindingCylinders, kBlockCylinders,
            [&](const Object& o) {
                // Rounding must not put a light on or inside a cylinder's side surface (docs/stability.md).
                // A concave face may hold the light inside: its radius is the scene's.
                return has_inner_face(o) ? float(o.radius) : float_cylinder_radius(o.center - origin, o.axis, o.radius, lights_rel);
            },
            [](const Object& o) { return float(int(o.side)); });
    if (!d.cones.empty())
        axial(d.cones, kBindingCones, kBlockCones, [](const Object& o) { return float(o.radius); },
              [](const Object& o) { return float(o.radius1); });
    if (!d.occlusion.empty()) pack_occlusion_block(d, origin, block(kBindingOcclusion, kBlockOcclusion));
    // Fresnel's values of the objects of each kind that has some (glsl/floor/fresnel.glsl).
    const std::array<bool, kFresnelKinds> fresnel = fresnel_kinds(d);
    if (std::find(fresnel.begin(), fresnel.end(), true) != fresnel.end()) {
        std::vector<FresnelStd140> values;
        for (int kind = 0; kind < kFresnelKinds; ++kind)
            for (size_t i = 0; fresnel[size_t(kind)] && i < fresnel_kind_objects(d, kind).size(); ++i) {
                const Fresnel& f = fresnel_kind_objects(d, kind)[i].fresnel;
                FresnelStd140 e{};
                e.kind = f.kind == FresnelKind::schlick ? 1.0f : f.kind == FresnelKind::complex ? 2.0f : 0.0f;
                e.a = float(f.kind == FresnelKind::schlick ? f.r0 : f.n);
                e.k = float(f.k);
                values.push_back(e);
            }
        if (values.size() * sizeof(FresnelStd140) > kMaxUniformBlockBytes)
            throw BlockLimitError("the floor shader takes at most " + std::to_string(kMaxUniformBlockBytes / 16) +
                                  " objects of the kinds that have Fresnel");
        append(block(kBindingFresnel, kBlockFresnel), values);
    }
    return out;
}

PackedBlock pack_footprint_block(const std::vector<glm::dvec2>& corners, const glm::dmat4& clip, glm::dvec3 origin) {
    if (corners.size() > kMaxFootprintCorners)
        throw BlockLimitError("a footprint takes at most " + std::to_string(kMaxFootprintCorners) + " corners, not " +
                              std::to_string(corners.size()));
    FootprintStd140 f{};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) f.clip[4 * c + r] = float(clip[c][r]);
    for (size_t i = 0; i < corners.size(); ++i)
        f.corner[i][0] = float(corners[i].x - origin.x), f.corner[i][1] = float(corners[i].y - origin.z);
    PackedBlock b{kBindingFootprint, kBlockFootprint, std::vector<unsigned char>(sizeof f)};
    std::memcpy(b.bytes.data(), &f, sizeof f);
    return b;
}

PackedBlock pack_grid_block(const FloorGrid& grid, glm::dvec3 origin) {
    GridStd140 g{float(grid.x0 - origin.x), float(grid.z0 - origin.z), float(grid.dx()), float(grid.dz())};
    PackedBlock b{kBindingGrid, kBlockGrid, std::vector<unsigned char>(sizeof g)};
    std::memcpy(b.bytes.data(), &g, sizeof g);
    return b;
}

}  // namespace srefl
