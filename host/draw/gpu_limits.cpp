#include "draw/gpu_limits.hpp"

#include "draw/draw_list.hpp"
#include "draw/occlusion_table.hpp"
#include "shader_interface.hpp"

#include <algorithm>
#include <array>

namespace srefl {

// The counts below are indexed by ObjectType, the masks' words and kBlockerVec4s by OcclusionKind.
static_assert(int(ObjectType::circle) == int(OcclusionKind::circle) && int(ObjectType::sphere) == int(OcclusionKind::sphere) &&
              int(ObjectType::polygon) == int(OcclusionKind::polygon) && int(ObjectType::cylinder) == int(OcclusionKind::cylinder));

std::string occlusion_limit_error(const Scene& scene, Method method) {
    static const char* const kKindNames[kOcclusionKinds] = {"discs", "spheres", "polygons", "cylinders"};
    std::array<std::size_t, kOcclusionKinds> of_kind{};  // OcclusionKind order, as ObjectType's
    for (const Object& o : scene.objects)
        if (o.type != ObjectType::cone) ++of_kind[std::size_t(o.type)];  // cones are no blockers on the GPU yet
    const std::size_t lights = scene.lights.size(), objects = scene.objects.size();
    const auto n = [](std::size_t v) { return std::to_string(v); };

    // draw/draw_list.cpp: the exact method occludes (the GPU splat has no floor shader), where the
    // scene's occlusion is on and it has two objects or more. The probe and the camera view make
    // every object of a kind a blocker, so the per-kind count is the masks' own.
    if (method == Method::exact && scene.occlusion && objects >= 2) {
        std::size_t blocker_vec4s = 0;
        for (int k = 0; k < kOcclusionKinds; ++k) {
            if (of_kind[std::size_t(k)] > std::size_t(kMaxBlockersPerKind))
                return "objects: with occlusion, at most " + n(kMaxBlockersPerKind) + " " + kKindNames[k] + " (has " +
                       n(of_kind[std::size_t(k)]) + "): the floor shader's occlusion masks hold one bit a blocker";
            blocker_vec4s += of_kind[std::size_t(k)] * std::size_t(kBlockerVec4s[k]);
        }
        // pack_blocks.cpp's SreflOcclusion: a mask a light x object term, then the blockers.
        const std::size_t vec4s = kMaxUniformBlockBytes / 16;
        if (lights * objects + blocker_vec4s > vec4s)
            return "objects: with occlusion, at most " + n(vec4s) + " light x object terms and blockers' vec4s (has " +
                   n(lights) + " x " + n(objects) + " + " + n(blocker_vec4s) + "): the floor shader's 16 KiB occlusion block";
    }
    return "";
}

std::string pair_limit_error(const Scene& scene, Method method, std::size_t max_block_bytes) {
    std::size_t horizontal = 0, spheres = 0;
    for (const Object& o : scene.objects) horizontal += is_horizontal_circle(o), spheres += o.type == ObjectType::sphere;
    const std::size_t lights = scene.lights.size();
    const auto n = [](std::size_t v) { return std::to_string(v); };
    // gl/scene_uniforms.cpp: the pair blocks are sized by the lights and are the driver's to bound.
    if (method != Method::splat && max_block_bytes > 0) {
        const bool sized = std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.radius > 0.0; });
        const std::size_t disc_pairs = max_block_bytes / sizeof(CirclePairStd140);
        const std::size_t sphere_pairs = max_block_bytes / sizeof(SpherePairStd140);
        const std::string why = "): this OpenGL's GL_MAX_UNIFORM_BLOCK_SIZE is " + n(max_block_bytes) + " bytes";
        if (!sized && lights * horizontal > disc_pairs)  // a light of a size draws discs without pairs
            return "objects: at most " + n(disc_pairs) + " light x horizontal disc pairs (has " + n(lights) + " x " +
                   n(horizontal) + why;
        if (lights * spheres > sphere_pairs)
            return "objects: at most " + n(sphere_pairs) + " light x sphere pairs (has " + n(lights) + " x " +
                   n(spheres) + why;
    }
    return "";
}

std::string gpu_limit_error(const Scene& scene, Method method, std::size_t max_block_bytes) {
    const std::string error = occlusion_limit_error(scene, method);
    return error.empty() ? pair_limit_error(scene, method, max_block_bytes) : error;
}

}  // namespace srefl
